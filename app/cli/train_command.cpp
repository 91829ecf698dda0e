// `airmotor train`: fits a NARX model to a data file and writes it as JSON.
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QString>
#include <chrono>
#include <cmath>
#include <limits>

#include "cli/args.h"
#include "cli/commands.h"
#include "cli/data_options.h"
#include "cli/fit_options.h"
#include "io/mimo_json.h"
#include "io/model_json.h"
#include "signal/split.h"
#include "train/fit.h"
#include "train/mimo_fit.h"

namespace airmotor::cli {

std::string trainUsage() {
  return R"(usage: airmotor train --data FILE.csv... [--validation FILE.csv... | --split 0.5]
                      --model mlp|elman|arx|anfis [--ny 2] [--nu 2] [--nk 1] [--hidden 15]
                      [--algorithm lm|gd|gda|hybrid] [--lm-strategy trainlm|trust-region]
                      [--mfs 2] [--mf gbell|gauss|trimf|trapmf]
                      [--init nguyen-widrow|initnw] [--epochs 500] [--seed K] [--restarts R]
                      [--ensemble | --no-ensemble] [--linear]
                      [--u COL[,COL]] [--y COL] [--t COL] [--ts S] [--resample linear|zoh]
                      [--json] --out MODEL.json

Fits a NARX model y(k) = f(y(k-1..k-ny), u(k-nk..k-nk-nu+1)) to the estimation part of the data
and writes it as JSON. The estimation part is the first --split of --data (default 0.5), or all of
--data when --validation gives the test set; the rest is the test set.
  --model       mlp: multilayer perceptron (tansig hidden layer(s), linear output)
                elman: Elman recurrent network; arx: linear ARX by least squares;
                anfis: first-order TSK ANFIS on a grid of --mfs membership functions (--mf,
                default gbell) per regressor, trained by hybrid learning (default) or gd;
                --ridge X regularises its least-squares consequents (default: the one of
                1e-9, 1e-7, 1e-5, 1e-3, 1e-1 whose first fit free-runs best on the hold-out;
                1e-9 without a hold-out); an ANFIS with more parameters than half the training
                samples is refused unless --force (use --init subclust or fewer --mfs); its
                gbell slopes step in units of 1 / their regressor's range, so that training is
                the same in any unit; --matlab-steps steps them as MATLAB's anfis does
  --hidden N    hidden neurons (default 15); --hidden 10,5 gives two MLP layers; --hidden 0
                an MLP without hidden layers (one linear neuron)
  --linear      MLP with a linear bypass: y = ARX(regressors) + MLP(regressors), the ARX part
                started from the least-squares fit, the network's output weights from zero,
                trained together, so that no start is worse than the ARX model; it extrapolates
                linearly outside the training data, so a model to control a plant beyond the
                identified inputs is better without it. --linear --ensemble fits the cascaded
                tanks best (tests/bench/README.md)
  --algorithm   lm: Levenberg-Marquardt (default), br: Levenberg-Marquardt with Bayesian
                regularisation (MATLAB's trainbr; the held-out part then watches but does not
                stop it), gd: gradient descent, gda: adaptive rate, hybrid: Jang's hybrid
                learning (ANFIS, its default)
  --weight-decay L  lm: minimise SSE + L ||w||^2 (normalised units; default 0)
  --lm-strategy trust-region: Moré's trust region as MINPACK (default: MINPACK's minima);
                trainlm: mu x10 / x0.1 as MATLAB's trainlm (the study's; the default with
                --algorithm br or --weight-decay, which take it)
  --init        MLP initial weights: nguyen-widrow (the 1990 paper's, default) or initnw
                (MATLAB's: twice the row length, evenly spread biases); ANFIS: grid (default)
                or subclust (subtractive clustering, one rule per cluster, --radius 0.5)
  --epochs N    epoch limit (default 500); --restarts R starts from R seeds (default 16 for
                mlp, 1 otherwise), keeps the best, or for mlp combines them (--ensemble)
  --ensemble    MLP (the default; --no-ensemble keeps the best start instead): combine the
                --restarts into one: the model is the mean of their networks, as one network
                of R x hidden neurons (a start whose held-out free run is not finite, is over
                10x the best start's, or whose linear part is unstable left out), each start
                checked on the whole estimation part's free run (--checks). Its result varies
                far less from seed to seed than one network's; --restarts 1 trains one
  --lr X, --momentum X      gradient descent learning rate (0.01) and momentum (0)
  --segments S  train on S consecutive segments of the estimation data in turn
  --free-run-epochs N  then N more epochs on the free-run (MPO) error (MLP, ny >= 1), so that
                the model does not drift in free run
  --holdout F   hold the last share F of the estimation part out of training (default 0.2;
                0 for arx): it stops training where its error is least (the best epoch's
                weights kept), is ANFIS's checking data, and picks among --restarts on its
                free-run error; the test part is never seen. --holdout 0 trains on all of it.
                A NARX MLP (ny >= 1) is checked on its free run of the hold-out (the best
                free-run epoch kept); --osa-checks checks its one-step error instead
  --checks C    what a NARX MLP's free-run checks run on: estimation (the free run of the
                whole estimation part, training and held-out; the default for an ensemble's
                starts, whose mean then varies less from seed to seed) or holdout (the held-out
                part's alone; the default for one network, --restarts 1). The restarts are
                compared on the hold-out either way
  --patience R  lm, gd, gda: stop once the held-out error has not improved for max(6, R x the
                best epoch) epochs (default 2: run to at least 3x the best epoch); 0 stops
                after 6, as MATLAB's max_fail
  --progress    a line on stderr at most every second: epoch, training and held-out MSE,
                elapsed time and an estimate of the time left
  --json        print {"train_seconds", "epochs", "stop_reason", "osa_mse_train",
                "osa_mse_test", "mpo_mse_test", "parameters", "holdout", "holdout_osa_mse",
                "holdout_mpo_mse", "selected_restart", "ensemble_members", "effective_parameters",
                "ridge"} (errors in output units^2; effective_parameters br's gamma, ridge
                ANFIS's, else null; the hold-out's null without one; selected_restart counts
                from 0: seed + it; ensemble_members the restarts an --ensemble combines, [] for
                one start's model); with
                several records also "records": {"estimation": [R], "test": [R]}, R = {"name",
                "first", "samples", "osa_mse", "mpo_mse"} per record, the errors pooled over
                all records' scored samples in the keys above
)" + recordOptionsUsage() +
         dataOptionsUsage();
}

namespace {

// train with several outputs (--y y1,y2; issue 22, item 3): a model per output in one file
// (io/mimo_json.h); the JSON gives "outputs": [{"name", "osa_mse_train", "osa_mse_test",
// "mpo_mse_test" (the joint free run), "holdout_osa_mse", "holdout_mpo_mse", "epochs",
// "stop_reason", "parameters"}].
int trainSeveralOutputs(const Args& args, const FitOptions& o, const RecordSplit& parts,
                        bool several, const std::string& outPath, const ProgressCallback& progress,
                        std::ostream& out, std::ostream& err) {
  const auto start = std::chrono::steady_clock::now();
  Result<MimoFitResult> fit = fitMimo(parts.estimation, nullptr, o, progress);
  if (!fit) {
    err << "airmotor train: " << fit.message() << '\n';
    return kFailure;
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const MimoModel& m = *fit->model;
  const Eigen::Index lag = m.maxLag();
  // Each set's predictions, once: per record, every output.
  const auto predict = [&m](const RecordSet& set, bool free) {
    std::vector<Eigen::MatrixXd> runs;
    for (const Record& r : set)
      runs.push_back(free ? m.simulate(r.data) : m.predictOsa(r.data));
    return runs;
  };
  const std::vector<Eigen::MatrixXd> osaTrain = predict(parts.estimation, false),
                                     osaTest = predict(parts.test, false),
                                     mpoTest = predict(parts.test, true);
  // Output i's MSE pooled over every record's samples from its max lag on (fit.h).
  const auto mse = [lag](const RecordSet& set, const std::vector<Eigen::MatrixXd>& runs, int i) {
    std::vector<Eigen::VectorXd> column;
    for (const Eigen::MatrixXd& run : runs)
      column.push_back(run.col(i));
    return predictionMse(mimoOutputRecords(set, i).value(), column, lag);
  };
  ModelData data = modelDataOf(parts.estimation, several);
  data.split = splitShareOf(args);
  data.holdout = o.holdout;
  std::vector<TrainingSummary> summaries;
  for (const FitResult& f : fit->members)
    summaries.push_back(f.summary);
  if (Status st = writeMimoModelJson(QString::fromStdString(outPath), m, summaries, &data); !st) {
    err << "airmotor train: " << st.message() << '\n';
    return kFailure;
  }
  const std::vector<Channel>& outputs = parts.estimation.front().outputs();
  QJsonArray list;
  double parameters = 0;
  for (int i = 0; i < m.outputCount(); ++i) {
    const FitResult& f = fit->members[std::size_t(i)];
    parameters += double(m.member(i).parameterCount());
    list.append(QJsonObject{{"name", QString::fromStdString(outputs[std::size_t(i)].name)},
                            {"osa_mse_train", finiteOrNull(mse(parts.estimation, osaTrain, i))},
                            {"osa_mse_test", finiteOrNull(mse(parts.test, osaTest, i))},
                            {"mpo_mse_test", finiteOrNull(mse(parts.test, mpoTest, i))},
                            {"holdout_osa_mse", finiteOrNull(f.holdoutOsaMse)},
                            {"holdout_mpo_mse", finiteOrNull(f.holdoutMpoMse)},
                            {"epochs", f.summary.epochs},
                            {"stop_reason", stopReasonName(f.summary.reason)},
                            {"model", QString::fromStdString(m.member(i).type())},
                            {"parameters", double(m.member(i).parameterCount())}});
  }
  if (args.flag("json")) {
    const QJsonObject json{{"train_seconds", seconds}, {"model", "mimo"},
                           {"parameters", parameters}, {"holdout", o.holdout},
                           {"outputs", list},          {"out", QString::fromStdString(outPath)}};
    out << QJsonDocument(json).toJson(QJsonDocument::Compact).toStdString() << '\n';
    return kSuccess;
  }
  out << "mimo model of " << m.outputCount() << " outputs, " << parameters << " parameters in "
      << seconds << " s; written to " << outPath << '\n';
  for (const QJsonValue& v : list) {
    const QJsonObject e = v.toObject();
    out << "output " << e["name"].toString().toStdString() << ": "
        << e["model"].toString().toStdString() << ", " << e["epochs"].toInt() << " epochs ("
        << e["stop_reason"].toString().toStdString() << "); OSA MSE train "
        << e["osa_mse_train"].toDouble() << ", test " << e["osa_mse_test"].toDouble()
        << "; MPO MSE test " << e["mpo_mse_test"].toDouble() << '\n';
  }
  return kSuccess;
}

}  // namespace

int runTrain(const std::vector<std::string>& arguments, std::ostream& out, std::ostream& err) {
  OptionSpec spec{
      {"data", "validation", "split", "out"}, {"json", "help", "progress"}, {"data", "validation"}};
  spec.values.insert(fitOptionNames().begin(), fitOptionNames().end());
  spec.flags.insert(fitFlagNames().begin(), fitFlagNames().end());
  spec.values.insert(dataOptionNames().begin(), dataOptionNames().end());
  const auto usageError = [&err](const std::string& message) {
    err << "airmotor train: " << message << '\n';
    return kUsage;
  };
  const auto failure = [&err](const std::string& message) {
    err << "airmotor train: " << message << '\n';
    return kFailure;
  };
  Result<Args> parsed = Args::parse(arguments, spec);
  if (!parsed) return usageError(parsed.message());
  const Args& args = *parsed;
  if (args.flag("help")) {
    out << trainUsage();
    return kSuccess;
  }

  FitOptions o;
  if (Status st = readFitOptions(args, o); !st) return usageError(st.message());
  Result<std::string> outPath = args.required("out");
  if (!outPath) return usageError(outPath.message());

  bool usage = false;
  Result<RecordSplit> parts = readRecordParts(args, err, usage);
  if (!parts) return usage ? usageError(parts.message()) : failure(parts.message());
  const bool several = severalRecords(args);
  o.structure.inputs = static_cast<int>(parts->estimation.front().inputs().size());
  if (std::string e = o.validate(); !e.empty()) return usageError(e);

  const auto start = std::chrono::steady_clock::now();
  // --progress: a line on stderr at most every second (the first start's epochs).
  ProgressCallback progress;
  auto lastLine = start - std::chrono::seconds(1);
  if (args.flag("progress")) {
    progress = [&err, &lastLine, start, epochs = o.epochs](const EpochRecord& e) {
      const auto now = std::chrono::steady_clock::now();
      if (e.epoch < epochs && now - lastLine < std::chrono::seconds(1)) return;
      lastLine = now;
      const double elapsed = std::chrono::duration<double>(now - start).count();
      err << "airmotor train: epoch " << e.epoch << "/" << epochs << ", training MSE "
          << e.trainMse;
      if (e.validationMse >= 0) err << ", held-out MSE " << e.validationMse;
      err << ", " << elapsed << " s";
      if (e.epoch > 0 && e.epoch < epochs)
        err << ", about " << elapsed / e.epoch * (epochs - e.epoch) << " s left at most";
      err << std::endl;
    };
  }
  if (parts->estimation.front().outputs().size() > 1)
    return trainSeveralOutputs(args, o, *parts, several, *outPath, progress, out, err);
  Result<FitResult> fit = fitModel(parts->estimation, nullptr, o, progress);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!fit) return failure(fit.message());
  if (trainingFailed(fit->summary.reason))
    return failure(std::string(fit->summary.reason == StopReason::InvalidOptions
                                   ? "invalid options: "
                                   : "numerical failure: ") +
                   fit->summary.message);
  const Model& m = *fit->model;
  const Eigen::Index lag = m.structure().maxLag();
  // Pooled over every record's samples from its max lag on (one record: its own).
  const double osaTrain =
      predictionMse(parts->estimation, predictRecordsOsa(m, parts->estimation), lag);
  const double osaTest = predictionMse(parts->test, predictRecordsOsa(m, parts->test), lag);
  const double mpoTest = predictionMse(parts->test, simulateRecords(m, parts->test), lag);
  ModelData data = modelDataOf(parts->estimation, several);
  data.split = splitShareOf(args);
  data.holdout = o.holdout;
  if (Status st = writeModelJson(QString::fromStdString(*outPath), m, fit->summary, &data); !st)
    return failure(st.message());

  if (args.flag("json")) {
    QJsonObject o2{{"train_seconds", seconds},
                   {"epochs", fit->summary.epochs},
                   {"stop_reason", stopReasonName(fit->summary.reason)},
                   {"osa_mse_train", osaTrain},
                   {"osa_mse_test", osaTest},
                   {"mpo_mse_test", mpoTest},
                   {"parameters", double(m.parameterCount())},
                   {"model", QString::fromStdString(m.type())},
                   {"holdout", o.holdout},
                   {"holdout_osa_mse", finiteOrNull(fit->holdoutOsaMse)},
                   {"holdout_mpo_mse", finiteOrNull(fit->holdoutMpoMse)},
                   {"selected_restart", fit->keptStart},
                   {"ensemble_members", indexArray(fit->members)},
                   {"ridge", finiteOrNull(fit->ridge)},
                   {"effective_parameters", fit->summary.effectiveParameters >= 0.0
                                                ? QJsonValue(fit->summary.effectiveParameters)
                                                : QJsonValue(QJsonValue::Null)},
                   {"out", QString::fromStdString(*outPath)}};
    if (several) o2.insert("records", recordsToJson(m, *parts));
    out << QJsonDocument(o2).toJson(QJsonDocument::Compact).toStdString() << '\n';
  } else {
    out << m.type() << ", " << m.parameterCount() << " parameters: " << fit->summary.epochs
        << " epochs (" << stopReasonName(fit->summary.reason) << ") in " << seconds
        << " s; OSA MSE train " << osaTrain << ", test " << osaTest << "; MPO MSE test " << mpoTest
        << (std::isnan(fit->holdoutMpoMse) ? std::string()
            : fit->members.empty()
                ? "; held-out MPO MSE " + std::to_string(fit->holdoutMpoMse) + " (restart " +
                      std::to_string(fit->keptStart + 1) + " of " + std::to_string(o.restarts) + ")"
                : "; held-out MPO MSE " + std::to_string(fit->holdoutMpoMse) + " (the mean of " +
                      std::to_string(fit->members.size()) + " of " + std::to_string(o.restarts) +
                      " restarts)")
        << "; written to " << *outPath << '\n';
    if (several) out << "records: " << recordsLine(*parts) << '\n';
  }
  return kSuccess;
}

}  // namespace airmotor::cli
