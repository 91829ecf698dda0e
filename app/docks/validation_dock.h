#pragma once

#include <QJsonObject>
#include <QString>
#include <QStringList>
#include <QWidget>
#include <memory>
#include <vector>

#include "docks/validation_results.h"
#include "jobs/job.h"
#include "signal/split.h"
#include "signal/time_series.h"

class QDoubleSpinBox;
class QLabel;
class QListWidget;
class QPushButton;
class QSpinBox;
class QTableWidget;

namespace airmotor {

class CorrelationPlot;
class HorizonPlot;
class MimoModel;
class Model;
class OverlayPlot;

/// The Validation dock: validates the checked models on the current data set's estimation and
/// test parts (OSA and free run, on a worker thread), and shows the measured output against
/// both predictions with the split marked, the metrics of every model in one sortable table
/// (the study's Table 2; copy as text or CSV) and the five correlation tests of a chosen model
/// and residual as stem plots with the 95 % band and a pass/fail badge each. A free run that
/// diverged (validate/validation.h) gets a red "diverged" badge in the table, and it and an
/// unstable ARX model are named in a red warning under the status line. A Static map tab sweeps
/// the chosen model's steady output against constant input, and the plant's beside it when the
/// data came from the simulator, once the tab is shown (docks/validation_static_map.h). The
/// result tabs are a ValidationResults (docks/validation_results.h).
class ValidationDock : public QWidget {
  Q_OBJECT

 public:
  explicit ValidationDock(QWidget* parent = nullptr);
  ~ValidationDock() override;

  void setData(const TimeSeries& data, const QString& name);
  void setSplit(double fraction);
  /// Offers a model (checked); a model of the same name is replaced.
  void addModel(const QString& name, std::shared_ptr<const Model> model);
  /// Offers a model of several outputs (issue 22, item 3) the same way. It is validated on a data
  /// set of as many outputs as one outcome per output, named "NAME: OUTPUT" (validateMimo: each
  /// output's free run is the joint one), with its own measured output in the plots.
  void addMimoModel(const QString& name, std::shared_ptr<const MimoModel> model);
  /// Forgets every model and the last validation's results (a new or another project). Refused
  /// (false) while validating.
  bool clearModels();
  /// Renames or withdraws the model `name` (the Training dock's list changed); the results of
  /// a validation already made keep the name they had. False when there is no such model.
  bool renameModel(const QString& name, const QString& newName);
  bool removeModel(const QString& name);
  int modelCount() const;
  QStringList modelNames() const;

  /// Validates the checked models; false (reason in statusText()) when there is no data or no
  /// checked model, or a validation is running.
  bool validate();
  /// Validates again what a project file kept the results of (MainWindow::openProject): the
  /// models `names` only (ticked, the others not), at the estimation share `split` and
  /// `lags` correlation lags. The results are those kept: the same models, data and settings
  /// give the same numbers. False as validate().
  bool restore(const QStringList& names, double split, int lags);
  /// Whether the last validation started was a restore() (its results are not news).
  bool restoring() const { return restoring_; }
  /// The estimation share and lags of the results shown (the last validation finished).
  double validatedSplit() const { return validatedSplit_; }
  int validatedLags() const { return validatedLags_; }
  /// The data set the results shown were made on (the one on display may be another since).
  const QString& validatedDataName() const { return validatedData_; }
  bool isRunning() const;
  QString statusText() const;
  /// The last validation's warnings, one sentence each, translated: every free run that
  /// diverged (model and part) and every unstable ARX model (its largest |pole|). Empty when
  /// there is nothing to warn of; the dock shows them in red under the status line.
  QStringList warnings() const { return warnings_; }
  /// Whether the red warning is shown (not hidden), for tests.
  bool warningShown() const;

  /// The metrics table as lines of cells separated by `separator` ('\t' or ','), header first.
  QString tableText(QChar separator) const;

  QTableWidget* table() const { return results_->table(); }
  /// The models of the last validation, in the order validated (showCorrelations' `model`),
  /// and whether each succeeded.
  int outcomeCount() const { return int(outcomes().size()); }
  QString outcomeName(int model) const;
  bool outcomeOk(int model) const;
  /// The models of the last validation that succeeded, in the order validated.
  QStringList validatedModels() const;
  /// Model `index` of validatedModels(): its validation as `airmotor validate --json` prints it
  /// (io/validation_json.h), empty when there is none.
  QJsonObject validationJson(int index) const;
  OverlayPlot* osaPlot() const { return results_->osaPlot(); }
  /// The Horizons tab: each model's fit 1, 2, 5, 10, 20, 50 and 100 samples ahead and free.
  HorizonPlot* horizonPlot() const { return results_->horizonPlot(); }
  OverlayPlot* mpoPlot() const { return results_->mpoPlot(); }
  CorrelationPlot* correlationPlot(int test) const { return results_->correlationPlot(test); }
  /// Which model (index into the validated ones) and residual the correlation plots show:
  /// residual 0 = OSA estimation, 1 = OSA test, 2 = MPO estimation, 3 = MPO test.
  void showCorrelations(int model, int residual);
  /// The correlations of the model and residual the dock's choosers show.
  void showSelectedCorrelations();
  /// The Static map tab; its model follows the model list's current row.
  ValidationStaticMap* staticMap() const { return results_->staticMap(); }
  /// Shows the tab "predictions", "metrics", "correlations" or "static-map"; false for another
  /// name.
  bool showTab(const QString& name);
  /// The result tabs (predictions, metrics, correlation tests, static map) leave the dock, for a
  /// larger place (the main window's centre); the dock keeps working them. Call once.
  QWidget* takeResults();

 signals:
  void validationFinished(bool succeeded);

 private:
  struct Entry {
    QString name;
    std::shared_ptr<const Model> model;     ///< one output
    std::shared_ptr<const MimoModel> mimo;  ///< several outputs (model null)
  };
  /// The entries of one output (the static map's: it sweeps one input to one output).
  std::vector<NamedModel> singleOutputModels() const;
  void addEntry(Entry entry);
  using Outcome = ValidationOutcome;
  const std::vector<Outcome>& outcomes() const { return results_->outcomes(); }
  void finish();
  void fillWarnings();
  void loadModelInteractively();

  TimeSeries data_;
  QString dataName_;
  std::vector<Entry> models_;
  bool restoring_ = false;
  double validatedSplit_ = 0.0, runSplit_ = 0.0;  // of the results shown; of the running one
  int validatedLags_ = 0, runLags_ = 0;
  QString validatedData_, runData_;  // of the results shown; of the running one
  DataSplit split_;

  QLabel* dataLabel_;
  QDoubleSpinBox* splitBox_;
  QSpinBox* lags_;
  QListWidget* list_;
  QPushButton* load_;
  QPushButton* run_;
  QLabel* status_;
  QLabel* warning_;  // red, hidden when warnings_ is empty
  QStringList warnings_;
  ValidationResults* results_;     // the last validation's outcomes; takeResults() moves it away
  std::vector<Outcome> outcomes_;  ///< the running validation's, posted by its job
  Job job_;                        // last: destroyed (waited for) before what its delivery uses
};

}  // namespace airmotor
