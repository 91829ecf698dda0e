#pragma once

#include <QString>
#include <QWidget>

#include "common/result.h"
#include "train/training.h"

class QCustomPlot;
class QCPGraph;

namespace airmotor {

/// Training progress as MATLAB's training window showed it: the training and validation MSE
/// per epoch on a log axis above, and mu (or the learning rate) and the gradient norm on a log
/// axis below. One point per epoch; the context menu exports the plot.
class TrainingPlot : public QWidget {
  Q_OBJECT

 public:
  explicit TrainingPlot(QWidget* parent = nullptr);

  void clear();
  /// Appends one epoch and redraws.
  void addEpoch(const EpochRecord& epoch);
  /// "mu" for Levenberg-Marquardt, "learning rate" for gradient descent (the lower legend).
  void setStepLabel(const QString& label);
  /// The error axis's unit: "normalised" for the networks (their MSE is in normalised units),
  /// the output's unit squared for ANFIS, which trains in engineering units (issue 23).
  void setErrorUnit(const QString& unit);

  QCustomPlot* customPlot() const { return plot_; }
  QCPGraph* trainGraph() const { return train_; }
  QCPGraph* validationGraph() const { return validation_; }
  QCPGraph* stepGraph() const { return step_; }
  QCPGraph* gradientGraph() const { return gradient_; }

 private:
  void showContextMenu(const QPoint& pos);

  QCustomPlot* plot_;
  QCPGraph* train_;
  QCPGraph* validation_;
  QCPGraph* step_;
  QCPGraph* gradient_;
};

}  // namespace airmotor
