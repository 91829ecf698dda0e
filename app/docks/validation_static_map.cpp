#include "docks/validation_static_map.h"

#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QMetaObject>
#include <QProgressBar>
#include <QSignalBlocker>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <utility>

#include "io/plant_spec.h"
#include "model/model.h"
#include "plant/model_plant.h"
#include "plot/static_map_plot.h"
#include "plot/time_series_plot.h"

namespace airmotor {
namespace {

QString levelText(double v) {
  return QString::number(v, 'g', 6);
}

}  // namespace

RecordedPlant recordedPlantOf(const TimeSeries& data) {
  RecordedPlant r;
  const std::map<std::string, std::string>& meta = data.metadata();
  if (const auto plant = meta.find("plant"); plant != meta.end() && !plant->second.empty()) {
    r.recorded = plant->second;
    Result<PlantPreset> preset = describePlant(r.recorded);
    if (preset)
      r.spec = preset->spec;
    else
      r.problem = preset.message();
    return r;
  }
  // The Acquisition dock's records name the plant (AirMotor::name(), "sim:low") as their source;
  // any other source (a command line, a file) names no plant.
  if (const auto source = meta.find("source"); source != meta.end()) {
    if (Result<PlantPreset> preset = describePlant(source->second)) {
      r.recorded = source->second;
      r.spec = preset->spec;
    }
  }
  return r;
}

std::optional<StaticMapDifference> StaticMapComparison::largestDifference() const {
  std::optional<StaticMapDifference> largest;
  const std::size_t n = std::min(model.size(), plantPoints.size());
  for (std::size_t i = 0; i < n; ++i) {
    const double size = std::abs(model[i].y - plantPoints[i].y);
    if (!largest || size > largest->size)
      largest =
          StaticMapDifference{model[i].u, model[i].rising, model[i].y, plantPoints[i].y, size};
  }
  return largest;
}

Result<StaticMapComparison> compareStaticMaps(const Model& model, const TimeSeries& data,
                                              const StaticMapComparisonOptions& options,
                                              const std::function<void(double fraction)>& progress,
                                              std::stop_token stop) {
  if (data.inputs().empty() || data.outputs().empty())
    return Error{"the data set has no input or no output to take the units from"};
  StaticMapComparison c;
  c.plant = recordedPlantOf(data);
  c.seed = options.seed;
  if (stop.stop_requested()) {
    c.cancelled = true;
    return c;
  }
  const Channel& u = data.inputs().front();
  const Channel& y = data.outputs().front();
  ModelPlantOptions plantOptions;
  plantOptions.ts = data.ts();
  plantOptions.input = {u.name, u.unit, 0.0, 0.0};  // limits: the training input range
  plantOptions.output = {y.name, y.unit, 0.0, 0.0};
  Result<ModelPlant> modelPlant = ModelPlant::create(model.clone(), plantOptions);
  if (!modelPlant) return modelPlant.error();
  c.sweep.from = modelPlant->modelInputMin();
  c.sweep.to = modelPlant->modelInputMax();
  c.sweep.levels = options.levels;
  c.sweep.settle = options.settle;
  c.sweep.average = options.average;
  c.sweep.downToo = true;
  if (std::string e = c.sweep.validate(); !e.empty())
    return Error{"cannot sweep the model's training input range: " + e};

  // Progress: the model's sweep, then the plant's, each half of the run when there are two.
  const bool withPlant = !c.plant.spec.empty();
  const double share = withPlant ? 0.5 : 1.0;
  const auto part = [&progress, share](double offset) -> std::function<void(double)> {
    if (!progress) return {};
    return [&progress, share, offset](double f) { progress(offset + share * f); };
  };
  Result<std::vector<StaticMapPoint>> modelMap =
      sweepStaticMap(*modelPlant, c.sweep, part(0.0), stop);
  if (!modelMap) return Error{"the model's sweep failed: " + modelMap.message()};
  c.model = std::move(modelMap).value();
  if (withPlant && !stop.stop_requested()) {
    Result<std::unique_ptr<Plant>> plant = openPlant(c.plant.spec, options.seed);
    if (!plant) {
      c.plantError = plant.message();
    } else if (Status ts = (*plant)->setTs(data.ts()); !ts) {
      c.plantError = ts.message();
    } else {
      Result<std::vector<StaticMapPoint>> plantMap =
          sweepStaticMap(**plant, c.sweep, part(0.5), stop);
      if (plantMap)
        c.plantPoints = std::move(plantMap).value();
      else
        c.plantError = plantMap.message();
    }
  }
  c.cancelled = stop.stop_requested();
  if (progress && !c.cancelled) progress(1.0);
  return c;
}

ValidationStaticMap::ValidationStaticMap(QWidget* parent)
    : QWidget(parent),
      model_(new QComboBox),
      progress_(new QProgressBar),
      status_(new QLabel),
      plot_(new StaticMapPlot),
      plant_(new QLabel),
      difference_(new QLabel) {
  model_->setToolTip(tr("The model whose static map is swept beside the plant's"));
  progress_->setRange(0, 1000);
  progress_->setTextVisible(false);
  progress_->hide();
  for (QLabel* l : {status_, plant_, difference_}) {
    l->setWordWrap(true);
    l->setTextInteractionFlags(Qt::TextSelectableByMouse);
  }
  plot_->setToolTip(
      tr("Steady output against constant input: solid with circles while the input rises, "
         "dashed with triangles while it falls. Double-click to fit; right-click to export."));
  QFont bold = difference_->font();
  bold.setBold(true);
  difference_->setFont(bold);
  difference_->setToolTip(
      tr("Where the model's steady output is furthest from the plant's: a model identified "
         "from a few input levels can be far off between them, where a controller works"));
  difference_->hide();

  auto* top = new QHBoxLayout;
  top->addWidget(new QLabel(tr("Model")));
  top->addWidget(model_, 1);
  top->addWidget(progress_, 1);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addLayout(top);
  layout->addWidget(status_);
  layout->addWidget(plot_, 1);
  layout->addWidget(plant_);
  layout->addWidget(difference_);

  connect(model_, &QComboBox::currentIndexChanged, this, &ValidationStaticMap::refresh);
  refresh();
}

ValidationStaticMap::~ValidationStaticMap() = default;  // job_ stops a sweep and waits for it

void ValidationStaticMap::setData(const TimeSeries& data) {
  data_ = data.slice(0, 0);  // the sweeps need its sample time, units and metadata only
  ++dataGeneration_;
  refresh();
}

void ValidationStaticMap::setModels(const std::vector<NamedModel>& models) {
  const NamedModel* was = selected();
  const std::shared_ptr<const Model> wasModel = was ? was->model : nullptr;
  const QString wasName = was ? was->name : QString();
  models_ = models;
  int index = -1;
  for (std::size_t i = 0; i < models_.size() && index < 0; ++i)
    if (wasModel && models_[i].model == wasModel) index = int(i);
  for (std::size_t i = 0; i < models_.size() && index < 0; ++i)
    if (models_[i].name == wasName) index = int(i);
  if (index < 0 && !models_.empty()) index = 0;
  {
    const QSignalBlocker block(model_);
    model_->clear();
    for (const NamedModel& m : models_)
      model_->addItem(m.name);
    model_->setCurrentIndex(index);
  }
  refresh();
}

bool ValidationStaticMap::selectModel(const QString& name) {
  const int index = model_->findText(name, Qt::MatchExactly);
  if (index < 0) return false;
  model_->setCurrentIndex(index);  // refreshes when it changes
  return true;
}

QString ValidationStaticMap::selectedModel() const {
  const NamedModel* m = selected();
  return m ? m->name : QString();
}

QString ValidationStaticMap::shownModel() const {
  return shown_ ? nameOf(shownKey_.model) : QString();
}

QString ValidationStaticMap::nameOf(const std::shared_ptr<const Model>& model) const {
  for (const NamedModel& m : models_)
    if (m.model == model) return m.name;
  return {};
}

QString ValidationStaticMap::statusText() const {
  return status_->text();
}

QString ValidationStaticMap::plantText() const {
  return plant_->text();
}

QString ValidationStaticMap::differenceText() const {
  return difference_->isHidden() ? QString() : difference_->text();
}

void ValidationStaticMap::showEvent(QShowEvent* event) {
  QWidget::showEvent(event);
  refresh();
}

const NamedModel* ValidationStaticMap::selected() const {
  const int i = model_->currentIndex();
  return i >= 0 && i < int(models_.size()) ? &models_[std::size_t(i)] : nullptr;
}

void ValidationStaticMap::refresh() {
  const NamedModel* target = selected();
  const bool noData = data_.inputs().empty() || data_.outputs().empty();
  if (!target || noData) {
    cancel();
    shown_.reset();
    shownKey_ = {};
    draw();
    status_->setText(noData ? tr("Open or record a data set with an input and an output to see "
                                 "a model's static map beside the plant's.")
                            : tr("Train or load a model to see its static map."));
    return;
  }
  const Key key{target->model, dataGeneration_};
  if (running_ && runningKey_ == key) return;
  if (!running_ && shownKey_ == key) {
    draw();  // up to date; the model may have a new name
    return;
  }
  cancel();
  if (isVisible()) start(*target);  // else when the tab is shown
}

void ValidationStaticMap::start(const NamedModel& target) {
  // A cancelled sweep stops at its next sample; its result, delivered now, is dropped (its run
  // number is old).
  job_.stopAndWait();
  running_ = true;
  runningKey_ = {target.model, dataGeneration_};
  const int run = ++run_;
  shown_.reset();
  draw();
  progress_->setValue(0);
  progress_->show();
  status_->setText(
      tr("Sweeping %1 over %n level(s) up and down...", nullptr, options_.levels).arg(target.name));
  // Results come back through the job, dropped when a newer sweep started meanwhile.
  job_.setPriority(Job::Priority::Background);  // computation: the window first
  job_.start(
      [this, run, model = target.model, data = data_, options = options_](std::stop_token stop) {
        auto progress = [this, run](double fraction) {
          job_.post([this, run, fraction] {
            if (run == run_) progress_->setValue(int(std::lround(1000 * fraction)));
          });
        };
        auto result = std::make_shared<Result<StaticMapComparison>>(
            compareStaticMaps(*model, data, options, progress, stop));
        job_.post([this, run, result] { finish(run, std::move(*result)); });
        return Status{};
      });
}

void ValidationStaticMap::cancel() {
  if (!running_) return;
  job_.requestStop();
  running_ = false;
  runningKey_ = {};
  ++run_;  // its result, when it comes, is dropped
  progress_->hide();
}

void ValidationStaticMap::finish(int run, Result<StaticMapComparison> result) {
  if (run != run_) return;
  running_ = false;
  shownKey_ = runningKey_;
  runningKey_ = {};
  progress_->hide();
  if (!result) {
    shown_.reset();
    draw();
    status_->setText(tr("No static map of %1: %2")
                         .arg(nameOf(shownKey_.model), QString::fromStdString(result.message())));
    emit mapFinished(false);
    return;
  }
  shown_ = std::move(result).value();
  draw();
  emit mapFinished(true);
}

void ValidationStaticMap::draw() {
  const bool channels = !data_.inputs().empty() && !data_.outputs().empty();
  const QString x = channels ? tr("Constant input %1").arg(channelLabel(data_.inputs().front()))
                             : tr("Constant input");
  const QString y = channels ? tr("Steady output %1").arg(channelLabel(data_.outputs().front()))
                             : tr("Steady output");
  if (!shown_) {
    plot_->setSweeps({}, x, y);
    plant_->clear();
    difference_->hide();
    return;
  }
  const StaticMapComparison& c = *shown_;
  const QString name = shownModel();
  const QString spec = QString::fromStdString(c.plant.spec);
  std::vector<StaticMapSweep> sweeps{{tr("model %1").arg(name), c.model}};
  if (!c.plantPoints.empty()) sweeps.push_back({tr("plant %1").arg(spec), c.plantPoints});
  plot_->setSweeps(sweeps, x, y);

  const QString inputUnit = QString::fromStdString(data_.inputs().front().unit);
  const QString outputUnit = QString::fromStdString(data_.outputs().front().unit);
  status_->setText(tr("%1 run as a plant over its training input range, %2 .. %3 %4: %n level(s) "
                      "up and down, each held %5 s, the output averaged over its last %6 s.",
                      nullptr, c.sweep.levels)
                       .arg(name, levelText(c.sweep.from), levelText(c.sweep.to), inputUnit,
                            QString::number(c.sweep.settle + c.sweep.average),
                            QString::number(c.sweep.average)));
  if (!c.plantPoints.empty()) {
    plant_->setText(tr("Plant map: the simulator %1, opened afresh (seed %2) at the data set's "
                       "sample time, %3 s, and swept over the same levels.")
                        .arg(spec, QString::number(c.seed), QString::number(data_.ts())));
  } else if (!c.plantError.empty()) {
    plant_->setText(tr("No plant map: the simulator %1 could not be swept: %2")
                        .arg(spec, QString::fromStdString(c.plantError)));
  } else if (!c.plant.recorded.empty()) {
    plant_->setText(tr("No plant map: the data set came from '%1', which is no simulator preset "
                       "(%2); only the simulator's static map can be swept here.")
                        .arg(QString::fromStdString(c.plant.recorded),
                             QString::fromStdString(c.plant.problem)));
  } else {
    plant_->setText(
        tr("No plant map: the data set does not say which plant it came from (its "
           "metadata has no 'plant'; a CSV file from elsewhere, say), so there is no "
           "plant to sweep beside the model."));
  }
  const std::optional<StaticMapDifference> d = c.largestDifference();
  difference_->setVisible(d.has_value());
  if (d) {
    difference_->setText(tr("Largest |model − plant| difference: %1 %2, at u = %3 %4 on the %5 "
                            "sweep (model %6, plant %7).")
                             .arg(QString::number(d->size, 'g', 4), outputUnit, levelText(d->u),
                                  inputUnit, d->rising ? tr("rising") : tr("falling"),
                                  QString::number(d->model, 'g', 4),
                                  QString::number(d->plant, 'g', 4)));
  }
}

}  // namespace airmotor
