// `airmotor control`: a PI step response around the simulator or an identified model.
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QString>
#include <cmath>
#include <limits>

#include "cli/args.h"
#include "cli/commands.h"
#include "cli/hardware_options.h"
#include "cli/model_plant_file.h"
#include "common/numbers.h"
#include "control/closed_loop.h"
#include "control/gain_schedule.h"
#include "control/relay.h"
#include "control/reversal.h"
#include "control/setpoint_profile.h"
#include "control/tuning.h"
#include "io/csv.h"
#include "io/csv_stream.h"
#include "io/model_json.h"
#include "io/plant_spec.h"
#include "io/schedule_json.h"
#include "io/step_metrics_json.h"
#include "io/stop_signals.h"
#include "plant/actuator.h"
#include "plant/model_plant.h"
#include "validate/metrics.h"

namespace airmotor::cli {

std::string controlUsage() {
  return R"(usage: airmotor control --plant sim[:PRESET]|MODEL.json|MODEL.fis|URI [--rig FILE.json]
                        (--kp X --ki Y | --auto-tune simc|itae|relay | --schedule FILE.json)
                        (--setpoint R | --profile SPEC) [--limit L]
                        [--anti-windup none|clamp|backcalc] [--tt S] --duration S [--ts S]
                        [--form position|velocity] [--rate R] [--overshoot-max P] [--realtime]
                        [--seed K] [--compare PLANT] [--reversing [--dead-band D]
                        [--stop-speed S] [--stop-time T] [--zero-band Z]] [--json] --out FILE.csv

Runs a PI loop from rest with a step of the setpoint to R at t = 0 (or the profile) and writes
the columns t,r,y,u,u_unsat (u applied, u_unsat the controller's request before the limit stage;
with --schedule also region, the operating point in force, 0 for the first). Samples go to
FILE.csv.partial as they happen; it becomes FILE.csv when the run completes.
  --plant          sim = sim:low, sim:medium, sim:high (the simulated air motor), or a model
                   file (the model as a plant, with the actuator range and rest value of the
                   plant its data came from when the file records them, else the input range it
                   was trained on, at rest at the end nearest zero), or a rig's URI:
                   modbus-tcp://HOST:PORT[?unit=N], modbus-rtu:///dev/ttyUSB0[?baud=B&unit=N]
                   (airmotor-rig serves the simulator as one); a rig always runs in real time
  --rig FILE       the rig profile for a URI (default: the virtual rig's, virtual-modbus)
  --kp, --ki       gains, input units per output unit (and per second for --ki); negative for
                   a plant whose output falls as its input rises (the air motor in the low region)
  --auto-tune      suggest the gains instead: simc (FOPDT step test, Skogestad's SIMC), relay
                   (Astrom-Hagglund: a relay with hysteresis about the input that holds the
                   setpoint makes the loop oscillate; its ultimate gain Ku and period Pu give
                   the PI by --rule zn (Ziegler-Nichols), tl (Tyreus-Luyben, default) or simc
                   (SIMC on the FOPDT with Ku, Pu and the static gain); --relay-amplitude D
                   (input units, default 10 % of the limits' span), --relay-hysteresis E
                   (output units, default 3 noise deviations), --relay-cycles N (default 4),
                   --relay-bias U (the relay's centre, default found on a static map),
                   --relay-settle S (each hold, default 5), --relay-max S (the relay's
                   longest run, default 60: then its last cycles), --relay-out FILE.csv (the
                   test's t,r,u,y); on a rig it runs paced on the open connection) or itae
                   (SIMC refined for least ITAE with overshoot <= --overshoot-max, default 10 %)
  --setpoint R     output units (rev/min for the air motor)
  --profile SPEC   the setpoint over time instead: steps:T0=R0,T1=R1,... (held from each time
                   in s), ramp:T0=R0,T1=R1,... (linear between them), staircase:R0,R1,.../DWELL
                   (each level DWELL s; --duration defaults to the staircase's length); each
                   step's metrics are reported, time measured from its start
  --reversing      a signed setpoint (a profile through zero, e.g. steps:0=300,8=-300): the PI
                   runs on magnitudes (|kp|, |ki|, |r| - |y|), the side of the H-bridge follows
                   the setpoint's sign, changed only after the shaft stood still (|y| <=
                   --stop-speed, default 5) for --stop-time s (default 0.25) with the bridge at
                   rest; --dead-band D (input units, default 0) is added to the PI's output when
                   it drives (the breakaway command, Tools > Static map); |r| <= --zero-band
                   (default 0) rests the bridge. y in FILE.csv is the signed speed. Not with
                   --schedule, --auto-tune or --compare
  --schedule FILE  a gain schedule (airmotor tune-schedule writes one; docs/formats.md): the
                   gains and range of each operating point, picked by the setpoint or the
                   measurement, switched or interpolated, changed bumplessly
  --limit L        actuator limit: |u| <= L, a share of the actuator's travel from rest ("33%",
                   the study's), or a range LO:HI; default the whole input range
  --anti-windup    none (default), clamp (conditional integration), backcalc (tracking, --tt)
  --tt S           back-calculation tracking time constant (default Ti / 2)
  --ts S           sample time (a model file records its own; needed only for one without)
  --form           position (default, u = Kp e + Ki Ts sum e) or velocity (incremental)
  --rate R         rate limit of the actuator, input units per second (default none)
  --realtime       pace the loop to the sample time (default: as fast as the plant computes)
  --seed K         seeds the plant's noise (default 1)
  --compare PLANT  run the same controller (gains, the limits in the first plant's counts,
                   anti-windup, form) on a second plant too -- sim[:PRESET], a rig's URI or a
                   model file -- from rest, into FILE.compare.csv, and report how closely the
                   first run's response follows it: closed_loop_fit_percent, 100 (1 - ||y1 - y2||
                   / ||y2 - mean(y2)||), MATLAB compare's fit of y1 against y2 (is the test bed
                   to be trusted?)
  --json           print the step metrics {"overshoot_percent", "rise_time", ...} and the gains,
                   "outside_training_share" (a model plant: the share of the samples whose u or
                   y lay outside the model's training range or in a 1/20 bin of it holding under
                   1 % of the training samples; null for another plant);
                   with --compare also "closed_loop_fit_percent" and "compare": the second run's
                   step metrics, "plant", "out", "samples"; with --profile "steps" (each step's
                   metrics with "t", "from", "to") and "itae_steps"; with --schedule "schedule";
                   with --auto-tune relay "relay"; with --reversing "reversal" (the user guide
                   lists their keys)
)";
}

namespace {

/// Where --compare's run goes: pi.csv -> pi.compare.csv.
std::string compareOutPath(const std::string& out) {
  const std::string suffix = ".csv";
  if (out.size() > suffix.size() &&
      out.compare(out.size() - suffix.size(), suffix.size(), suffix) == 0)
    return out.substr(0, out.size() - suffix.size()) + ".compare.csv";
  return out + ".compare.csv";
}

}  // namespace

int runControl(const std::vector<std::string>& arguments, std::ostream& out, std::ostream& err) {
  const OptionSpec spec{{"plant",
                         "kp",
                         "ki",
                         "auto-tune",
                         "setpoint",
                         "limit",
                         "anti-windup",
                         "tt",
                         "duration",
                         "ts",
                         "form",
                         "rate",
                         "overshoot-max",
                         "seed",
                         "out",
                         "rig",
                         "compare",
                         "profile",
                         "schedule",
                         "dead-band",
                         "stop-speed",
                         "stop-time",
                         "zero-band",
                         "rule",
                         "relay-amplitude",
                         "relay-hysteresis",
                         "relay-cycles",
                         "relay-out",
                         "relay-bias",
                         "relay-settle",
                         "relay-max"},
                        {"json", "help", "realtime", "reversing"}};
  const auto usageError = [&err](const std::string& message) {
    err << "airmotor control: " << message << '\n';
    return kUsage;
  };
  const auto failure = [&err](const std::string& message) {
    err << "airmotor control: " << message << '\n';
    return kFailure;
  };
  Result<Args> parsed = Args::parse(arguments, spec);
  if (!parsed) return usageError(parsed.message());
  const Args& args = *parsed;
  if (args.flag("help")) {
    out << controlUsage();
    return kSuccess;
  }
  Result<std::string> plantSpec = args.required("plant");
  if (!plantSpec) return usageError(plantSpec.message());
  const bool hardware = isHardwareUri(*plantSpec);
  if (args.has("rig") && !hardware) return usageError("--rig goes with --plant URI");
  const bool tune = args.has("auto-tune");
  const bool scheduled = args.has("schedule");
  if (args.flag("reversing")) {
    for (const char* other : {"schedule", "auto-tune", "compare"})
      if (args.has(other))
        return usageError(std::string("--reversing does not go with --") + other +
                          " in this build: give --kp and --ki");
  } else {
    for (const char* option : {"dead-band", "stop-speed", "stop-time", "zero-band"})
      if (args.has(option))
        return usageError(std::string("--") + option + " goes with --reversing");
  }
  if (hardware && tune && args.value("auto-tune") != "relay")
    return usageError(
        "--auto-tune: only relay runs on a rig (paced); simc and itae tune on sim or a model: "
        "give --kp and --ki");
  if (int(tune) + int(args.has("kp") || args.has("ki")) + int(scheduled) != 1)
    return usageError(
        "give one of --kp and --ki, --auto-tune simc|itae|relay or --schedule FILE.json");
  if (!tune && !scheduled && !(args.has("kp") && args.has("ki")))
    return usageError("--kp and --ki go together");
  std::optional<TuningMethod> method;
  const bool relay = tune && *args.value("auto-tune") == "relay";
  if (!relay)
    for (const char* option : {"rule", "relay-amplitude", "relay-hysteresis", "relay-cycles",
                               "relay-out", "relay-bias", "relay-settle", "relay-max"})
      if (args.has(option))
        return usageError(std::string("--") + option + " goes with --auto-tune relay");
  std::optional<RelayRule> rule = parseRelayRule(args.value("rule").value_or("tl"));
  if (!rule) return usageError("--rule: expected zn, tl or simc");
  Result<double> relayAmplitude = args.number("relay-amplitude", 0.0);
  if (!relayAmplitude || !(*relayAmplitude >= 0.0))
    return usageError("--relay-amplitude: expected a positive amplitude in input units");
  Result<double> relayHysteresis = args.number("relay-hysteresis", std::nan(""));
  if (!relayHysteresis || *relayHysteresis < 0.0)
    return usageError("--relay-hysteresis: expected output units >= 0");
  Result<long long> relayCycles = args.integer("relay-cycles", 4, 1, 100);
  if (!relayCycles) return usageError(relayCycles.message());
  Result<double> relayBias = args.number("relay-bias", std::nan(""));
  if (!relayBias) return usageError(relayBias.message());
  Result<double> relayMax = args.number("relay-max", 60.0);
  if (!relayMax || !(*relayMax > 0.0)) return usageError("--relay-max: expected a time in s");
  Result<double> relaySettle = args.number("relay-settle", 0.0);
  if (!relaySettle || !(*relaySettle >= 0.0))
    return usageError("--relay-settle: expected a time in s");
  if (tune && !relay) {
    method = parseTuningMethod(*args.value("auto-tune"));
    if (!method) return usageError("--auto-tune: expected simc, itae or relay");
  }
  Result<double> kp = args.number("kp", 0.0);
  if (!kp) return usageError(kp.message());
  Result<double> ki = args.number("ki", 0.0);
  if (!ki) return usageError(ki.message());
  if (args.has("setpoint") == args.has("profile"))
    return usageError("give --setpoint R or --profile SPEC");
  Result<double> setpoint = args.number("setpoint", 0.0);
  if (!setpoint) return usageError(setpoint.message());
  Result<SetpointProfile> profile =
      parseSetpointProfile(args.value("profile").value_or(exactNumber(*setpoint)));
  if (!profile) return usageError(profile.message());
  if (args.has("profile")) *setpoint = profile->values.front();  // what --auto-tune tunes at
  if (!args.has("duration") && !(profile->end > 0.0)) return usageError("--duration is required");
  Result<double> duration = args.number("duration", profile->end);
  if (!duration || !(*duration > 0.0))
    return usageError("--duration: expected a positive time in s");
  const std::optional<AntiWindup> antiWindup =
      parseAntiWindup(args.value("anti-windup").value_or("none"));
  if (!antiWindup) return usageError("--anti-windup: expected none, clamp or backcalc");
  Result<double> tt = args.number("tt", 0.0);
  if (!tt || !(*tt >= 0.0)) return usageError("--tt: expected a time constant >= 0 s");
  Result<double> tsOption = args.number("ts", 0.0);
  if (!tsOption || !(*tsOption >= 0.0)) return usageError("--ts: expected a positive number of s");
  const std::string form = args.value("form").value_or("position");
  if (form != "position" && form != "velocity")
    return usageError("--form: expected position or velocity");
  Result<double> rate = args.number("rate", 0.0);
  if (!rate || !(*rate >= 0.0)) return usageError("--rate: expected a rate limit >= 0 per s");
  Result<double> overshootMax = args.number("overshoot-max", 10.0);
  if (!overshootMax || !(*overshootMax >= 0.0))
    return usageError("--overshoot-max: expected a percentage >= 0");
  Result<long long> seed = args.integer("seed", 1, 0, 9'007'199'254'740'991LL);
  if (!seed) return usageError(seed.message());
  Result<std::string> outPath = args.required("out");
  if (!outPath) return usageError(outPath.message());

  // The plant: the simulator at a preset, a rig, or a model file run as a plant; --compare PLANT
  // the same loop on a second one.
  const bool simulator = plantSpec->rfind("sim", 0) == 0;
  const auto seedValue = static_cast<std::uint64_t>(*seed);
  Result<PlantMaker> makePlant = plantMaker(*plantSpec, args.value("rig"), *tsOption, seedValue);
  // A rig profile or preset file that does not read is a bad file (exit 1), not a bad option.
  if (!makePlant) {
    const std::string message = hardware ? makePlant.message() : "--plant: " + makePlant.message();
    return (hardware && args.has("rig")) || !simPresetFile(*plantSpec).empty()
               ? failure(message)
               : usageError(message);
  }
  const std::optional<std::string> compare = args.value("compare");
  PlantMaker makeComparePlant;
  if (compare) {
    Result<PlantMaker> maker = plantMaker(*compare, std::nullopt, *tsOption, seedValue);
    if (!maker) {
      const std::string message = "--compare: " + maker.message();
      return simPresetFile(*compare).empty() ? usageError(message) : failure(message);
    }
    makeComparePlant = *maker;
  }
  // Ctrl-C, SIGTERM or SIGHUP from here on ends the run after the current sample, the actuator
  // at its safe value and the samples so far in FILE.csv.partial.
  StopSignals stopSignals;
  Result<std::unique_ptr<Plant>> plant = (*makePlant)();
  if (!plant) return failure(plant.message());
  const SignalInfo in = (*plant)->input(), measured = (*plant)->output();
  InputRange limits{in.min, in.max};
  if (std::optional<std::string> text = args.value("limit")) {
    Result<InputRange> parsedLimit = parseLimit(*text, in, (*plant)->safeInput());
    if (!parsedLimit) return usageError(parsedLimit.message());
    limits = *parsedLimit;
  }

  // A gain schedule: its gains at the first setpoint start the loop; the scheduler changes them
  // from the first sample on.
  std::optional<ScheduleFile> schedule;
  if (scheduled) {
    Result<ScheduleFile> read = readScheduleFile(QString::fromStdString(*args.value("schedule")));
    if (!read) return failure("--schedule: " + read.message());
    schedule = std::move(read).value();
    if (!schedule->outputUnit.empty() && schedule->outputUnit != measured.unit)
      err << "airmotor control: warning: the schedule's operating points are in "
          << schedule->outputUnit << ", the plant measures " << measured.unit << '\n';
    GainScheduler first(schedule->schedule, limits);
    const ScheduledGains g = first.at(profile->at(0.0));
    *kp = g.kp;
    *ki = g.ki;
  }

  // Gains: given, or suggested.
  std::string tuningSummary;
  std::optional<RelayResult> relayTest;
  if (relay) {
    RelayOptions o;
    o.setpoint = *setpoint;
    o.amplitude = *relayAmplitude;
    o.hysteresis = *relayHysteresis;
    o.cycles = static_cast<int>(*relayCycles);
    o.limits = limits;
    o.seed = seedValue;
    o.bias = *relayBias;
    o.settle = *relaySettle;
    o.maxDuration = *relayMax;
    // A rig: on the connection already open, paced.
    o.realtime = hardware;
    Result<RelayResult> tested = hardware ? runRelayTest(**plant, o, stopSignals.token())
                                          : runRelayTest(*makePlant, o, stopSignals.token());
    if (!tested) return failure("--auto-tune relay: " + tested.message());
    relayTest = std::move(tested).value();
    const PiGains g = relayPiGains(*relayTest, *rule, (*plant)->ts());
    *kp = g.kp;
    *ki = g.ki;
    tuningSummary = relayTest->summary + " " + relayRuleName(*rule) +
                    " PI: Kp = " + roundedNumber(g.kp, 4) + ", Ki = " + roundedNumber(g.ki, 4) +
                    ".";
    if (std::optional<std::string> path = args.value("relay-out")) {
      Result<TimeSeries> record = TimeSeries::create(
          (*plant)->ts(), {{"r", measured.unit, relayTest->r}, {"u", in.unit, relayTest->u}},
          {{"y", measured.unit, relayTest->y}});
      if (!record) return failure("--relay-out: " + record.message());
      const TimeSeries tagged = withActuatorOf(
          record->withMetadata("source", "airmotor control --auto-tune relay"), **plant);
      if (Status st = writeCsv(QString::fromStdString(*path), tagged); !st)
        return failure("--relay-out: " + st.message());
    }
  } else if (tune) {
    TuningRequest request;
    request.method = *method;
    request.setpoint = *setpoint;
    request.duration = *duration;
    request.limits = limits;
    request.antiWindup = *antiWindup;
    request.tt = *tt;
    request.overshootMax = *overshootMax;
    request.seed = static_cast<std::uint64_t>(*seed);
    Result<TuningResult> suggestion = suggestPiGains(*makePlant, request);
    if (!suggestion) return failure("--auto-tune: " + suggestion.message());
    *kp = suggestion->gains.kp;
    *ki = suggestion->gains.ki;
    tuningSummary = suggestion->summary;
  }
  (*plant)->reset(static_cast<std::uint64_t>(*seed));
  PiOptions pi = loopPiOptions(**plant, *kp, *ki, limits, *antiWindup, *tt);
  pi.form = form == "velocity" ? PiForm::Velocity : PiForm::Position;
  // --reversing: the signed setpoint through the direction switch, the PI on magnitudes.
  std::optional<ReversalOptions> reversal;
  if (args.flag("reversing")) {
    ReversalOptions o;
    o.restInput = (*plant)->safeInput();
    o.limit = std::min(o.restInput - limits.min, limits.max - o.restInput);
    for (const auto& [name, target] : {std::pair<const char*, double*>{"dead-band", &o.deadBand},
                                       {"stop-speed", &o.stopSpeed},
                                       {"stop-time", &o.stopTime},
                                       {"zero-band", &o.zeroBand}}) {
      Result<double> v = args.number(name, *target);
      if (!v) return usageError(v.message());
      *target = *v;
    }
    if (!(o.limit > 0.0))
      return usageError("--reversing needs a limit on both sides of rest (" +
                        exactNumber(o.restInput) + " " + in.unit + "), e.g. --limit 900");
    if (std::string e = o.validate(); !e.empty()) return usageError("--reversing: " + e);
    reversal = o;
    pi = reversalPiOptions(pi, o);
  }
  if (std::string e = pi.validate(); !e.empty()) return usageError(e);
  std::string command = "airmotor control";
  for (const std::string& a : arguments)
    command += ' ' + a;
  ClosedLoopOptions loop;
  loop.duration = *duration;
  loop.setpoint = [p = *profile](double t) { return p.at(t); };
  loop.rateLimit = *rate;
  loop.realtime = args.flag("realtime") || hardware;  // a rig runs in real time
  // One run of the loop on `target`, every sample to PATH.partial as it happens, renamed to PATH
  // when the run completes; the error line (naming the file) when it does not.
  const auto runOn = [&](Plant& target, PiController& pid, const QString& path,
                         bool realtime) -> Result<ClosedLoopRun> {
    const QString partial = path + QStringLiteral(".partial");
    const SignalInfo targetIn = target.input(), targetOut = target.output();
    std::vector<Channel> outputs{
        {"y", targetOut.unit, {}}, {"u", targetIn.unit, {}}, {"u_unsat", targetIn.unit, {}}};
    std::optional<GainScheduler> scheduler;
    if (schedule) {
      scheduler.emplace(schedule->schedule, limits);
      outputs.push_back({"region", "", {}});
    }
    Result<TimeSeries> layout =
        TimeSeries::create(target.ts(), {{"r", targetOut.unit, {}}}, outputs);
    if (!layout) return layout.error();
    std::string regions;
    if (schedule)
      for (const ScheduledPoint& point : schedule->schedule.points)
        regions += (regions.empty() ? "" : ",") + point.name;
    TimeSeries head = *layout;
    for (const auto& [key, value] :
         {std::pair<const char*, std::string>{"profile", args.value("profile").value_or("")},
          {"schedule", args.value("schedule").value_or("")},
          {"regions", regions}})
      if (!value.empty()) head = head.withMetadata(key, value);
    Result<std::unique_ptr<CsvStreamWriter>> writer = CsvStreamWriter::open(
        partial, withActuatorOf(head.withMetadata("source", command)
                                    .withMetadata("plant", target.name())
                                    .withMetadata("kp", exactNumber(*kp))
                                    .withMetadata("ki", exactNumber(*ki))
                                    .withMetadata("anti_windup", antiWindupName(*antiWindup))
                                    .withMetadata("limit", exactNumber(limits.min) + ":" +
                                                               exactNumber(limits.max)),
                                target));
    if (!writer) return writer.error();
    ClosedLoopOptions o = loop;
    o.realtime = realtime;
    o.scheduler = scheduler ? &*scheduler : nullptr;
    std::optional<DirectionSwitch> direction;
    if (reversal) direction.emplace(*reversal, target.ts());
    o.reversal = direction ? &*direction : nullptr;
    o.sink = [&writer, &scheduler](double t, double r, double y, double u, double uUnsat) {
      if (scheduler) {
        const double row[] = {r, y, u, uUnsat, double(scheduler->lastRegion())};
        return (*writer)->append(t, row);
      }
      const double row[] = {r, y, u, uUnsat};
      return (*writer)->append(t, row);
    };
    ClosedLoopRun run = runClosedLoop(target, pid, o, stopSignals.token());
    const Status closed = (*writer)->close();
    if (run.loop.end != LoopEnd::Completed)
      return Error{runEndText(run.loop, stopSignals.receivedName()) + "; they are in " +
                   partial.toStdString()};
    if (!closed) return Error{closed.message()};
    if (run.loop.safeStop.failed()) return Error{run.loop.safeStop.message};
    QFile::remove(path);
    if (!QFile::rename(partial, path))
      return Error{path.toStdString() + ": cannot be written (the run is in " +
                   partial.toStdString() + ")"};
    return run;
  };

  PiController controller(pi);
  Result<ClosedLoopRun> ran =
      runOn(**plant, controller, QString::fromStdString(*outPath), loop.realtime);
  if (!ran) return failure(ran.message());
  const ClosedLoopRun& run = *ran;

  // --compare: the same controller -- gains, limits in counts, anti-windup, form -- on another
  // plant, and how closely the first run's response follows that one's.
  std::optional<ClosedLoopRun> other;
  std::string otherName, otherOut;
  double closedLoopFit = 0.0;
  if (compare) {
    Result<std::unique_ptr<Plant>> twin = makeComparePlant();
    if (!twin) return failure("--compare: " + twin.message());
    if (Status st = (*twin)->setTs((*plant)->ts()); !st)
      return failure("--compare: " + st.message());
    (*twin)->reset(static_cast<std::uint64_t>(*seed));
    PiOptions twinPi = loopPiOptions(**twin, *kp, *ki, limits, *antiWindup, *tt);
    twinPi.form = pi.form;
    PiController twinController(twinPi);
    otherName = (*twin)->name();
    otherOut = compareOutPath(*outPath);
    Result<ClosedLoopRun> second = runOn(**twin, twinController, QString::fromStdString(otherOut),
                                         loop.realtime || isHardwareUri(*compare));
    if (!second) return failure("--compare: " + second.message());
    other = std::move(second).value();
    const Eigen::Index n = std::min(other->y.size(), run.y.size());
    Result<ErrorMetrics> fit = errorMetrics(other->y.head(n), run.y.head(n), (*plant)->ts());
    if (!fit) return failure("--compare: " + fit.message());
    closedLoopFit = fit->fitPercent;
  }

  // A model plant: the share of the run spent where its training data was not (issue 19).
  double outsideShare = std::numeric_limits<double>::quiet_NaN();
  if (!hardware && !simulator) {
    Result<ModelData> data = readModelData(QString::fromStdString(*plantSpec));
    if (data && !data->coverage.empty())
      outsideShare = data->coverage.outsideShare(Eigen::MatrixXd(run.u), run.y);
  }

  const StepMetrics& m = run.metrics;
  // A profile: each step's metrics, time from its start; their ITAE summed.
  std::vector<ProfileStep> steps;
  double stepsItae = 0.0;
  if (args.has("profile")) {
    steps = profileSteps(run.r, run.y, run.u, run.uUnsat, (*plant)->ts());
    for (const ProfileStep& step : steps)
      stepsItae += step.metrics.itae;
  }
  // A schedule: how often the region changed and how long each was in force.
  int switches = 0;
  std::vector<double> timeIn(schedule ? schedule->schedule.points.size() : 0, 0.0);
  for (Eigen::Index k = 0; k < run.region.size(); ++k) {
    if (k > 0 && run.region(k) != run.region(k - 1)) ++switches;
    timeIn[static_cast<std::size_t>(run.region(k))] += (*plant)->ts();
  }
  // A reversal: the samples where u went from one side of rest to the other without resting.
  int sideChanges = 0, crossings = 0;
  if (reversal)
    for (Eigen::Index k = 1, last = 0; k < run.u.size(); ++k) {
      const double rest = reversal->restInput;
      if (run.u(k) == rest) continue;
      if (run.u(last) != rest && (run.u(k) > rest) != (run.u(last) > rest)) {
        ++sideChanges;
        if (k == last + 1) ++crossings;  // no sample at rest in between
      }
      last = k;
    }
  if (args.flag("json")) {
    QJsonObject o = stepMetricsToJson(m);
    if (reversal)
      o.insert("reversal", QJsonObject{{"dead_band", reversal->deadBand},
                                       {"stop_speed", reversal->stopSpeed},
                                       {"stop_time", reversal->stopTime},
                                       {"zero_band", reversal->zeroBand},
                                       {"stuck_seconds", run.stuckSeconds},
                                       {"side_changes", sideChanges},
                                       {"direct_side_changes", crossings}});
    if (args.has("profile")) {
      QJsonArray list;
      for (const ProfileStep& step : steps) {
        QJsonObject j = stepMetricsToJson(step.metrics);
        j.insert("t", step.t);
        j.insert("from", step.fromValue);
        j.insert("to", step.toValue);
        list.append(j);
      }
      o.insert("profile", QString::fromStdString(*args.value("profile")));
      o.insert("steps", list);
      o.insert("itae_steps", stepsItae);
    }
    if (schedule) {
      QJsonArray names, seconds;
      for (std::size_t i = 0; i < schedule->schedule.points.size(); ++i) {
        names.append(QString::fromStdString(schedule->schedule.points[i].name));
        seconds.append(timeIn[i]);
      }
      o.insert("schedule",
               QJsonObject{{"file", QString::fromStdString(*args.value("schedule"))},
                           {"variable", scheduleVariableName(schedule->schedule.variable)},
                           {"blend", scheduleBlendName(schedule->schedule.blend)},
                           {"regions", names},
                           {"seconds_in_region", seconds},
                           {"switches", switches}});
    }
    const QJsonObject settings{{"kp", *kp},
                               {"ki", *ki},
                               {"anti_windup", antiWindupName(*antiWindup)},
                               {"u_min", limits.min},
                               {"u_max", limits.max},
                               {"samples", double(run.loop.samples)},
                               {"ts", (*plant)->ts()},
                               {"plant", QString::fromStdString((*plant)->name())},
                               {"out", QString::fromStdString(*outPath)}};
    for (auto it = settings.begin(); it != settings.end(); ++it)
      o.insert(it.key(), it.value());
    if (!tuningSummary.empty()) o.insert("tuning", QString::fromStdString(tuningSummary));
    if (relayTest) {
      const RelayResult& t = *relayTest;
      o.insert("relay", QJsonObject{{"ultimate_gain", t.ultimateGain},
                                    {"ultimate_period", t.ultimatePeriod},
                                    {"oscillation_amplitude", t.oscillationAmplitude},
                                    {"amplitude", t.amplitude},
                                    {"hysteresis", t.hysteresis},
                                    {"bias", t.bias},
                                    {"process_gain", t.processGain},
                                    {"cycles", t.cycles},
                                    {"rule", relayRuleName(*rule)},
                                    {"simulated_seconds", t.simulatedSeconds},
                                    {"fopdt", QJsonObject{{"gain", t.model.gain},
                                                          {"time_constant", t.model.timeConstant},
                                                          {"dead_time", t.model.deadTime}}}});
    }
    o.insert("outside_training_share",
             std::isfinite(outsideShare) ? QJsonValue(outsideShare) : QJsonValue(QJsonValue::Null));
    if (other) {
      o.insert("closed_loop_fit_percent", closedLoopFit);
      QJsonObject c = stepMetricsToJson(other->metrics);
      c.insert("plant", QString::fromStdString(otherName));
      c.insert("out", QString::fromStdString(otherOut));
      c.insert("samples", double(other->loop.samples));
      c.insert("closed_loop_fit_percent", 100.0);  // the reference, against itself
      o.insert("compare", c);
    }
    if (loop.realtime) {
      o.insert("jitter_p50", run.loop.jitter.p50);
      o.insert("jitter_p99", run.loop.jitter.p99);
      o.insert("jitter_max", run.loop.jitter.max);
      o.insert("overruns", double(run.loop.overruns));
    }
    out << QJsonDocument(o).toJson(QJsonDocument::Compact).toStdString() << '\n';
  } else {
    if (!tuningSummary.empty()) out << tuningSummary << '\n';
    out << "PI Kp " << *kp << ", Ki " << *ki << " (" << antiWindupName(*antiWindup) << "), limits "
        << limits.min << " .. " << limits.max << " " << in.unit << ": overshoot "
        << m.overshootPercent << " %, settling " << m.settlingTime << " s, ITAE " << m.itae << "; "
        << run.loop.samples << " samples to " << *outPath << '\n';
    for (const ProfileStep& step : steps)
      out << "  step at " << step.t << " s from " << step.fromValue << " to " << step.toValue << " "
          << measured.unit << ": overshoot " << step.metrics.overshootPercent << " %, settling "
          << step.metrics.settlingTime << " s, ITAE " << step.metrics.itae << '\n';
    if (!steps.empty()) out << "  ITAE of the steps, each from its start: " << stepsItae << '\n';
    if (reversal)
      out << "  reversing: " << sideChanges << " changes of the bridge's side, each after "
          << reversal->stopTime << " s at rest; " << run.stuckSeconds
          << " s asked to move while stopped (|y| <= " << reversal->stopSpeed << " "
          << measured.unit << ")\n";
    if (schedule) {
      out << "  schedule " << *args.value("schedule") << " on the "
          << scheduleVariableName(schedule->schedule.variable) << ": " << switches << " switches;";
      for (std::size_t i = 0; i < timeIn.size(); ++i)
        out << ' ' << schedule->schedule.points[i].name << ' ' << timeIn[i] << " s";
      out << '\n';
    }
    if (std::isfinite(outsideShare) && outsideShare > 0.0)
      out << "warning: " << 100.0 * outsideShare
          << " % of the run drove the model where its training data was not (outside its "
             "range, or in a part of it the data hardly visited): its response there is a guess\n";
    if (other) {
      const StepMetrics& c = other->metrics;
      out << "the same loop on " << otherName << ": overshoot " << c.overshootPercent
          << " %, settling " << c.settlingTime << " s, ITAE " << c.itae << "; "
          << other->loop.samples << " samples to " << otherOut << "; closed-loop fit of "
          << (*plant)->name() << " against it " << closedLoopFit << " %\n";
    }
  }
  return kSuccess;
}

}  // namespace airmotor::cli
