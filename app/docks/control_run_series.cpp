#include "docks/control_run_series.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <iterator>
#include <utility>
#include <vector>

#include "control/step_metrics.h"
#include "io/schedule_json.h"
#include "io/step_metrics_json.h"
#include "plant/actuator.h"

namespace airmotor {
namespace {

// Numbers kept as metadata text are written with 17 significant digits: they read back exact.
std::string exact(double v) {
  return QString::number(v, 'g', 17).toStdString();
}

double number(const std::map<std::string, std::string>& m, const char* key) {
  const auto it = m.find(key);
  return it == m.end() ? 0.0 : QString::fromStdString(it->second).toDouble();
}

std::string text(const std::map<std::string, std::string>& m, const char* key) {
  const auto it = m.find(key);
  return it == m.end() ? std::string() : it->second;
}

// The settings a run starts with, as the metadata keys of docs/formats.md.
std::vector<std::pair<std::string, std::string>> settingsMetadata(const ControlRunRecord& run) {
  return {
      {"name", run.name.toStdString()},
      {"plant", run.plant.toStdString()},
      {"kp", exact(run.kp)},
      {"ki", exact(run.ki)},
      {"setpoint", exact(run.setpoint)},
      {"tt", exact(run.tt)},
      {"anti_windup", antiWindupName(run.antiWindup)},
      {"limit_min", exact(run.limits.min)},
      {"limit_max", exact(run.limits.max)},
      {"input_name", run.input.name},
      {"input_min", exact(run.input.min)},
      {"input_max", exact(run.input.max)},
      {"output_name", run.output.name},
      {"output_min", exact(run.output.min)},
      {"output_max", exact(run.output.max)},
      {"record", run.recordPath.toStdString()},
  };
}

// What a run followed besides fixed gains and a step: its profile, its schedule (the schedule
// file's JSON, compact) and its regions' names.
void addPlanMetadata(std::vector<std::pair<std::string, std::string>>& fields,
                     const ControlRunRecord& run) {
  if (!run.profile.isEmpty()) fields.emplace_back("profile", run.profile.toStdString());
  if (run.schedule) {
    ScheduleFile file;
    file.schedule = *run.schedule;
    file.inputUnit = run.input.unit;
    file.outputUnit = run.output.unit;
    file.ts = run.ts;
    fields.emplace_back(
        "schedule",
        QJsonDocument::fromJson(scheduleToJson(file)).toJson(QJsonDocument::Compact).toStdString());
  }
  if (!run.regions.isEmpty()) fields.emplace_back("regions", run.regions.join(',').toStdString());
}

// The channels of a run in a project: r, u, u_unsat[, region] (inputs), y (output).
std::vector<Channel> inputChannels(const ControlRunRecord& run, bool withSamples) {
  const ClosedLoopRun& r = run.result;
  const std::string in = run.input.unit, out = run.output.unit;
  const auto values = [withSamples](const Eigen::VectorXd& v) {
    return withSamples ? v : Eigen::VectorXd();
  };
  std::vector<Channel> channels{
      {"r", out, values(r.r)}, {"u", in, values(r.u)}, {"u_unsat", in, values(r.uUnsat)}};
  if (!run.regions.isEmpty())
    channels.push_back(
        {"region", "",
         withSamples && r.region.size() == r.y.size()
             ? Eigen::VectorXd(r.region.cast<double>())
             : Eigen::VectorXd(Eigen::VectorXd::Constant(withSamples ? r.y.size() : 0, -1.0))});
  return channels;
}

}  // namespace

Result<ProjectSeries> runToSeries(const ControlRunRecord& run, int index) {
  const ClosedLoopRun& r = run.result;
  const std::string out = run.output.unit;
  Result<TimeSeries> s = TimeSeries::create(run.ts, inputChannels(run, true), {{"y", out, r.y}},
                                            r.t.size() > 0 ? r.t[0] : 0.0);
  if (!s) return Error{s.message()};
  QJsonArray changes;
  for (const ControlLiveChange& c : run.changes) {
    changes.append(QJsonObject{{"k", double(c.k)},
                               {"t", c.t},
                               {"kp", c.kp},
                               {"ki", c.ki},
                               {"setpoint", c.setpoint},
                               {"anti_windup", QString::fromLatin1(antiWindupName(c.antiWindup))},
                               {"tt", c.tt}});
  }
  std::vector<std::pair<std::string, std::string>> fields = settingsMetadata(run);
  addPlanMetadata(fields, run);
  const std::pair<const char*, std::string> ending[] = {
      {"end", r.loop.end == LoopEnd::Completed   ? "completed"
              : r.loop.end == LoopEnd::Cancelled ? "cancelled"
                                                 : "failed"},
      {"message", r.loop.message},
      {"metrics",
       QJsonDocument(stepMetricsToJson(r.metrics)).toJson(QJsonDocument::Compact).toStdString()},
      {"changes", QJsonDocument(changes).toJson(QJsonDocument::Compact).toStdString()},
  };
  fields.insert(fields.end(), std::begin(ending), std::end(ending));
  TimeSeries data = *s;
  for (const auto& [key, value] : fields)
    data = data.withMetadata(key, value);
  return ProjectSeries{"run " + std::to_string(index + 1), std::move(data), true};
}

ControlRunRecord runFromSeries(const ProjectSeries& s) {
  const auto& m = s.data.metadata();
  ControlRunRecord run;
  run.name = QString::fromStdString(text(m, "name"));
  run.plant = QString::fromStdString(text(m, "plant"));
  run.kp = number(m, "kp");
  run.ki = number(m, "ki");
  run.setpoint = number(m, "setpoint");
  run.tt = number(m, "tt");
  run.antiWindup = parseAntiWindup(text(m, "anti_windup")).value_or(AntiWindup::None);
  run.limits = {number(m, "limit_min"), number(m, "limit_max")};
  const TimeSeries& d = s.data;
  const auto channel = [&d](const char* name) {
    const Channel* c = d.find(name);
    return c ? c->values : Eigen::VectorXd(Eigen::VectorXd::Zero(d.size()));
  };
  const Channel* y = d.find("y");
  run.input = {text(m, "input_name"), d.find("u") ? d.find("u")->unit : "", number(m, "input_min"),
               number(m, "input_max")};
  run.output = {text(m, "output_name"), y ? y->unit : "", number(m, "output_min"),
                number(m, "output_max")};
  run.ts = d.ts();
  run.result.t = d.timeVector();
  run.result.r = channel("r");
  run.result.y = channel("y");
  run.result.u = channel("u");
  run.result.uUnsat = channel("u_unsat");
  run.profile = QString::fromStdString(text(m, "profile"));
  if (const std::string regions = text(m, "regions"); !regions.empty())
    run.regions = QString::fromStdString(regions).split(QLatin1Char(','));
  if (const Channel* region = d.find("region"); region && !run.regions.isEmpty())
    run.result.region = region->values.cast<int>();
  if (const std::string schedule = text(m, "schedule"); !schedule.empty())
    if (Result<ScheduleFile> file = scheduleFromJson(QByteArray::fromStdString(schedule), s.name))
      run.schedule = file->schedule;
  const std::string end = text(m, "end");
  if (end.empty()) {
    // Streamed into the project and never saved with its end: what its samples say.
    run.result.metrics =
        stepMetrics(run.result.r, run.result.y, run.result.u, run.result.uUnsat, run.ts);
    run.result.loop.end = s.complete ? LoopEnd::Completed : LoopEnd::Failed;
    if (!s.complete)
      run.result.loop.message =
          "interrupted: the workbench stopped during the run; the samples recorded until then "
          "are kept";
  } else {
    run.result.metrics = stepMetricsFromJson(
        QJsonDocument::fromJson(QByteArray::fromStdString(text(m, "metrics"))).object());
    run.result.loop.end = end == "cancelled" ? LoopEnd::Cancelled
                          : end == "failed"  ? LoopEnd::Failed
                                             : LoopEnd::Completed;
    run.result.loop.message = text(m, "message");
  }
  run.result.loop.samples = d.size();
  for (const QJsonValue& v :
       QJsonDocument::fromJson(QByteArray::fromStdString(text(m, "changes"))).array()) {
    const QJsonObject c = v.toObject();
    run.changes.push_back({Eigen::Index(c.value("k").toDouble()), c.value("t").toDouble(),
                           c.value("kp").toDouble(), c.value("ki").toDouble(),
                           c.value("setpoint").toDouble(),
                           parseAntiWindup(c.value("anti_windup").toString().toStdString())
                               .value_or(AntiWindup::None),
                           c.value("tt").toDouble()});
  }
  run.recordPath = QString::fromStdString(text(m, "record"));
  return run;
}

Result<TimeSeries> runStreamLayout(const ControlRunRecord& run, const Plant& plant) {
  Result<TimeSeries> s =
      TimeSeries::create(run.ts, inputChannels(run, false), {{"y", run.output.unit, {}}});
  if (!s) return s.error();
  TimeSeries layout = withActuatorOf(*s, plant);
  std::vector<std::pair<std::string, std::string>> fields = settingsMetadata(run);
  addPlanMetadata(fields, run);
  for (const auto& [key, value] : fields)
    layout = layout.withMetadata(key, value);
  return layout;
}

}  // namespace airmotor
