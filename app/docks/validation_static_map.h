#pragma once
// The Validation dock's Static map tab (issue 19): a model's steady output against constant input
// beside the static map of the plant its data came from, over the model's training input range,
// so that a student sees whether the test bed holds between the levels it was trained at.

#include <QString>
#include <QWidget>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <stop_token>
#include <string>
#include <vector>

#include "common/result.h"
#include "jobs/job.h"
#include "plant/static_map.h"
#include "signal/time_series.h"

class QComboBox;
class QLabel;
class QProgressBar;

namespace airmotor {

class Model;
class StaticMapPlot;

/// A model as the Validation dock lists it.
struct NamedModel {
  QString name;
  std::shared_ptr<const Model> model;
};

/// How the static maps are swept: `levels` levels over the model's training input range, up and
/// then down, each held `settle` + `average` s of model time and the output averaged over the
/// last `average` s (plant/static_map.h).
struct StaticMapComparisonOptions {
  int levels = 21;
  double settle = 4.0;     ///< s
  double average = 1.0;    ///< s
  std::uint64_t seed = 1;  ///< seeds the simulator (its noise) for the plant's map
};

/// The simulator preset a record came from, or why there is none.
struct RecordedPlant {
  std::string spec;      ///< the preset's spec ("sim:low"); empty when the record names none
  std::string recorded;  ///< the plant the record names ("model:arx"); empty when it names none
  std::string problem;   ///< why `recorded` is no simulator preset (describePlant's message)
};

/// The plant `data` names in its metadata: "plant" (written by `airmotor acquire`, `paper` and
/// closed-loop runs), else "source" when that is a simulator preset (the Acquisition dock's
/// records carry the plant's name there).
RecordedPlant recordedPlantOf(const TimeSeries& data);

/// The level where a model's and a plant's static maps differ most.
struct StaticMapDifference {
  double u = 0.0;      ///< the level, input units
  bool rising = true;  ///< on the upward sweep
  double model = 0.0;  ///< the model's steady output there, output units
  double plant = 0.0;  ///< the plant's
  double size = 0.0;   ///< |model - plant|, output units
};

/// The static maps of a model and of the plant its data came from, swept over the same levels.
struct StaticMapComparison {
  StaticMapOptions sweep;  ///< the levels both were swept over (from the training input range)
  std::vector<StaticMapPoint> model;
  RecordedPlant plant;
  std::uint64_t seed = 1;                   ///< the simulator's seed
  std::vector<StaticMapPoint> plantPoints;  ///< empty without a plant map
  std::string plantError;  ///< why the simulator could not be opened or swept, else empty
  bool cancelled = false;  ///< a stop request ended the sweeps: the maps hold the levels done

  /// The largest |model - plant| over the levels both maps hold (rising and falling); nullopt
  /// without a plant map.
  std::optional<StaticMapDifference> largestDifference() const;
};

/// Runs `model` as a plant (plant/model_plant.h: at data's sample time, with the names and units
/// of data's input 0 and output 0, the input limits its training input range) through a
/// staircase sweep over that range, and then, when `data` came from a simulator preset
/// (recordedPlantOf), the simulator opened fresh with options.seed at data's sample time over the
/// same levels. Only data's sample time, channels' names and units and metadata are used, not
/// its samples. `progress` gets the share done, 0..1. Fails with a sentence when data has no
/// input or output, the model cannot run as a plant (several inputs, no finite rest), its
/// training input range is a point, or its sweep fails (a non-finite output); a plant that
/// cannot be opened or swept is no failure (plantError). A stop request returns the levels done
/// so far, `cancelled` set.
Result<StaticMapComparison> compareStaticMaps(
    const Model& model, const TimeSeries& data, const StaticMapComparisonOptions& options = {},
    const std::function<void(double fraction)>& progress = {}, std::stop_token stop = {});

/// The Static map tab: a chooser of the dock's models, the model's static map beside the
/// plant's (StaticMapPlot::setSweeps, "model NAME" and "plant sim:low"), a line saying where
/// the plant's comes from or why there is none, and the largest |model - plant| difference.
///
/// The sweeps run on the thread pool (compareStaticMaps), lazily: when the tab is shown and the
/// chosen model or the data set differ from those of the maps shown, never for a hidden tab.
/// Changing the model or the data set cancels a sweep running (its result is dropped), and the
/// destructor cancels and waits for it.
class ValidationStaticMap : public QWidget {
  Q_OBJECT

 public:
  explicit ValidationStaticMap(QWidget* parent = nullptr);
  ~ValidationStaticMap() override;

  /// The data set the maps are for (its sample time, units and plant; only those are kept).
  void setData(const TimeSeries& data);
  /// The models to choose from, in order. The model chosen stays chosen (found by identity,
  /// then by name: a renamed one keeps its map, a replaced one is swept again), else the first.
  void setModels(const std::vector<NamedModel>& models);
  /// Chooses the model `name`; false when there is none such.
  bool selectModel(const QString& name);
  QString selectedModel() const;
  /// The sweep settings (the defaults of StaticMapComparisonOptions).
  const StaticMapComparisonOptions& options() const { return options_; }

  bool isRunning() const { return running_; }
  /// The maps shown: nullopt before the first sweep finished, after one failed, or when there
  /// is no model or data set.
  const std::optional<StaticMapComparison>& comparison() const { return shown_; }
  /// The model whose map is shown (its current name), empty when none.
  QString shownModel() const;
  /// The texts of the status line (what was swept, or why nothing was), of the line under the
  /// plot on the plant's map and of the largest difference, for tests.
  QString statusText() const;
  QString plantText() const;
  QString differenceText() const;
  StaticMapPlot* plot() const { return plot_; }

 signals:
  /// A sweep ended and its maps are shown (succeeded), or it failed (the reason in
  /// statusText()); not sent for one cancelled because the model or data set changed.
  void mapFinished(bool succeeded);

 protected:
  void showEvent(QShowEvent* event) override;

 private:
  // What a map is of: the model (held, so that its address is not reused) and the data set.
  struct Key {
    std::shared_ptr<const Model> model;
    int data = -1;
    bool operator==(const Key&) const = default;
  };
  const NamedModel* selected() const;
  QString nameOf(const std::shared_ptr<const Model>& model) const;  // its current name
  void refresh();
  void start(const NamedModel& target);
  void cancel();
  void finish(int run, Result<StaticMapComparison> result);
  void draw();

  TimeSeries data_;  // without samples
  int dataGeneration_ = 0;
  std::vector<NamedModel> models_;
  StaticMapComparisonOptions options_;
  std::optional<StaticMapComparison> shown_;
  Key shownKey_;    // of the last sweep finished (shown_, or its failure)
  Key runningKey_;  // of the sweep running
  bool running_ = false;
  int run_ = 0;  // the current sweep's number: the results of older ones are dropped

  QComboBox* model_;
  QProgressBar* progress_;
  QLabel* status_;
  StaticMapPlot* plot_;
  QLabel* plant_;
  QLabel* difference_;
  Job job_;  // last: destroyed (stopped and waited for) before what its deliveries use
};

}  // namespace airmotor
