// `airmotor acquire`: runs an excitation through a plant and records t,u,y as it goes.
#include <QJsonDocument>
#include <QJsonObject>
#include <QString>
#include <cmath>
#include <optional>

#include "cli/args.h"
#include "cli/commands.h"
#include "cli/hardware_options.h"
#include "cli/signal_options.h"
#include "io/csv.h"
#include "io/plant_spec.h"
#include "io/project_lock.h"
#include "io/project_recorder.h"
#include "io/stop_signals.h"
#include "plant/actuator.h"
#include "plant/sample_loop.h"

namespace airmotor::cli {

std::string acquireUsage() {
  return R"(usage: airmotor acquire (--plant sim[:PRESET] | --backend URI [--rig FILE.json])
                        (--signal ... | --input FILE.csv [--u COL])
                        [--ts S] --duration S [--realtime] [--seed K] [--json]
                        --out FILE.csv|PROJECT.airmotor [--name NAME]

Runs an excitation through the plant and records the columns t,u,y (u in the plant's input
units, DAC counts for the simulator; y its measured output, rev/min), writing every sample to
--out as it arrives: after a failure or Ctrl-C the file holds every sample recorded before it.
--out PROJECT.airmotor adds the record to a project file (created when missing) as a data set,
committed at least every 0.1 s; a record cut short is kept and marked interrupted, and the
workbench offers to recover it when it opens the project.
  --plant       sim = sim:low, sim:medium, sim:high (the simulated air motor at a preset), or
                sim:FILE.json (a preset file)
  --backend URI a rig: modbus-tcp://HOST:PORT[?unit=N] or modbus-rtu:///dev/ttyUSB0[?baud=B&unit=N]
                (airmotor-rig serves the simulator as one); the run is always paced (realtime)
  --rig FILE    the rig profile (default: the virtual rig's, resources/rigs/virtual-modbus.json)
  --input FILE  play the column --u (default u) of a CSV file instead of generating a signal
  --ts S        sample time (default: the preset's)
  --duration S  how long to record; floor(S / ts) samples
  --realtime    pace the loop to the sample time, as a real rig runs (default: as fast as
                the plant computes)
  --seed K      seeds the plant's noise and the signal (default 1)
  --name NAME   the data set's name in a project file (default: SIGNAL on PLANT, made unique
                by appending (2), (3) ...)
)" + signalOptionsUsage() +
         R"(  --min, --max  default: the preset's excitation levels (required with --backend)
  --json        print {"samples", "duration", "dropped", "overruns", "out", ...}
)";
}

int runAcquire(const std::vector<std::string>& arguments, std::ostream& out, std::ostream& err) {
  OptionSpec spec{
      {"plant", "backend", "rig", "replay", "input", "u", "t", "ts", "duration", "out", "name"},
      {"json", "help", "realtime"}};
  spec.values.insert(signalOptionNames().begin(), signalOptionNames().end());
  const auto usageError = [&err](const std::string& message) {
    err << "airmotor acquire: " << message << '\n';
    return kUsage;
  };
  const auto failure = [&err](const std::string& message) {
    err << "airmotor acquire: " << message << '\n';
    return kFailure;
  };
  Result<Args> parsed = Args::parse(arguments, spec);
  if (!parsed) return usageError(parsed.message());
  const Args& args = *parsed;
  if (args.flag("help")) {
    out << acquireUsage();
    return kSuccess;
  }
  if (args.has("replay"))
    return usageError("--replay: replaying a record is not in this build yet; use --plant sim");
  // A rig (--backend URI) or the simulator (--plant sim...).
  const bool hardware = args.has("backend");
  if (hardware && args.has("plant"))
    return usageError("give either --plant or --backend, not both");
  if (args.has("rig") && !hardware) return usageError("--rig goes with --backend URI");
  std::optional<RigProfile> rig;
  Result<std::string> plantSpec = hardware ? args.required("backend") : args.required("plant");
  if (!plantSpec) return usageError(plantSpec.message());
  Result<PlantPreset> preset = PlantPreset{};
  if (hardware) {
    if (!isHardwareUri(*plantSpec))
      return usageError("--backend: expected a URI (modbus-tcp://HOST:PORT), got '" + *plantSpec +
                        "'");
    Result<RigProfile> profile = hardwareProfile(*plantSpec, args.value("rig"));
    // A profile file that does not read is a bad file (exit 1), a URI without one a bad option.
    if (!profile)
      return args.has("rig") ? failure(profile.message()) : usageError(profile.message());
    rig = *profile;
    preset->spec = *plantSpec;
    preset->ts = rig->ts;
    if (args.has("signal") && !(args.has("min") && args.has("max")))
      return usageError("--backend: give the excitation levels --min and --max (" +
                        rig->input.unit + ")");
  } else {
    preset = describePlant(*plantSpec);
    if (!preset) {
      return simPresetFile(*plantSpec).empty() ? usageError("--plant: " + preset.message())
                                               : failure("--plant: " + preset.message());
    }
  }
  if (args.has("input") == args.has("signal"))
    return usageError("give either --signal (and its options) or --input FILE.csv");

  Result<double> ts = args.number("ts", preset->ts);
  if (!ts) return usageError(ts.message());
  if (*ts <= 0) return usageError("--ts: expected a positive number of seconds");
  if (!args.has("duration")) return usageError("--duration is required");
  Result<double> duration = args.number("duration", 0);
  if (!duration) return usageError(duration.message());
  const double count = std::floor(*duration / *ts + 1e-9);
  if (count < 1 || count > 1e9)
    return usageError("--duration: expected at least one sample time (" + std::to_string(*ts) +
                      " s) and at most 1e9 samples");
  const auto samples = static_cast<Eigen::Index>(count);
  Result<std::string> outPath = args.required("out");
  if (!outPath) return usageError(outPath.message());
  Result<long long> seed = args.integer("seed", 1, 0, 9'007'199'254'740'991LL);
  if (!seed) return usageError(seed.message());
  // A project is recorded into under its lock (issue 17): not while the workbench has it open,
  // nor by two acquisitions at once. Taken before any device is touched.
  std::unique_ptr<ProjectLock> lock;
  if (QString::fromStdString(*outPath).endsWith(QStringLiteral(".airmotor"))) {
    Result<std::unique_ptr<ProjectLock>> taken =
        ProjectLock::take(QString::fromStdString(*outPath), QStringLiteral("record into it"));
    if (!taken) return failure(taken.message());
    lock = std::move(taken).value();
  }

  // The input: generated, or a column of a file at the same sample time.
  Eigen::VectorXd input;
  std::string signalName;
  if (args.has("signal")) {
    ExcitationSpec s;
    s.min = preset->uMin;
    s.max = preset->uMax;
    s.seed = static_cast<std::uint64_t>(*seed);
    if (Status st = readSignalOptions(args, s); !st) return usageError(st.message());
    s.samples = samples;
    s.ts = *ts;
    Result<TimeSeries> signal = generateSignal(s, "u", "");
    if (!signal) return usageError(signal.message());
    input = signal->u();
    signalName = std::string(signalKindName(s.kind));
  } else {
    const std::string file = *args.value("input");
    CsvReadOptions read;
    read.inputColumns = {args.value("u").value_or("u")};
    read.outputColumns.clear();
    read.timeColumn = args.value("t").value_or("");
    read.ts = args.has("ts") ? *ts : 0.0;
    Result<TimeSeries> signal = readCsv(QString::fromStdString(file), read);
    if (!signal) return failure(signal.message());
    if (std::abs(signal->ts() - *ts) > 1e-9 * *ts) {
      return failure(file + ": sample time " + std::to_string(signal->ts()) +
                     " s differs from the acquisition's " + std::to_string(*ts) +
                     " s (give --ts, or resample the file)");
    }
    if (signal->size() < samples) {
      return failure(file + ": has " + std::to_string(signal->size()) + " samples, --duration " +
                     "needs " + std::to_string(samples));
    }
    input = signal->u().head(samples);
    signalName = "file " + file;
  }

  // Ctrl-C, SIGTERM or SIGHUP from here on ends the run after the current sample, the actuator
  // at its safe value and what was recorded on disk (a signal during the connection is seen at
  // the first sample).
  StopSignals stopSignals;
  Result<std::unique_ptr<Plant>> plant =
      hardware ? openHardwarePlant(*plantSpec, *rig)
               : openPlant(*plantSpec, static_cast<std::uint64_t>(*seed));
  if (!plant) return failure(plant.message());
  if (Status st = (*plant)->setTs(*ts); !st) return usageError("--ts: " + st.message());
  const SignalInfo in = (*plant)->input();
  const SignalInfo measured = (*plant)->output();

  std::string command = "airmotor acquire";
  for (const std::string& a : arguments)
    command += ' ' + a;
  Result<TimeSeries> layout = loopRecord(*ts, in, measured);
  const std::string recordName =
      args.value("name").value_or(signalName + " on " + (*plant)->name());
  Result<std::unique_ptr<RecordWriter>> writer =
      openRecordWriter(QString::fromStdString(*outPath),
                       withActuatorOf(layout->withMetadata("source", command)
                                          .withMetadata("plant", (*plant)->name())
                                          .withMetadata("signal", signalName)
                                          .withMetadata("seed", std::to_string(*seed)),
                                      **plant),
                       recordName);
  if (!writer) return failure(writer.message());

  SampleLoopOptions options;
  options.samples = samples;
  options.realtime = args.flag("realtime") || hardware;  // a rig runs in real time
  options.sink = [&writer](const LoopSample& s) {
    const double row[] = {s.u, s.y};
    return (*writer)->append(s.t, row);
  };
  const SampleLoopSummary summary =
      runSampleLoop(**plant, playSignal(std::move(input)), options, stopSignals.token());
  // A record cut short stays interrupted in a project file, for the workbench to offer.
  const Status closed =
      summary.end == LoopEnd::Completed ? (*writer)->close() : (*writer)->closeInterrupted();

  if (summary.end != LoopEnd::Completed) {
    return failure(runEndText(summary, stopSignals.receivedName()) + "; they are in " +
                   (*writer)->destination().toStdString());
  }
  if (!closed) return failure(closed.message());
  if (summary.safeStop.failed()) return failure(summary.safeStop.message);
  if (args.flag("json")) {
    QJsonObject o{{"samples", double(summary.samples)},
                  {"duration", double(summary.samples) * *ts},
                  {"dropped", 0},
                  {"overruns", double(summary.overruns)},
                  {"max_latency", summary.maxLatency},
                  {"wall_seconds", summary.wallSeconds},
                  {"ts", *ts},
                  {"plant", QString::fromStdString((*plant)->name())},
                  {"out", QString::fromStdString(*outPath)}};
    if (const auto* project = dynamic_cast<const ProjectRecorder*>(writer->get()))
      o.insert("dataset", QString::fromStdString(project->name()));
    if (std::optional<BackendStats> b = hardwareStats(**plant)) {
      o.insert("backend", QJsonObject{{"reads", double(b->reads)},
                                      {"writes", double(b->writes)},
                                      {"timeouts", double(b->timeouts)},
                                      {"retries", double(b->retries)},
                                      {"max_request_latency", b->maxLatency}});
    }
    out << QJsonDocument(o).toJson(QJsonDocument::Compact).toStdString() << '\n';
  } else {
    out << "recorded " << summary.samples << " samples (" << double(summary.samples) * *ts
        << " s) from " << (*plant)->name() << " to " << (*writer)->destination().toStdString()
        << '\n';
  }
  return kSuccess;
}

}  // namespace airmotor::cli
