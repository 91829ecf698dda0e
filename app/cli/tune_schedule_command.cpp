// `airmotor tune-schedule`: a PI tuned at the operating point of each region, written as a gain
// schedule for `airmotor control --schedule` (issue 25).
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QString>
#include <cmath>

#include "cli/args.h"
#include "cli/commands.h"
#include "cli/hardware_options.h"
#include "common/numbers.h"
#include "control/closed_loop.h"
#include "control/relay.h"
#include "control/tuning.h"
#include "io/atomic_file.h"
#include "io/plant_spec.h"
#include "io/schedule_json.h"
#include "io/stop_signals.h"
#include "plant/air_motor.h"

namespace airmotor::cli {

std::string tuneScheduleUsage() {
  return R"(usage: airmotor tune-schedule --plant sim[:PRESET]|MODEL.json[,...] --regions NAME,NAME,...
                              [--at R,R,...] [--method simc|itae|relay] [--rule zn|tl|simc]
                              [--limit L]
                              [--anti-windup none|clamp|backcalc] [--duration S]
                              [--overshoot-max P] [--variable setpoint|measurement]
                              [--blend switched|interpolated] [--hysteresis H] [--seed K]
                              [--json] --out FILE.json

Tunes a PI at the operating point of each region on the plant (the same tuner as control
--auto-tune: a static map, an FOPDT step test, SIMC, optionally refined for least ITAE of the
step into the region from the one below, the first from rest) and writes the gain schedule
FILE.json (docs/formats.md) that control --schedule runs.
  --plant          sim (the simulated air motor; every preset is the same motor) or a model
                   file, or one per region separated by commas (a model identified per region;
                   the limit and the units are the first one's)
  --regions        the regions in increasing speed: low, medium, high are the simulator's
                   (docs/plant-model.md section 9), each at the middle of its speed band with
                   its top as the boundary to the next; other names need --at
  --at R,...       the operating points, output units, one per region (default: the presets')
  --method         simc (default), itae (SIMC refined for least ITAE, overshoot at most
                   --overshoot-max) or relay (a relay test at each point, control --auto-tune
                   relay's, the gains by --rule zn, tl (default) or simc; one static map for all
                   the regions' biases when they share a plant)
  --limit L        the actuator limit every region's loop is tuned with (control's --limit)
  --anti-windup    of the tuning loops (default clamp)
  --duration S     s of each hold and step of the tuning (default 8)
  --variable       what the gains are scheduled on: setpoint (default) or measurement
  --blend          switched (default: the region's gains) or interpolated (linear between points)
  --hysteresis H   switched: output units a region's boundary must be passed by to leave it
  --seed K         seeds the plant's noise (default 1)
  --json           print {"out", "points": [{"name", "at", "kp", "ki", "up_to", "tuning", and
                   "itae", "overshoot_percent" (simc, itae) or "ultimate_gain",
                   "ultimate_period", "simulated_seconds" (its test), "map_seconds" (the shared
                   static map's) (relay)}]}
)";
}

int runTuneSchedule(const std::vector<std::string>& arguments, std::ostream& out,
                    std::ostream& err) {
  const OptionSpec spec{{"plant", "regions", "at", "method", "limit", "anti-windup", "duration",
                         "overshoot-max", "variable", "blend", "hysteresis", "seed", "out", "rule"},
                        {"json", "help"}};
  const auto usageError = [&err](const std::string& message) {
    err << "airmotor tune-schedule: " << message << '\n';
    return kUsage;
  };
  const auto failure = [&err](const std::string& message) {
    err << "airmotor tune-schedule: " << message << '\n';
    return kFailure;
  };
  Result<Args> parsed = Args::parse(arguments, spec);
  if (!parsed) return usageError(parsed.message());
  const Args& args = *parsed;
  if (args.flag("help")) {
    out << tuneScheduleUsage();
    return kSuccess;
  }
  Result<std::string> plantSpec = args.required("plant");
  if (!plantSpec) return usageError(plantSpec.message());
  Result<std::string> regionList = args.required("regions");
  if (!regionList) return usageError(regionList.message());
  Result<std::string> outPath = args.required("out");
  if (!outPath) return usageError(outPath.message());
  const std::vector<std::string> regions = splitText(*regionList, ',');
  std::vector<double> at;
  if (std::optional<std::string> list = args.value("at")) {
    for (const std::string& item : splitText(*list, ',')) {
      double v = 0.0;
      if (!parseFiniteNumber(item, v))
        return usageError("--at: '" + item + "' is not an operating point");
      at.push_back(v);
    }
    if (at.size() != regions.size())
      return usageError("--at: " + std::to_string(at.size()) + " operating points for " +
                        std::to_string(regions.size()) + " regions");
  }
  // The regions' operating points and boundaries: the presets' speed bands unless --at.
  ScheduleFile file;
  if (at.empty()) {
    Result<std::vector<ScheduledPoint>> presets = simulatorRegions(regions);
    if (!presets)
      return usageError("--regions: " + presets.message() +
                        "; give --at with an operating point for each region");
    file.schedule.points = std::move(presets).value();
  } else {
    for (std::size_t i = 0; i < regions.size(); ++i) {
      ScheduledPoint point;
      point.name = regions[i];
      point.at = at[i];
      file.schedule.points.push_back(point);
    }
  }
  const std::string methodName = args.value("method").value_or("simc");
  const bool relay = methodName == "relay";
  const std::optional<TuningMethod> method = parseTuningMethod(relay ? "simc" : methodName);
  if (!method) return usageError("--method: expected simc, itae or relay");
  if (args.has("rule") && !relay) return usageError("--rule goes with --method relay");
  const std::optional<RelayRule> rule = parseRelayRule(args.value("rule").value_or("tl"));
  if (!rule) return usageError("--rule: expected zn, tl or simc");
  const std::optional<AntiWindup> antiWindup =
      parseAntiWindup(args.value("anti-windup").value_or("clamp"));
  if (!antiWindup) return usageError("--anti-windup: expected none, clamp or backcalc");
  Result<double> duration = args.number("duration", 8.0);
  if (!duration || !(*duration > 0.0))
    return usageError("--duration: expected a positive time in s");
  Result<double> overshootMax = args.number("overshoot-max", 10.0);
  if (!overshootMax || !(*overshootMax >= 0.0))
    return usageError("--overshoot-max: expected a percentage >= 0");
  const std::string variable = args.value("variable").value_or("setpoint");
  if (variable != "setpoint" && variable != "measurement")
    return usageError("--variable: expected setpoint or measurement");
  file.schedule.variable =
      variable == "measurement" ? ScheduleVariable::Measurement : ScheduleVariable::Setpoint;
  const std::string blend = args.value("blend").value_or("switched");
  if (blend != "switched" && blend != "interpolated")
    return usageError("--blend: expected switched or interpolated");
  file.schedule.blend =
      blend == "interpolated" ? ScheduleBlend::Interpolated : ScheduleBlend::Switched;
  Result<double> hysteresis = args.number("hysteresis", 0.0);
  if (!hysteresis || !(*hysteresis >= 0.0))
    return usageError("--hysteresis: expected output units >= 0");
  file.schedule.hysteresis = *hysteresis;
  Result<long long> seed = args.integer("seed", 1, 0, 9'007'199'254'740'991LL);
  if (!seed) return usageError(seed.message());

  // One plant for every region, or one each (a model identified per region).
  const std::vector<std::string> plantSpecs = splitText(*plantSpec, ',');
  if (plantSpecs.size() != 1 && plantSpecs.size() != regions.size())
    return usageError("--plant: " + std::to_string(plantSpecs.size()) + " plants for " +
                      std::to_string(regions.size()) + " regions (give one, or one per region)");
  std::vector<PlantMaker> makers;
  for (const std::string& one : plantSpecs) {
    // Tuning runs its experiments as fast as the plant computes: never on a rig.
    if (isHardwareUri(one))
      return usageError("--plant: " + one +
                        ": tune-schedule runs unpaced, so not on a rig; tune on sim or a model");
    Result<PlantMaker> maker = plantMaker(one, std::nullopt, 0.0, std::uint64_t(*seed));
    if (!maker) return usageError("--plant: " + maker.message());
    makers.push_back(std::move(maker).value());
  }
  const auto plantOf = [&](std::size_t region) -> const PlantMaker& {
    return makers[makers.size() == 1 ? 0 : region];
  };
  const PlantMaker& makePlant = makers.front();
  StopSignals stopSignals;
  Result<std::unique_ptr<Plant>> probe = makePlant();
  if (!probe) return failure(probe.message());
  const SignalInfo in = (*probe)->input(), measured = (*probe)->output();
  InputRange limits{in.min, in.max};
  if (std::optional<std::string> text = args.value("limit")) {
    Result<InputRange> parsedLimit = parseLimit(*text, in, (*probe)->safeInput());
    if (!parsedLimit) return usageError(parsedLimit.message());
    limits = *parsedLimit;
  }
  file.plant = *plantSpec;
  file.inputUnit = in.unit;
  file.outputUnit = measured.unit;
  file.ts = (*probe)->ts();
  if (std::string e = file.schedule.validate(); !e.empty()) return usageError("--at: " + e);

  // The relay: one static map within the limits gives every region's bias.
  std::vector<StaticMapPoint> map;
  double mapSeconds = 0.0;
  if (relay && makers.size() == 1) {
    Result<std::unique_ptr<Plant>> mapPlant = makePlant();
    if (!mapPlant) return failure(mapPlant.message());
    Result<std::vector<StaticMapPoint>> swept = relayStaticMap(
        **mapPlant, limits, kRelayDefaultSettle, std::uint64_t(*seed), stopSignals.token());
    if (!swept) return failure(swept.message());
    map = std::move(swept).value();
    mapSeconds = relayMapSeconds(kRelayDefaultSettle);
  }
  TuningRequest base;
  base.method = *method;
  base.duration = *duration;
  base.limits = limits;
  base.antiWindup = *antiWindup;
  base.overshootMax = *overshootMax;
  base.seed = static_cast<std::uint64_t>(*seed);
  QJsonArray points;
  for (std::size_t i = 0; i < file.schedule.points.size(); ++i) {
    ScheduledPoint& point = file.schedule.points[i];
    const TuningRequest request = regionTuningRequest(base, file.schedule.points, i);
    QJsonObject o{{"name", QString::fromStdString(point.name)}, {"at", point.at}};
    std::string summary;
    if (relay) {
      RelayOptions ro;
      ro.setpoint = point.at;
      ro.limits = limits;
      ro.seed = static_cast<std::uint64_t>(*seed);
      ro.map = map;
      Result<RelayResult> tested = runRelayTest(plantOf(i), ro, stopSignals.token());
      if (!tested) return failure("region " + point.name + ": " + tested.message());
      const PiGains g = relayPiGains(*tested, *rule, file.ts);
      point.kp = g.kp;
      point.ki = g.ki;
      summary = tested->summary + " " + relayRuleName(*rule) + " PI.";
      o.insert("ultimate_gain", tested->ultimateGain);
      o.insert("ultimate_period", tested->ultimatePeriod);
      o.insert("simulated_seconds", tested->simulatedSeconds);
      o.insert("map_seconds", mapSeconds);
    } else {
      Result<TuningResult> tuned = suggestPiGains(plantOf(i), request, stopSignals.token());
      if (!tuned) return failure("region " + point.name + ": " + tuned.message());
      point.kp = tuned->gains.kp;
      point.ki = tuned->gains.ki;
      summary = tuned->summary;
      o.insert("itae", tuned->itae);
      o.insert("overshoot_percent", tuned->overshootPercent);
    }
    file.tuning.push_back(summary);
    o.insert("kp", point.kp);
    o.insert("ki", point.ki);
    o.insert("tuning", QString::fromStdString(summary));
    if (!std::isnan(point.upTo)) o.insert("up_to", point.upTo);
    points.append(o);
    if (!args.flag("json"))
      out << point.name << " at " << point.at << " " << measured.unit << ": " << summary << '\n';
  }
  if (std::string e = file.schedule.validate(); !e.empty())
    return failure("the tuned gains make no schedule: " + e);
  if (Status st = writeFileAtomically(QString::fromStdString(*outPath), scheduleToJson(file)); !st)
    return failure(st.message());
  if (args.flag("json")) {
    const QJsonObject o{{"out", QString::fromStdString(*outPath)}, {"points", points}};
    out << QJsonDocument(o).toJson(QJsonDocument::Compact).toStdString() << '\n';
  } else {
    out << "schedule of " << file.schedule.points.size() << " points to " << *outPath << '\n';
  }
  return kSuccess;
}

}  // namespace airmotor::cli
