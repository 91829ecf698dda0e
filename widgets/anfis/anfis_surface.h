#pragma once
// An ANFIS model's output over two of its inputs, the others held at the middle of their ranges
// (the Neuro-Fuzzy Designer's surface view, issue 23), as a colour map.

#include <QStringList>
#include <QWidget>

#include "model/anfis.h"

class QComboBox;
class QLabel;
class QCustomPlot;
class QCPColorMap;
class QCPColorScale;

namespace airmotor {

/// Two choosers (the inputs across and up) over a colour map of the model's output on a
/// kGrid x kGrid grid spanning their ranges; every other input at the middle of its range.
class AnfisSurface : public QWidget {
  Q_OBJECT

 public:
  static constexpr int kGrid = 61;

  explicit AnfisSurface(QWidget* parent = nullptr);

  /// Shows `anfis` (copied; null clears), its inputs labelled `inputLabels` ("y(k-1) (rev/min)")
  /// and its output `outputLabel`. Keeps the chosen pair of inputs when it still exists.
  void setAnfis(const Anfis* anfis, const QStringList& inputLabels, const QString& outputLabel);
  /// The inputs across (key axis) and up (value axis); they differ when there are two or more.
  void setInputs(int across, int up);
  int across() const;
  int up() const;
  /// "Other inputs held at the middle of their ranges: u(k-1) (counts) = -762, ..."
  QString heldText() const;
  QCustomPlot* plot() const { return plot_; }
  QCPColorMap* map() const { return map_; }

 private:
  void redraw();

  QComboBox* across_;
  QComboBox* up_;
  QLabel* held_;  ///< where the other inputs are held
  QCustomPlot* plot_;
  QCPColorMap* map_;
  QCPColorScale* scale_;
  Anfis anfis_;
  bool shown_ = false;
  QStringList labels_;
  QString output_;
};

}  // namespace airmotor
