#pragma once
// The Validation dock's result tabs: the predictions against the measured output, the metrics
// table, the correlation tests of a chosen model and residual, and the static map.

#include <QString>
#include <QTabWidget>
#include <array>
#include <memory>
#include <vector>

#include "common/result.h"
#include "docks/validation_static_map.h"
#include "signal/split.h"
#include "signal/time_series.h"
#include "validate/validation.h"

class QComboBox;
class QLabel;
class QTableWidget;

namespace airmotor {

class CorrelationPlot;
class HorizonPlot;
class Model;
class OverlayPlot;

/// One model's validation as the Validation dock ran it: the model and its result (or why it
/// failed).
struct ValidationOutcome {
  QString name;
  std::shared_ptr<const Model> model;  ///< for a model of several outputs, output's member
  Result<ModelValidation> result = Error{""};
  int output = 0;  ///< which of the data's outputs it predicts (a model of several: each)
};

/// The results of one validation, in tabs: the measured output against the OSA and the free-run
/// predictions with the split marked, the metrics of every model in one sortable table (copy as
/// text or CSV, save as CSV; a diverged free run gets a red "diverged" badge), the five
/// correlation tests of a chosen model and residual, the fit against the prediction horizon
/// (from one step ahead to the free run), and the Static map tab
/// (docks/validation_static_map.h), which the dock feeds with its models and data.
class ValidationResults : public QTabWidget {
  Q_OBJECT

 public:
  explicit ValidationResults(QWidget* parent = nullptr);

  /// Shows `outcomes` (in the order validated), predicted on `split` of `data`: the overlays,
  /// the table and the correlations of the first model; the choosers list the models anew.
  void setOutcomes(std::vector<ValidationOutcome> outcomes, const DataSplit& split,
                   const TimeSeries& data);
  /// Forgets the outcomes and empties the table and the plots.
  void clearOutcomes();
  const std::vector<ValidationOutcome>& outcomes() const { return outcomes_; }

  /// Which model (index into outcomes()) and residual the correlation plots show: residual 0 =
  /// OSA estimation, 1 = OSA test, 2 = MPO estimation, 3 = MPO test. Nothing for a model that
  /// failed or a residual not computed.
  void showCorrelations(int model, int residual);
  /// The correlations of the model and residual the choosers show.
  void showSelectedCorrelations();
  /// Shows the tab "predictions", "metrics", "correlations", "horizons" or "static-map"; false
  /// for another name.
  bool showTab(const QString& name);

  /// The metrics table as lines of cells separated by `separator` ('\t' or ','), header first.
  QString tableText(QChar separator) const;
  QTableWidget* table() const { return table_; }
  OverlayPlot* osaPlot() const { return osaPlot_; }
  OverlayPlot* mpoPlot() const { return mpoPlot_; }
  CorrelationPlot* correlationPlot(int test) const { return correlation_[std::size_t(test)]; }
  ValidationStaticMap* staticMap() const { return staticMap_; }
  /// Fit against the prediction horizon (the outcomes' SetValidation::horizons).
  HorizonPlot* horizonPlot() const { return horizonPlot_; }

 signals:
  /// The table went to the clipboard (Copy as text / as CSV); `rows` without the header.
  void tableCopied(int rows);

 private:
  QWidget* makePredictionsTab();
  QWidget* makeMetricsTab();
  QWidget* makeCorrelationsTab();
  void fillTable(const TimeSeries& data);
  void fillOverlays(const DataSplit& split, const TimeSeries& data);
  void fillHorizons();
  void copyTable(QChar separator);

  std::vector<ValidationOutcome> outcomes_;
  OverlayPlot* osaPlot_;
  OverlayPlot* mpoPlot_;
  QTableWidget* table_;
  QLabel* units_;
  QComboBox* shownModel_;
  QComboBox* shownResidual_;
  std::array<CorrelationPlot*, 5> correlation_{};
  HorizonPlot* horizonPlot_;
  ValidationStaticMap* staticMap_;
};

}  // namespace airmotor
