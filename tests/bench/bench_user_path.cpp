// The user's path against the engine (issue 21, item 1): the problem of bench_narx (narendra_1k,
// 4-15-1 tanh NARX MLP, lags y(k-1), y(k-2), u(k-1), u(k-2), min-max scaling on the estimation
// half, Levenberg-Marquardt, 500 epochs, seeds 0 .. SEEDS-1) trained three ways, seed by seed in
// the same run:
//   engine  fitModel() called as bench_narx calls it (its FitResult::seconds);
//   job     fitModel() on a Job with a progress callback that posts every epoch to the job's
//           thread, as the Training dock runs it (TrainingDock::train), timed from Job::start()
//           to Job::finished (and its FitResult::seconds);
//   dock    the Training dock itself (TrainingDock::train on the offscreen platform, its plot
//           updated every epoch), timed from train() to trainingFinished; its train_seconds
//           are the trainer's own (TrainingSummary::seconds), the dock shows no other;
//   cli     the `airmotor train` process with the same problem (--holdout HOLDOUT), its
//           train_seconds, and the wall time of the whole process (start-up, reading the CSV,
//           writing the model, exit).
// One JSON line per seed and case, then one with the medians and the ratios to the engine's
// (the median over seeds of each seed's ratio: the four runs of a seed follow one another, in
// an order that rotates from seed to seed). The engine's fit of seed 0 is the first fit in
// this process ("first_fit": true).
//   bench_user_path [DATASET.csv] [SEEDS] [trainlm|trust-region] [HOLDOUT] [AIRMOTOR]
//   (default ../shared/bench/data/narendra_1k.csv, 5 seeds, trust-region, holdout 0 as bench_narx,
//   the airmotor built beside it; another AIRMOTOR, e.g. an older build, is timed in its place)
// Exit code 1 when a case fails or the three do not end at the same training MSE.
#include <QApplication>
#include <QEventLoop>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QSignalSpy>
#include <QString>
#include <QStringList>
#include <QTemporaryDir>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "docks/training_dock.h"
#include "io/csv.h"
#include "jobs/job.h"
#include "signal/split.h"
#include "train/fit.h"

using namespace airmotor;

namespace {

using Clock = std::chrono::steady_clock;

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n == 0 ? 0.0 : n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

double secondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

struct Run {
  double seconds = 0.0;  // the fit's own time (FitResult::seconds, the CLI's train_seconds)
  double wall = 0.0;     // job: start() to finished; cli: the whole process
  double mse = 0.0;      // OSA MSE on the estimation part (the CLI's osa_mse_train)
  int epochs = 0;
};

double osaTrainMse(const FitResult& fit, const TimeSeries& estimation) {
  const Model& m = *fit.model;
  return predictionMse(estimation.y(), m.predictOsa(estimation), m.structure().maxLag());
}

// The Training dock's way: fitModel on the Job's worker thread, every epoch posted to the GUI
// thread (here only counted), the result handed over by a post, the end by Job::finished.
Result<Run> onJob(const TimeSeries& estimation, const FitOptions& o) {
  Job job;
  std::shared_ptr<Result<FitResult>> result;
  int delivered = 0;
  QEventLoop loop;
  QObject::connect(&job, &Job::finished, &loop, &QEventLoop::quit);
  QObject::connect(&job, &Job::failed, &loop, &QEventLoop::quit);
  const auto start = Clock::now();
  job.start([&](std::stop_token stop) {
    auto fit = std::make_shared<Result<FitResult>>(fitModel(
        estimation, nullptr, o, [&](const EpochRecord&) { job.post([&] { ++delivered; }); }, stop));
    job.post([&result, fit] { result = fit; });
    return Status{};
  });
  loop.exec();
  Run run;
  run.wall = secondsSince(start);
  if (!result || !*result) return Error{result ? result->message() : "the job gave no result"};
  run.seconds = (*result)->seconds;
  run.epochs = (*result)->summary.epochs;
  run.mse = osaTrainMse(**result, estimation);
  if (delivered < run.epochs) return Error{"the job delivered fewer epochs than it trained"};
  return run;
}

// The Training dock: its options set to `o`, trained, waited for.
Result<Run> onDock(TrainingDock& dock, const FitOptions& o, const TimeSeries& estimation) {
  dock.setOptions(o);
  const FitOptions set = dock.options();
  if (set.seed != o.seed || set.holdout != o.holdout || set.lmStrategy != o.lmStrategy ||
      set.epochs != o.epochs || set.hidden != o.hidden || set.restarts != o.restarts)
    return Error{"the Training dock did not take the options"};
  QSignalSpy finished(&dock, &TrainingDock::trainingFinished);
  const std::size_t before = dock.models().size();
  const auto start = Clock::now();
  if (!dock.train())
    return Error{"the Training dock did not start: " + dock.statusText().toStdString()};
  while (finished.isEmpty())
    finished.wait(60'000);
  Run run;
  run.wall = secondsSince(start);
  if (!finished.front().front().toBool() || dock.models().size() != before + 1)
    return Error{"the Training dock failed: " + dock.statusText().toStdString()};
  const TrainingDock::TrainedModel& m = dock.models().back();
  run.seconds = m.summary.seconds;
  run.epochs = m.summary.epochs;
  run.mse =
      predictionMse(estimation.y(), m.model->predictOsa(estimation), m.model->structure().maxLag());
  return run;
}

Result<Run> onCli(const QString& cli, const QString& data, const QString& out,
                  const FitOptions& o) {
  QProcess process;
  QStringList args{"train",
                   "--data",
                   data,
                   "--model",
                   "mlp",
                   "--ny",
                   QString::number(o.structure.ny),
                   "--nu",
                   QString::number(o.structure.nu),
                   "--nk",
                   QString::number(o.structure.nk),
                   "--hidden",
                   QString::number(o.hidden.front()),
                   "--lm-strategy",
                   QString::fromUtf8(lmStrategyName(o.lmStrategy)),
                   "--epochs",
                   QString::number(o.epochs),
                   "--seed",
                   QString::number(o.seed),
                   "--holdout",
                   QString::number(o.holdout, 'g', 17),
                   "--restarts",
                   QString::number(o.restarts),
                   "--json",
                   "--out",
                   out};
  if (!o.ensemble) args << "--no-ensemble";
  const auto start = Clock::now();
  process.start(cli, args);
  if (!process.waitForFinished(600'000) || process.exitStatus() != QProcess::NormalExit ||
      process.exitCode() != 0)
    return Error{"airmotor train failed: " + process.readAllStandardError().toStdString()};
  Run run;
  run.wall = secondsSince(start);
  const QJsonObject json = QJsonDocument::fromJson(process.readAllStandardOutput()).object();
  run.seconds = json.value("train_seconds").toDouble(-1.0);
  run.epochs = json.value("epochs").toInt(-1);
  run.mse = json.value("osa_mse_train").toDouble(-1.0);
  if (run.seconds < 0.0) return Error{"airmotor train printed no train_seconds"};
  return run;
}

}  // namespace

int main(int argc, char** argv) {
  // The dock is a widget: on the offscreen platform unless one is set.
  if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
  QApplication app(argc, argv);
  const QString path =
      argc > 1 ? QString::fromLocal8Bit(argv[1])
               : QStringLiteral(AIRMOTOR_SOURCE_DIR "/../shared/bench/data/narendra_1k.csv");
  const int seeds = argc > 2 ? std::max(1, std::atoi(argv[2])) : 5;
  const std::optional<LmStrategy> strategy = parseLmStrategy(argc > 3 ? argv[3] : "trust-region");
  if (!strategy) {
    std::fprintf(stderr, "bench_user_path: unknown strategy '%s'\n", argv[3]);
    return 2;
  }
  const double holdout = argc > 4 ? std::atof(argv[4]) : 0.0;
  const QString program = argc > 5 ? QString::fromLocal8Bit(argv[5]) : QStringLiteral(AIRMOTOR_CLI);
  Result<TimeSeries> data = readCsv(path);
  if (!data) {
    std::fprintf(stderr, "bench_user_path: %s\n", data.message().c_str());
    return 1;
  }
  Result<DataSplit> parts = splitByFraction(*data, 0.5);
  if (!parts) {
    std::fprintf(stderr, "bench_user_path: %s\n", parts.message().c_str());
    return 1;
  }
  QTemporaryDir scratch;
  TrainingDock dock;
  dock.setData(*data, QStringLiteral("bench"));
  dock.setSplit(0.5);
  constexpr int kCases = 4;
  const char* names[kCases] = {"engine", "job", "dock", "cli"};
  std::vector<double> seconds[kCases], wall[kCases];
  // Per seed, to the engine's seconds.
  std::vector<double> jobRatio, dockRatio, cliRatio, processRatio;
  bool same = true;
  for (int seed = 0; seed < seeds; ++seed) {
    // bench_narx's options (its restarts = 1), and the hold-out asked for.
    FitOptions o;
    o.structure = {2, 2, 1, 1};
    o.hidden = {15};
    o.algorithm = Algorithm::Lm;
    o.lmStrategy = *strategy;
    o.epochs = 500;
    o.seed = static_cast<std::uint64_t>(seed);
    o.holdout = holdout;
    // The cases in turn, the first one moving on by one each seed: the fit that follows
    // another process or fit runs measurably faster or slower than the next (by ~10 % here),
    // and rotating the order spreads that over all four cases.
    const auto onEngine = [&]() -> Result<Run> {
      const auto start = Clock::now();
      Result<FitResult> fit = fitModel(parts->estimation, nullptr, o);
      if (!fit) return fit.error();
      Run run;
      run.wall = secondsSince(start);
      run.seconds = fit->seconds;
      run.epochs = fit->summary.epochs;
      run.mse = osaTrainMse(*fit, parts->estimation);
      return run;
    };
    Run runs[kCases];
    for (int i = 0; i < kCases; ++i) {
      const int c = (i + seed) % kCases;
      Result<Run> r = c == 0   ? onEngine()
                      : c == 1 ? onJob(parts->estimation, o)
                      : c == 2 ? onDock(dock, o, parts->estimation)
                               : onCli(program, path, scratch.filePath("model.json"), o);
      if (!r) {
        std::fprintf(stderr, "bench_user_path: %s: %s\n", names[c], r.message().c_str());
        return 1;
      }
      runs[c] = *r;
    }
    for (int c = 0; c < kCases; ++c) {
      // The CLI prints 17 significant digits: the same training MSE is the same double.
      const bool match = runs[c].mse == runs[0].mse && runs[c].epochs == runs[0].epochs;
      same = same && match;
      seconds[c].push_back(runs[c].seconds);
      wall[c].push_back(runs[c].wall);
      std::printf(
          "{\"bench\":\"user_path\",\"case\":\"%s\",\"strategy\":\"%s\",\"holdout\":%g,"
          "\"dataset\":\"%s\",\"seed\":%d,\"first_fit\":%s,\"train_seconds\":%.6g,"
          "\"wall_seconds\":%.6g,\"epochs\":%d,\"osa_mse_train\":%.17g,\"same_as_engine\":%s}\n",
          names[c], lmStrategyName(*strategy), holdout, path.toUtf8().constData(), seed,
          c == 0 && seed == 0 ? "true" : "false", runs[c].seconds, runs[c].wall, runs[c].epochs,
          runs[c].mse, match ? "true" : "false");
      std::fflush(stdout);
    }
    jobRatio.push_back(runs[1].seconds / runs[0].seconds);
    dockRatio.push_back(runs[2].wall / runs[0].seconds);
    cliRatio.push_back(runs[3].seconds / runs[0].seconds);
    processRatio.push_back(runs[3].wall / runs[0].seconds);
  }
  std::printf(
      "{\"bench\":\"user_path_median\",\"strategy\":\"%s\",\"holdout\":%g,\"dataset\":\"%s\","
      "\"cli\":\"%s\","
      "\"seeds\":%d,\"engine_train_seconds\":%.6g,\"job_train_seconds\":%.6g,"
      "\"job_wall_seconds\":%.6g,\"dock_wall_seconds\":%.6g,\"cli_train_seconds\":%.6g,"
      "\"cli_process_seconds\":%.6g,\"job_over_engine\":%.4g,\"dock_wall_over_engine\":%.4g,"
      "\"cli_over_engine\":%.4g,\"cli_process_over_engine\":%.4g,\"same_results\":%s}\n",
      lmStrategyName(*strategy), holdout, path.toUtf8().constData(), program.toUtf8().constData(),
      seeds, median(seconds[0]), median(seconds[1]), median(wall[1]), median(wall[2]),
      median(seconds[3]), median(wall[3]), median(jobRatio), median(dockRatio), median(cliRatio),
      median(processRatio), same ? "true" : "false");
  return same ? 0 : 1;
}
