#pragma once

#include <QPointF>
#include <QString>
#include <QWidget>
#include <memory>
#include <vector>

#include "jobs/job.h"
#include "model/narx_anfis.h"
#include "signal/split.h"
#include "signal/time_series.h"
#include "train/training.h"

class QComboBox;
class QCustomPlot;
class QLabel;
class QPushButton;
class QSplitter;
class QSpinBox;
class QTimer;
class QTableWidget;
class QTabWidget;
class QUndoStack;

namespace airmotor {

class AnfisTables;
class AnfisSurface;
class MembershipEditor;
struct MembershipInput;

/// The ANFIS dock: edit an ANFIS model's membership functions by dragging handles on one plot per
/// input (a bell's or Gaussian's centre and width, a triangle's or trapezoid's corners: the
/// MembershipEditor widget) or by typing into the parameter table; see the rules (both tables:
/// AnfisTables); refit the consequents by least squares on the estimation part; every edit is
/// undoable (QUndoStack) and updates the model's one-step-ahead and free-run fit on the test part
/// at once. Save the edited model as .fis.
class AnfisDock : public QWidget {
  Q_OBJECT

 public:
  explicit AnfisDock(QWidget* parent = nullptr);
  ~AnfisDock() override;

  /// The data set whose first `split` is the estimation part (refit) and the rest the test part.
  void setData(const TimeSeries& data, double split);
  /// Offers an ANFIS model (others are ignored) and selects it for editing (a copy).
  void addModel(const QString& name, const std::shared_ptr<const Model>& model);
  /// Forgets every model (a new or another project); a continued training is cancelled first.
  void clearModels();
  /// Renames or withdraws the model `name` (the Training dock's list changed). Withdrawing the
  /// one being edited cancels its training and empties the editor, or selects the next model.
  /// False when there is no such model.
  bool renameModel(const QString& name, const QString& newName);
  bool removeModel(const QString& name);
  int modelCount() const { return int(models_.size()); }
  QStringList modelNames() const;
  /// The model being edited, or null.
  const NarxAnfis* model() const { return edited_.get(); }
  QUndoStack* undoStack() const { return undo_; }
  QCustomPlot* plot(int input) const;
  int plotCount() const;
  /// Where handle `handle` of MF `mf` of input `input` is drawn, in the plot's pixels.
  QPointF handlePosition(int input, int mf, int handle) const;
  /// Least-squares consequents for the premises as edited (undoable); false without data.
  bool refitConsequents();
  /// Continues hybrid learning from the model as edited for `epochs` epochs on the estimation
  /// part (the test part as checking data, best-checking parameters kept) on a worker thread;
  /// the plots follow the training; the result is one undoable edit. False when there is no
  /// model or data, or training already runs.
  bool continueTraining(int epochs);
  void cancelTraining();
  bool isTraining() const;
  QString fitText() const;
  /// The table of the membership functions' parameters (AnfisTables's; the dock owns it).
  QTableWidget* parameterTable() const;
  /// The membership-function plots (the MembershipEditor) leave the dock for a larger place (the
  /// main window's centre); the dock keeps driving them. Call once.
  QWidget* takeEditor();

 signals:
  /// A model was added and selected for editing.
  void modelSelected();
  /// continueTraining() ended (succeeded: not cancelled and no numerical failure).
  void trainingFinished(bool succeeded);

 private:
  void select(int index);
  void rebuild();
  void refresh();
  void drawMemberships();
  MembershipInput membershipInput(int input) const;
  void fillTables();
  void updateFit();
  void membershipDragged(int input, int mf, const Membership& m);
  void dragFinished(int input, int mf);
  void parameterTyped(int input, int mf, int parameter, const QString& text);
  void saveFis();
  void loadModel();
  void showTrainingProgress();
  void finishTraining();

 public:
  /// Replaces the edited model's parameters (premises then consequents) without an undo entry:
  /// what the undo commands call.
  void setParameters(const Eigen::VectorXd& p);
  /// An undoable change of the parameters from `before` to the current ones.
  void pushEdit(const QString& text, const Eigen::VectorXd& before);

 private:
  std::vector<std::pair<QString, std::shared_ptr<const NarxAnfis>>> models_;
  std::unique_ptr<NarxAnfis> edited_;
  DataSplit split_;
  bool haveData_ = false;
  Eigen::VectorXd dragBefore_;  ///< the parameters when the editor's drag started

  QComboBox* chooser_;
  QPushButton* load_;
  QPushButton* refit_;
  QPushButton* undoButton_;
  QPushButton* redoButton_;
  QPushButton* save_;
  QLabel* fit_;
  QSplitter* splitter_ = nullptr;
  MembershipEditor* editor_;
  AnfisSurface* surface_;
  QTabWidget* views_;  ///< the editor and the surface: the centre of the window (takeEditor)
  AnfisTables* tables_;
  QUndoStack* undo_;
  QPushButton* continue_;
  QPushButton* cancel_;
  QSpinBox* epochs_;
  // Training on the job: the latest parameters it reported, and its summary at the end.
  Eigen::VectorXd latest_;
  int latestEpoch_ = -1;
  TrainingSummary result_;
  Eigen::VectorXd beforeTraining_;
  Job job_;  // last: destroyed (stopped and waited for) before what its deliveries use
};

}  // namespace airmotor
