#pragma once

#include <QJsonObject>
#include <QString>
#include <QStringList>
#include <QWidget>
#include <array>
#include <memory>
#include <utility>
#include <vector>

#include "io/model_json.h"
#include "jobs/job.h"
#include "signal/split.h"
#include "study/study_scenario.h"
#include "train/fit.h"
#include "train/mimo_fit.h"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QListWidget;
class QPushButton;
class QSpinBox;
class QToolButton;

namespace airmotor {

class StructureSearchDialog;
class TrainingPlot;

/// The Training dock: fits NARX models (MLP, Elman, ARX) to the current data set's estimation
/// part on a worker thread, shows the training live (MSE, mu or learning rate, gradient norm per
/// epoch), and keeps the trained models in a list (rename by editing, delete, save as JSON).
/// *Search...* opens a StructureSearchDialog that fits many lag structures with its settings.
class TrainingDock : public QWidget {
  Q_OBJECT

 public:
  explicit TrainingDock(QWidget* parent = nullptr);
  /// Cancels a running fit and waits for it.
  ~TrainingDock() override;

  /// The data set to identify from (the first `split` of it is the estimation part).
  void setData(const TimeSeries& data, const QString& name);
  const QString& dataName() const { return dataName_; }
  /// The estimation and test parts train() and the search use: the data set on display and the
  /// rest of its estimation group (setMoreData) laid end to end and split at the estimation
  /// share as `airmotor train --data A --data B --split F` splits them (docs/validation.md
  /// section 6), or all of them and the test file or data set. On the data set alone exactly its
  /// single-record split. Fails (with a message) without a data set with inputs and an output, or
  /// when the split leaves a part empty.
  Result<RecordSplit> dataParts() const;
  /// The other data sets of the estimation group (issue 22, item 2; the data board's
  /// *Estimation, too* role), in order: runs of the same experiment set, each trained on from its
  /// own initial conditions after the data set on display. False, with the reason in
  /// statusText() and the group unchanged, when one does not share the data set's channels
  /// (names and units) and sample time.
  bool setMoreData(std::vector<std::pair<QString, TimeSeries>> more);
  /// The names of setMoreData's data sets, in order.
  QStringList moreDataNames() const;
  FitOptions options() const;
  /// The model family as the Model box names it, in the interface language.
  QString modelText() const;
  void setOptions(const FitOptions& options);
  /// Selects the model kind as the Model box does: the other settings stay, and the restarts box
  /// shows that kind's own value (setOptions sets the restarts given with the kind).
  void setModelKind(ModelKind kind);
  double split() const;
  /// A separate test file (CSV or MAT, read with the data set's channel names and ts) instead of
  /// the rest of the record: then the whole record estimates, as `airmotor train --validation`.
  /// False, with the reader's message in statusText(), when it cannot be used.
  bool setTestFile(const QString& path);
  void clearTestFile();
  // Takes `test` as the test data, shown as `label`, after the channel and sample-time checks.
  bool useTest(TimeSeries test, const QString& label);
  /// The test file in use ("" when the test part is the rest of the record or a data set).
  const QString& testFile() const { return testFile_; }
  /// A data set of the project as the test data (the data board's *test* role), under `name`:
  /// the same as a test file, checked the same way (the data set's channels and sample time).
  /// False, with the reason in statusText(), when it does not fit.
  bool setTestData(const TimeSeries& data, const QString& name);
  /// The test data set's name ("" for none: a file or the rest of the record).
  const QString& testDataName() const { return testName_; }
  /// Whether the test part is a file or a data set (not the rest of the record).
  bool hasSeparateTest() const { return !testData_.empty(); }
  void setSplit(double fraction);
  /// Whether training stops on validation checks against the test part (MATLAB's 6 rises in a
  /// row, best-validation weights kept) instead of running all epochs.
  /// The share of the estimation part held out of training (FitOptions::holdout; default 0.2).
  double holdout() const;
  /// The dock's settings for a project file (issue 23: kept with the data): the model, lags,
  /// hidden neurons, algorithm, epochs, restarts, free-run epochs, seed, hold-out, MFs and the
  /// estimation share, keyed as `airmotor train`'s options (docs/formats.md).
  QJsonObject settingsJson() const;
  /// Takes what `o` holds of settingsJson()'s keys (a missing or malformed one leaves its
  /// setting as it is).
  void applySettingsJson(const QJsonObject& o);
  void setHoldout(double share);
  /// Puts the study's settings for `model` into the dock (the *Study* menu): its estimation
  /// half, the model and how `airmotor paper` trains it (study/study_scenario.h), from the
  /// dock's seed.
  void applyStudySettings(study::StudyModel model);

  /// Starts a fit with the dock's settings; false (reason in statusText()) when there is no
  /// data, the settings are invalid or a fit is running.
  bool train();
  void cancel();
  bool isTraining() const { return training_; }

  struct TrainedModel {
    QString name;
    std::shared_ptr<const Model> model;  ///< null for a model of several outputs
    /// A model of several outputs (issue 22, item 3): trained when the data set has several
    /// outputs, one member per output (train/mimo_fit.h). Validated by the Validation dock and
    /// reported; the Control and ANFIS docks, which take one output, are not given it.
    std::shared_ptr<const MimoModel> mimo;
    /// Per output, for `mimo`: its member's training and OSA test MSE (its output's unit²).
    std::vector<TrainingSummary> memberTraining;
    std::vector<double> memberTestMse;
    TrainingSummary summary;  ///< for `mimo`: the first output's (the curve the dock drew)
    double testMse = -1.0;    ///< OSA MSE on the test part, engineering units (-1: several)
    ModelData data;           ///< sample time, plant and units of the record it was trained on
  };
  const std::vector<TrainedModel>& models() const { return models_; }
  /// Adds a model trained earlier (from a project file) as if it had just been trained:
  /// listed, selected, modelAdded emitted.
  void addModel(TrainedModel entry);
  /// Adds a model fitted elsewhere on `parts.estimation` (a structure search) the way train()
  /// adds its own: testMse its OSA MSE on `parts.test`, data that of the estimation part, named
  /// `name` (empty: train()'s "<type> <data set> #n"); listed, selected, modelAdded emitted.
  void addFittedModel(std::unique_ptr<Model> model, const TrainingSummary& summary,
                      const RecordSplit& parts, const QString& name = {});
  /// Forgets every model (a new or another project).
  void clearModels();
  /// Renames model `index` (as double-clicking it in the list does): false, with the reason in
  /// the status line, for an empty name or one another model has. Emits modelRenamed.
  bool renameModel(int index, const QString& name);
  /// Removes model `index` from the list (the Delete button). Emits modelRemoved.
  bool removeModel(int index);
  /// Saves model `index` as JSON; returns the error message or "".
  QString saveModel(int index, const QString& path) const;
  TrainingPlot* plot() const { return plot_; }
  QString statusText() const;
  /// The *Search...* dialog, made on first use and owned by the dock (not shown by this).
  StructureSearchDialog* searchDialog();

 signals:
  void trainingFinished(bool succeeded);
  void modelAdded(int index);
  /// A model was renamed or removed: the docks that were given it follow (MainWindow).
  void modelRenamed(const QString& oldName, const QString& newName);
  void modelRemoved(const QString& name);
  /// The data set, its split, the model family or the hold-out share changed (the search
  /// dialog shows them).
  void settingsChanged();

 private:
  void showEpoch(const EpochRecord& e);
  void finish();
  /// A list entry as train() makes it: testMse the OSA MSE on `test` (pooled over its records),
  /// an empty name made "<type> <data set> #n".
  TrainedModel entryOf(std::shared_ptr<const Model> model, const TrainingSummary& summary,
                       const RecordSet& test, const ModelData& data, const QString& name) const;
  /// The data label: the data set, and the rest of its group.
  void showDataLabel();
  void updateControls();
  void appendModel(TrainedModel entry);
  void deleteSelected();
  void saveSelected();

  QLabel* data_;
  QDoubleSpinBox* split_;
  QComboBox* model_;
  QSpinBox* ny_;
  QSpinBox* nu_;
  QSpinBox* nk_;
  QSpinBox* hidden_;
  QSpinBox* mfs_;
  QComboBox* mfKind_;
  QComboBox* algorithm_;
  QSpinBox* epochs_;
  QSpinBox* restarts_;
  /// Each model kind's restarts, as the CLI's defaults (kDefaultMlpRestarts for the NARX MLP, 1
  /// for the others) until changed: the box shows the current kind's, so that an Elman network
  /// is not trained 8 times because the MLP is. Indexed by ModelKind.
  std::array<int, 4> restartsByKind_{kDefaultMlpRestarts, 1, 1, 1};
  int restartsKind_ = 0;  ///< the kind the restarts box holds the value of
  QCheckBox* linear_;     ///< the MLP's linear bypass (FitOptions::linear)
  QCheckBox* ensemble_;   ///< the restarts combined (FitOptions::ensemble)
  QSpinBox* freeRun_;
  QSpinBox* seed_;
  QDoubleSpinBox* holdout_;
  QPushButton* train_;
  QPushButton* cancel_;
  QPushButton* search_;
  QToolButton* study_;  ///< the study's settings for one of its models (a menu)
  StructureSearchDialog* searchDialog_ = nullptr;
  QLabel* status_;
  TrainingPlot* plot_;
  QListWidget* list_;
  QPushButton* delete_;
  QPushButton* save_;

  TimeSeries dataSet_;
  QString dataName_;
  std::vector<TrainedModel> models_;

  std::vector<std::pair<QString, TimeSeries>> more_;  // the rest of the estimation group
  RecordSet test_;                                    ///< the running fit's test part
  QString testFile_;
  QString testName_;  // the test data set's, when it is one of the project's
  TimeSeries testData_;
  QLabel* testSource_;
  QPushButton* testClear_;
  bool training_ = false;
  /// The validation checks' patience (FitOptions::patience): the CLI's default, or what
  /// setOptions() was given (the study's set-up gives MATLAB's rule, as `paper`).
  double patience_ = kDefaultPatience;
  double started_ = 0.0;
  /// The running fit's result, posted by its job (jobs/job.h).
  std::shared_ptr<Result<FitResult>> result_;
  std::shared_ptr<Result<MimoFitResult>> mimoResult_;  // a fit of several outputs
  /// A finished fit into the list (entryOf's entry; several outputs: one entry of a model of
  /// several outputs); the status line's sentence.
  QString addFit(FitResult fit);
  QString addFit(MimoFitResult fit);
  Job job_;  // last: destroyed (stopped and waited for) before the widgets its deliveries use
};

}  // namespace airmotor
