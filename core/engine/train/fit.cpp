#include "train/fit.h"

#include <algorithm>
#include <cassert>
#include <chrono>
#include <cmath>
#include <optional>
#include <sstream>
#include <thread>
#include <utility>
#include <variant>

#include "common/overloaded.h"
#include "model/arx.h"
#include "model/elman.h"
#include "model/narx.h"
#include "model/narx_anfis.h"
#include "model/narx_mlp.h"
#include "signal/normalisation.h"
#include "train/anfis_training.h"
#include "train/gradient_descent.h"
#include "train/stacked_problem.h"
#include "train/training_support.h"

namespace airmotor {

std::string_view modelKindName(ModelKind kind) {
  switch (kind) {
    case ModelKind::Mlp:
      return "mlp";
    case ModelKind::Elman:
      return "elman";
    case ModelKind::Arx:
      return "arx";
    case ModelKind::Anfis:
      return "anfis";
  }
  return "mlp";
}

std::optional<ModelKind> parseModelKind(std::string_view name) {
  for (ModelKind k : {ModelKind::Mlp, ModelKind::Elman, ModelKind::Arx, ModelKind::Anfis})
    if (modelKindName(k) == name) return k;
  return std::nullopt;
}

std::string_view algorithmName(Algorithm algorithm) {
  switch (algorithm) {
    case Algorithm::Lm:
      return "lm";
    case Algorithm::Gd:
      return "gd";
    case Algorithm::Gda:
      return "gda";
    case Algorithm::Hybrid:
      return "hybrid";
    case Algorithm::Br:
      return "br";
  }
  return "lm";
}

std::optional<Algorithm> parseAlgorithm(std::string_view name) {
  for (Algorithm a :
       {Algorithm::Lm, Algorithm::Gd, Algorithm::Gda, Algorithm::Hybrid, Algorithm::Br})
    if (algorithmName(a) == name) return a;
  return std::nullopt;
}

std::optional<LmStrategy> parseLmStrategy(std::string_view name) {
  for (LmStrategy s : {LmStrategy::Trainlm, LmStrategy::TrustRegion})
    if (lmStrategyName(s) == name) return s;
  return std::nullopt;
}

std::string FitOptions::validate() const {
  if (std::string e = structure.validate(); !e.empty()) return e;
  if (hidden.empty() && model != ModelKind::Mlp)
    return "hidden must name at least one layer (an MLP may have none: a linear neuron)";
  for (int h : hidden)
    if (h < 1) return "hidden layers need at least one neuron each";
  if (model == ModelKind::Elman && hidden.size() != 1)
    return "hidden: an Elman network has one recurrent layer";
  if (epochs < 1) return "epochs must be at least 1";
  if (restarts < 1) return "restarts must be at least 1";
  if (ensemble && model != ModelKind::Mlp)
    return "ensemble: only NARX MLPs are combined into one network (--model mlp)";
  if (ensemble && saturatedOutput)
    return "ensemble: the networks need a linear output (a mean of satlin outputs is not a "
           "satlin network)";
  for (int h : hidden)
    if (ensemble && static_cast<long long>(h) * restarts > MlpOptions::kMaxNeurons)
      return "ensemble: restarts x hidden neurons must be at most " +
             std::to_string(MlpOptions::kMaxNeurons) + " in every layer";
  if (segments < 1) return "segments must be at least 1";
  if (freeRunEpochs < 0) return "freeRunEpochs must be >= 0";
  if (!(weightDecay >= 0.0) || !std::isfinite(weightDecay))
    return "weightDecay must be finite and >= 0";
  if (weightDecay > 0.0 && algorithm != Algorithm::Lm)
    return "weight decay is for Levenberg-Marquardt (lm); br chooses its own";
  if (algorithm == Algorithm::Br && lmStrategy != LmStrategy::Trainlm)
    return "br: Bayesian regularisation takes trainlm's damping, not the trust region";
  if (weightDecay > 0.0 && lmStrategy != LmStrategy::Trainlm)
    return "weight decay takes trainlm's damping, not the trust region";
  if (model == ModelKind::Anfis) {
    if (algorithm != Algorithm::Hybrid && algorithm != Algorithm::Gd)
      return "an ANFIS trains by hybrid learning (hybrid) or backpropagation (gd)";
    if (mfs < 1) return "mfs: an ANFIS needs at least one membership function per input";
    if (segments > 1) return "segments: ANFIS trains on the whole estimation part";
    if (restarts > 1) return "restarts: the ANFIS grid initialisation is deterministic";
    if (!(ridge >= 0.0) || !std::isfinite(ridge)) return "ridge must be finite and >= 0";
    if (subtractiveClustering && !(radius > 0.0 && radius <= 1.0))
      return "radius: the clustering radius is a share of the data range in (0, 1]";
  } else if (algorithm == Algorithm::Hybrid) {
    return "hybrid learning is ANFIS's; the networks train by lm, br, gd or gda";
  }
  if (linear && model != ModelKind::Mlp)
    return "linear: the linear bypass is the NARX MLP's (--model mlp)";
  if (freeRunEpochs > 0 && model != ModelKind::Mlp)
    return "free-run epochs: only the NARX MLP trains on its free-run error";
  if (freeRunEpochs > 0 && structure.ny < 1)
    return "free-run epochs need output lags (ny >= 1): with ny = 0 the free run is the "
           "one-step-ahead prediction";
  if (!(learningRate > 0)) return "learningRate must be positive";
  if (!(momentum >= 0 && momentum < 1)) return "momentum must be in [0, 1)";
  if (!(goal >= 0)) return "goal must be >= 0";
  if (threads < 0) return "threads must be >= 0 (0 = every core)";
  if (!(holdout >= 0.0 && holdout < 1.0))
    return "holdout: the held-out share of the estimation data must be in [0, 1)";
  if (!(patience >= 0.0 && patience <= 1e6)) return "patience must be in [0, 1e6]";
  return {};
}

Result<HoldoutSplit> splitHoldout(const TimeSeries& estimation, double holdout, int maxLag) {
  if (!(holdout > 0.0 && holdout < 1.0))
    return Error{"holdout: the held-out share must be in (0, 1)"};
  const Eigen::Index n = estimation.size();
  const auto held = static_cast<Eigen::Index>(std::llround(holdout * static_cast<double>(n)));
  const Eigen::Index least = maxLag + 2;
  if (held < least || n - held < least)
    return Error{"holdout " + std::to_string(holdout) + ": " + std::to_string(held) + " of " +
                 std::to_string(n) + " estimation samples held out, but each part needs at least " +
                 std::to_string(least) + " for these lags"};
  return HoldoutSplit{estimation.slice(0, n - held), estimation.slice(n - held, held)};
}

Result<HoldoutRecords> splitHoldout(const RecordSet& estimation, double holdout, int maxLag) {
  const Eigen::Index n = estimation.samples();
  if (estimation.size() == 1) {
    // One record: the cut and the message of splitHoldout(TimeSeries).
    Result<HoldoutSplit> one = splitHoldout(estimation.front(), holdout, maxLag);
    if (!one) return one.error();
    const Eigen::Index held = one->held.size();
    return HoldoutRecords{estimation.slice(0, n - held), estimation.slice(n - held, held)};
  }
  if (!(holdout > 0.0 && holdout < 1.0))
    return Error{"holdout: the held-out share must be in (0, 1)"};
  const auto held = static_cast<Eigen::Index>(std::llround(holdout * static_cast<double>(n)));
  HoldoutRecords parts{estimation.slice(0, n - held), estimation.slice(n - held, held)};
  // Each part needs two regressor rows, as one record's parts do (maxLag + 2 samples).
  const auto rows = [maxLag](const RecordSet& set) {
    Eigen::Index r = 0;
    for (const Record& piece : set)
      r += std::max<Eigen::Index>(0, piece.data.size() - maxLag);
    return r;
  };
  const Eigen::Index trainRows = rows(parts.train), heldRows = rows(parts.held);
  if (trainRows < 2 || heldRows < 2) {
    std::ostringstream msg;
    msg << "holdout " << holdout << ": " << held << " of the " << n << " samples of "
        << estimation.size() << " records held out leave " << trainRows << " and " << heldRows
        << " regressor rows (each record's first " << maxLag
        << " samples are its initial conditions), but each part needs at least 2";
    return Error{msg.str()};
  }
  return parts;
}

std::string degenerateData(const RecordSet& estimation) {
  return degenerateData(estimation.joined());
}

double predictionMse(const RecordSet& data, const std::vector<Eigen::VectorXd>& predictions,
                     Eigen::Index from) {
  assert(predictions.size() == data.size());
  if (data.size() == 1) return predictionMse(data.front().y(), predictions.front(), from);
  double sse = 0.0;
  Eigen::Index count = 0;
  for (std::size_t i = 0; i < data.size(); ++i) {
    const Eigen::VectorXd& y = data[i].data.y();
    const Eigen::Index n = std::min(y.size(), predictions[i].size()) - from;
    if (n <= 0) continue;
    sse += (y.tail(n) - predictions[i].tail(n)).squaredNorm();
    count += n;
  }
  return count > 0 ? sse / static_cast<double>(count) : 0.0;
}

std::string degenerateData(const TimeSeries& estimation) {
  const auto check = [](const Channel& c, const char* role) -> std::string {
    if (c.values.size() == 0) return {};
    const double lo = c.values.minCoeff(), hi = c.values.maxCoeff();
    const std::string name = std::string(role) + " '" + c.name + "'";
    if (!std::isfinite(lo) || !std::isfinite(hi)) return "the " + name + " is not finite";
    if (std::max(std::abs(lo), std::abs(hi)) > kMaxTrainingMagnitude)
      return "the " + name + " reaches " + std::to_string(std::max(std::abs(lo), std::abs(hi))) +
             ", beyond what the normalisation can scale (|x| <= 1e150): rescale the data";
    if (lo == hi)
      return "the " + name + " is constant (" + std::to_string(lo) +
             ") over the estimation data: there is nothing to identify from it";
    return {};
  };
  for (const Channel& c : estimation.inputs())
    if (std::string e = check(c, "input"); !e.empty()) return e;
  for (const Channel& c : estimation.outputs())
    if (std::string e = check(c, "output"); !e.empty()) return e;
  return {};
}

double predictionMse(const Eigen::VectorXd& y, const Eigen::VectorXd& prediction,
                     Eigen::Index from) {
  const Eigen::Index n = std::min(y.size(), prediction.size()) - from;
  if (n <= 0) return 0.0;
  return (y.tail(n) - prediction.tail(n)).squaredNorm() / static_cast<double>(n);
}

namespace {

using Clock = std::chrono::steady_clock;

// One start: a fresh model from `seed`, trained on every segment in turn.
struct Start {
  std::unique_ptr<Model> model;
  TrainingSummary summary;
  double score = std::numeric_limits<double>::infinity();  // MSE the restarts are compared on
  /// FitOptions::ensemble: the free-run MSE of the training data (infinite when not finite)
  double trainingFreeRun = std::numeric_limits<double>::infinity();
  std::string error;
};

// The least-squares problem of one of `data`'s training passes: the model's one-step-ahead
// error, on which it is trained in place. Null, with `error` set, when it fails or when the kind is
// not trained iteratively (ARX and ANFIS are fitted by fitModel itself).
// On several records: the stacked rows of every record (NarxMlpProblem), or one problem per
// record that has rows, stacked (Elman: the context starts afresh on each record).
std::unique_ptr<LeastSquaresProblem> makeProblem(Model& model, const RecordSet& data,
                                                 std::string& error) {
  const auto made = [&error]<class P>(Result<P> problem) -> std::unique_ptr<LeastSquaresProblem> {
    if (!problem) {
      error = problem.message();
      return nullptr;
    }
    return std::make_unique<P>(std::move(problem).value());
  };
  const auto notIterative = [&error]() -> std::unique_ptr<LeastSquaresProblem> {
    error = "the model type cannot be trained iteratively";
    return nullptr;
  };
  const auto elman = [&](ElmanModel* m) -> std::unique_ptr<LeastSquaresProblem> {
    if (data.size() == 1) return made(ElmanProblem::create(*m, data.front()));
    std::vector<std::unique_ptr<LeastSquaresProblem>> parts;
    for (std::size_t i = 0; i < data.size(); ++i) {
      if (data[i].data.size() <= m->structure().maxLag()) continue;  // no rows
      Result<ElmanProblem> p = ElmanProblem::create(*m, data[i].data);
      if (!p) {
        error = data.label(i) + ": " + p.message();
        return nullptr;
      }
      parts.push_back(std::make_unique<ElmanProblem>(std::move(p).value()));
    }
    if (parts.empty()) {
      error = "None of the records has more than " + std::to_string(m->structure().maxLag()) +
              " samples (the model's largest lag): there is nothing to train on.";
      return nullptr;
    }
    return std::make_unique<StackedProblem>(std::move(parts));
  };
  return std::visit(
      Overloaded{[&](NarxMlp* m) { return made(NarxMlpProblem::create(*m, data)); },
                 [&](ElmanModel* m) { return elman(m); }, [&](ArxModel*) { return notIterative(); },
                 [&](NarxAnfis*) { return notIterative(); }},
      model.concrete());
}

// The free-run problem of an MLP on `data`: one record's, or one per record that has rows,
// stacked (each free run from its record's own initial conditions). Null with `error` set when
// it cannot be made.
std::unique_ptr<LeastSquaresProblem> freeRunProblem(NarxMlp& mlp, const RecordSet& data,
                                                    std::string& error) {
  if (data.size() == 1) {
    Result<NarxMlpFreeRunProblem> p = NarxMlpFreeRunProblem::create(mlp, data.front());
    if (!p) {
      error = p.message();
      return nullptr;
    }
    return std::make_unique<NarxMlpFreeRunProblem>(std::move(p).value());
  }
  std::vector<std::unique_ptr<LeastSquaresProblem>> parts;
  for (std::size_t i = 0; i < data.size(); ++i) {
    if (data[i].data.size() <= mlp.structure().maxLag()) continue;  // no rows
    Result<NarxMlpFreeRunProblem> p = NarxMlpFreeRunProblem::create(mlp, data[i].data);
    if (!p) {
      error = data.label(i) + ": " + p.message();
      return nullptr;
    }
    parts.push_back(std::make_unique<NarxMlpFreeRunProblem>(std::move(p).value()));
  }
  if (parts.empty()) {
    error = "none of the records has more than " + std::to_string(mlp.structure().maxLag()) +
            " samples (the model's largest lag)";
    return nullptr;
  }
  return std::make_unique<StackedProblem>(std::move(parts));
}

// The linear bypass's start: the ARX least-squares fit of the same regressors (on the same
// normalisation, fitted by both on `estimation`) in the bypass weights and the output bias, the
// output neuron's weights zero, so that the network is that ARX model. Without hidden layers the
// output neuron itself takes the ARX coefficients.
Status startFromArx(NarxMlp& model, const RecordSet& estimation) {
  Result<ArxModel> arx = ArxModel::fit(model.structure(), estimation);
  if (!arx) return Error{"linear bypass: " + arx.message()};
  const Eigen::VectorXd& c = arx->coefficients();  // [regressor coefficients, constant]
  const Mlp& mlp = model.mlp();
  const Eigen::Index r = mlp.inputCount();
  Eigen::VectorXd w = mlp.parameters();
  const Eigen::Index out = mlp.outputOffset();
  const Eigen::Index fanIn = mlp.bypassOffset() - out - 1;  // the output neuron's inputs
  if (mlp.hasBypass()) {
    w.segment(out, fanIn).setZero();
    w.segment(mlp.bypassOffset(), r) = c.head(r);
  } else {
    w.segment(out, r) = c.head(r);
  }
  w(out + fanIn) = c(r);
  model.setParameters(w);
  return {};
}

// `threads` for the trainer's row accumulation: 0 = all cores, 1 when restarts already run in
// parallel (one per core).
TrainingSummary trainProblem(LeastSquaresProblem& problem, LeastSquaresProblem* validation,
                             const FitOptions& o, int epochs, int threads,
                             const ProgressCallback& progress, std::stop_token stop) {
  if (o.algorithm == Algorithm::Lm || o.algorithm == Algorithm::Br) {
    LevenbergMarquardtOptions lm;
    lm.strategy = o.lmStrategy;
    lm.weightDecay = o.weightDecay;
    lm.bayesian = o.algorithm == Algorithm::Br;
    lm.maxEpochs = epochs;
    lm.goal = o.goal;
    lm.patience = o.patience;
    lm.threads = threads;
    return trainLevenbergMarquardt(problem, validation, lm, progress, stop);
  }
  GradientDescentOptions gd;
  gd.maxEpochs = epochs;
  gd.goal = o.goal;
  gd.patience = o.patience;
  gd.learningRate = o.learningRate;
  gd.momentum = o.momentum;
  gd.adaptive = o.algorithm == Algorithm::Gda;
  gd.threads = threads;
  return trainGradientDescent(problem, validation, gd, progress, stop);
}

Start runStart(const RecordSet& estimation, const RecordSet* validation, const FitOptions& o,
               const Normalisation& scaling, std::uint64_t seed, const ProgressCallback& progress,
               std::stop_token stop) {
  Start start;
  NarxMlp* mlp = nullptr;  // start.model when it is a NARX MLP (free-run checks and epochs)
  switch (o.model) {
    case ModelKind::Mlp: {
      MlpOptions network;
      network.hidden = o.hidden;
      network.output = o.saturatedOutput ? OutputActivation::SatLin : OutputActivation::Linear;
      network.init = o.init;
      network.bypass = o.linear;
      Result<NarxMlp> m = NarxMlp::create(o.structure, network, scaling, seed);
      if (!m) {
        start.error = m.message();
        return start;
      }
      if (o.linear) {
        if (Status st = startFromArx(*m, estimation); !st) {
          start.error = st.message();
          return start;
        }
      }
      auto owned = std::make_unique<NarxMlp>(std::move(m).value());
      mlp = owned.get();
      start.model = std::move(owned);
      break;
    }
    case ModelKind::Elman: {
      Result<ElmanModel> m = ElmanModel::create(o.structure, o.hidden.front(), scaling, seed);
      if (!m) {
        start.error = m.message();
        return start;
      }
      start.model = std::make_unique<ElmanModel>(std::move(m).value());
      break;
    }
    case ModelKind::Arx:  // fitted by fitModel in one go, without starts
    case ModelKind::Anfis:
      assert(false && "runStart is for the iteratively trained kinds");
      start.error = "the model type cannot be trained iteratively";
      return start;
  }
  // Segments: consecutive parts of the estimation record, each trained for `epochs` epochs in
  // turn, the weights carried from one to the next (the study: 10 segments x 30 epochs).
  const Eigen::Index length = estimation.samples() / o.segments;
  // What a NARX MLP's free-run checks run on: the validation data, or with checkEstimation the
  // training and validation records together (joined only then: FitOptions::checkEstimation is
  // for the free-run checks alone).
  const bool freeRunChecked = validation && mlp && o.freeRunChecks && o.structure.ny > 0;
  const RecordSet* checked = validation;
  RecordSet both;
  if (freeRunChecked && o.checkEstimation) {
    std::vector<Record> records(estimation.begin(), estimation.end());
    records.insert(records.end(), validation->begin(), validation->end());
    Result<RecordSet> joined = RecordSet::create(std::move(records));
    if (!joined) {
      start.error = joined.message();
      return start;
    }
    both = std::move(joined).value();
    checked = &both;
  }
  std::unique_ptr<LeastSquaresProblem> validationProblem;
  if (validation) {
    // A NARX MLP with output lags is checked on its free run of the validation data (what it is
    // for: an epoch whose one-step error improves while its free run drifts is not kept).
    if (freeRunChecked) {
      validationProblem = freeRunProblem(*mlp, *checked, start.error);
      if (!validationProblem) return start;
    } else {
      validationProblem = makeProblem(*start.model, *validation, start.error);
      if (!validationProblem) return start;
    }
  }
  // trainInSegments merges the parts' histories (epochs numbered on, later epoch-0 records
  // dropped); progress is renumbered the same way as it happens.
  int epochsBefore = 0;
  start.summary = trainInSegments(o.segments, o.epochs, [&](int s, int epochs) {
    const RecordSet segment =
        o.segments == 1
            ? estimation
            : estimation.slice(s * length, s + 1 == o.segments ? estimation.samples() : length);
    std::unique_ptr<LeastSquaresProblem> problem = makeProblem(*start.model, segment, start.error);
    if (!problem) {
      TrainingSummary failed;
      failed.reason = StopReason::NumericalFailure;
      failed.message = start.error;
      return failed;
    }
    ProgressCallback shifted;
    if (progress) {
      shifted = [&progress, s, offset = epochsBefore](const EpochRecord& e) {
        if (s > 0 && e.epoch == 0) return;
        EpochRecord copy = e;
        copy.epoch += offset;
        progress(copy);
      };
    }
    if (validationProblem) validationProblem->setParameters(problem->parameters());
    TrainingSummary part = trainProblem(*problem, validationProblem.get(), o, epochs,
                                        o.restarts > 1 || o.threads == 1 ? 1 : 0, shifted, stop);
    start.model->setParameters(problem->parameters());
    epochsBefore += part.epochs;
    return part;
  });
  if (!start.error.empty()) return start;
  const bool freeRun = o.freeRunEpochs > 0 && start.summary.reason != StopReason::Cancelled &&
                       !trainingFailed(start.summary.reason);
  if (freeRun) {
    // The final epochs on the free-run error, from the one-step-ahead weights (an MLP's alone:
    // FitOptions::validate).
    assert(mlp);
    std::string error;
    std::unique_ptr<LeastSquaresProblem> problem = freeRunProblem(*mlp, estimation, error);
    if (!problem) {
      start.error = "Free-run training: " + error;
      return start;
    }
    std::unique_ptr<LeastSquaresProblem> check;
    if (validation) {
      check = freeRunProblem(*mlp, *checked, error);
      if (!check) {
        start.error = "Free-run training, validation data: " + error;
        return start;
      }
    }
    ProgressCallback shifted;
    if (progress) {
      shifted = [&progress, offset = start.summary.epochs](const EpochRecord& e) {
        if (e.epoch == 0) return;
        EpochRecord copy = e;
        copy.epoch += offset;
        progress(copy);
      };
    }
    TrainingSummary phase =
        trainProblem(*problem, check.get(), o, o.freeRunEpochs, 1, shifted, stop);
    mlp->setParameters(problem->parameters());
    phase.message = "Free-run phase: " + phase.message;
    appendTraining(start.summary, std::move(phase));
  }
  // Restarts are compared on the free run of the held-out data when there is some (what the
  // model is for), else on the training data's error.
  const RecordSet& judge = validation ? *validation : estimation;
  const std::vector<Eigen::VectorXd> prediction = freeRun || validation
                                                      ? simulateRecords(*start.model, judge)
                                                      : predictRecordsOsa(*start.model, judge);
  start.score = predictionMse(judge, prediction, start.model->structure().maxLag());
  if (!std::isfinite(start.score)) start.score = std::numeric_limits<double>::infinity();
  if (o.ensemble && o.restarts > 1) {
    start.trainingFreeRun = predictionMse(estimation, simulateRecords(*start.model, estimation),
                                          start.model->structure().maxLag());
    if (!std::isfinite(start.trainingFreeRun))
      start.trainingFreeRun = std::numeric_limits<double>::infinity();
  }
  return start;
}

// ANFIS: the grid over the regressors' ranges, hybrid learning with the validation set as
// checking data.
Result<FitResult> fitAnfis(const RecordSet& estimation, const RecordSet* validation,
                           const FitOptions& o, const ProgressCallback& progress,
                           std::stop_token stop) {
  const NarxStructure& s = o.structure;
  Eigen::MatrixXd X;
  Eigen::VectorXd t;
  stackedNarxRegressors(s, estimation, nullptr, X, t);
  const std::vector<int> counts(std::size_t(s.regressorSize()), o.mfs);
  // More parameters than half the samples is an interpolant, not a model: refused before the
  // grid is built (a grid's size is known without building it).
  const auto tooLarge = [&](long long rules, long long parameters) -> Status {
    if (o.force || 2 * parameters <= t.size()) return {};
    std::ostringstream msg;
    msg << "The ANFIS has " << parameters << " parameters (" << rules << " rules) but only "
        << t.size() << " training samples to fit them: more than half as many parameters as "
        << "samples. Use --init subclust (one rule per cluster) or fewer membership functions "
        << "(--mfs) or lags, or --force to fit it anyway.";
    return Error{msg.str()};
  };
  if (!o.subtractiveClustering) {
    Result<Anfis::Size> size = Anfis::gridSize(counts, o.mf, s.regressorSize());
    if (!size) return size.error();
    if (Status st = tooLarge(size->rules, size->premise + size->consequent); !st)
      return Error{st.message()};
  }
  Result<Anfis> anfis = o.subtractiveClustering
                            ? Anfis::clustered(X, o.radius)
                            : Anfis::grid(counts, o.mf, X.colwise().minCoeff().transpose(),
                                          X.colwise().maxCoeff().transpose());
  if (!anfis) return anfis.error();
  if (o.subtractiveClustering) {
    if (Status st = tooLarge(anfis->ruleCount(), static_cast<long long>(anfis->premiseCount() +
                                                                        anfis->consequentCount()));
        !st)
      return Error{st.message()};
  }
  Eigen::MatrixXd Xc;
  Eigen::VectorXd tc;
  if (validation) {
    for (const Record& r : *validation)
      if (int(r.data.inputs().size()) != s.inputs || r.data.outputs().size() != 1)
        return Error{"the validation data needs the estimation data's " + std::to_string(s.inputs) +
                     " input channel(s) and one output"};
    stackedNarxRegressors(s, *validation, nullptr, Xc, tc);
  }
  AnfisTrainingOptions ao;
  ao.maxEpochs = o.epochs;
  ao.goal = o.goal;
  ao.hybrid = o.algorithm == Algorithm::Hybrid;
  ao.ridge = o.ridge;
  ao.rangeScaledSlopes = o.anfisRangeScaledSlopes;
  if (o.autoRidge && validation) {
    // The ridge whose initial consequents free-run best on the checking data.
    double best = std::numeric_limits<double>::infinity();
    for (double ridge : {1e-9, 1e-7, 1e-5, 1e-3, 1e-1}) {
      Anfis candidate = *anfis;
      if (!refitConsequents(candidate, X, t, ridge)) continue;
      Result<NarxAnfis> m = NarxAnfis::create(s, std::move(candidate));
      if (!m) continue;
      double mse = predictionMse(*validation, simulateRecords(*m, *validation), s.maxLag());
      if (!std::isfinite(mse)) mse = std::numeric_limits<double>::infinity();
      if (mse < best) {
        best = mse;
        ao.ridge = ridge;
      }
    }
  }
  FitResult result;
  result.ridge = ao.ridge;
  result.summary = trainAnfis(*anfis, X, t, validation ? &Xc : nullptr, validation ? &tc : nullptr,
                              ao, progress, stop);
  Result<NarxAnfis> model = NarxAnfis::create(s, std::move(anfis).value());
  if (!model) return model.error();
  result.model = std::make_unique<NarxAnfis>(std::move(model).value());
  return result;
}

// The largest pole magnitude of a model's linear part, the free run far outside its data: 0
// for none, infinity when a pole is not a number. Stable below 1.
double largestLinearPole(const Model& model) {
  const Eigen::VectorXd a = model.linearOutputLags();
  const std::vector<std::complex<double>> poles = outputPolynomialPoles(a);
  double largest = 0.0;
  for (const std::complex<double>& p : poles) {
    if (std::isnan(p.real()) || std::isnan(p.imag()))
      return std::numeric_limits<double>::infinity();
    largest = std::max(largest, std::abs(p));
  }
  return largest;
}

}  // namespace

std::size_t bestStart(const std::vector<const Model*>& starts, const std::vector<double>& scores) {
  std::size_t best = 0;
  bool bestStable = false;
  for (std::size_t i = 0; i < starts.size() && i < scores.size(); ++i) {
    const bool stable = largestLinearPole(*starts[i]) < 1.0;
    if (i == 0 || (stable && !bestStable) || (stable == bestStable && scores[i] < scores[best])) {
      best = i;
      bestStable = stable;
    }
  }
  return best;
}

std::unique_ptr<Model> ensembleOf(const std::vector<const Model*>& starts,
                                  const std::vector<double>& scores, std::vector<int>& members,
                                  const std::vector<double>& trainingScores) {
  std::vector<const NarxMlp*> models(starts.size(), nullptr);
  std::vector<double> poles(starts.size(), 0.0);  // each start's largest linear pole
  // The least finite value of the NARX MLP starts', against which a start is screened.
  const auto least = [&starts](const std::vector<double>& values) {
    double low = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < starts.size() && i < values.size(); ++i)
      if (std::holds_alternative<const NarxMlp*>(starts[i]->concrete()) && std::isfinite(values[i]))
        low = std::min(low, values[i]);
    return low;
  };
  const double leastScore = least(scores), leastTraining = least(trainingScores);
  for (std::size_t i = 0; i < starts.size(); ++i) {
    const ConcreteModel kind = starts[i]->concrete();
    if (const auto* const* network = std::get_if<const NarxMlp*>(&kind);
        network != nullptr && i < scores.size() && std::isfinite(scores[i]) &&
        !(scores[i] > kEnsembleScoreScreen * leastScore) &&
        !(i < trainingScores.size() && trainingScores[i] > kEnsembleScoreScreen * leastTraining)) {
      models[i] = *network;
      poles[i] = largestLinearPole(**network);
    }
  }
  for (;;) {
    members.clear();
    std::vector<const NarxMlp*> kept;
    for (std::size_t i = 0; i < models.size(); ++i) {
      if (models[i] == nullptr) continue;
      kept.push_back(models[i]);
      members.push_back(static_cast<int>(i));
    }
    if (kept.size() < 2) break;
    Result<NarxMlp> model = NarxMlp::mean(kept);
    if (!model) break;
    if (largestLinearPole(*model) < 1.0) return std::make_unique<NarxMlp>(std::move(model).value());
    std::size_t worst = std::size_t(members.front());
    for (int i : members)
      if (poles[std::size_t(i)] > poles[worst]) worst = std::size_t(i);
    models[worst] = nullptr;
  }
  members.clear();
  return nullptr;
}

bool checksOnEstimationByDefault(const FitOptions& o) {
  return o.model == ModelKind::Mlp && o.ensemble && o.restarts > 1 && o.freeRunChecks &&
         o.structure.ny > 0;
}

Result<FitResult> fitModel(const TimeSeries& estimation, const TimeSeries* validation,
                           const FitOptions& options, const ProgressCallback& progress,
                           std::stop_token stop) {
  const RecordSet records(estimation);
  if (!validation) return fitModel(records, nullptr, options, progress, stop);
  const RecordSet held(*validation);
  return fitModel(records, &held, options, progress, stop);
}

Result<FitResult> fitModel(const RecordSet& estimation, const RecordSet* validation,
                           const FitOptions& options, const ProgressCallback& progress,
                           std::stop_token stop) {
  const Clock::time_point begin = Clock::now();
  if (estimation.empty()) return Error{"the estimation data has no record"};
  if (validation && validation->empty()) return Error{"the validation data has no record"};
  FitOptions o = options;
  o.structure.inputs = static_cast<int>(estimation.front().inputs().size());
  if (std::string e = o.validate(); !e.empty()) return Error{e};
  if (estimation.front().outputs().size() != 1)
    return Error{"the estimation data needs exactly one output channel"};
  if (std::string e = degenerateData(estimation); !e.empty()) return Error{e};
  if (o.holdout > 0.0 && validation != nullptr)
    return Error{"give either a hold-out share or a validation set, not both"};
  if (o.holdout > 0.0) {
    Result<HoldoutRecords> parts = splitHoldout(estimation, o.holdout, o.structure.maxLag());
    if (!parts) return parts.error();
    FitOptions inner = o;
    inner.holdout = 0.0;
    Result<FitResult> fit = fitModel(parts->train, &parts->held, inner, progress, stop);
    if (fit) fit->seconds = std::chrono::duration<double>(Clock::now() - begin).count();
    return fit;
  }
  if (estimation.samples() / o.segments <= o.structure.maxLag() + 1)
    return Error{"the estimation data is too short for these lags and segments"};

  // The kept model's errors on the validation data, when there is some.
  const auto scored = [&](FitResult result) {
    if (validation && result.model) {
      const Eigen::Index lag = result.model->structure().maxLag();
      result.holdoutOsaMse =
          predictionMse(*validation, predictRecordsOsa(*result.model, *validation), lag);
      if (std::isnan(result.holdoutMpoMse))  // the restarts' score already holds it
        result.holdoutMpoMse =
            predictionMse(*validation, simulateRecords(*result.model, *validation), lag);
    }
    result.seconds = std::chrono::duration<double>(Clock::now() - begin).count();
    return result;
  };

  FitResult result;
  if (o.model == ModelKind::Arx) {
    Result<ArxModel> arx = ArxModel::fit(o.structure, estimation);
    if (!arx) return arx.error();
    result.model = std::make_unique<ArxModel>(std::move(arx).value());
    result.summary.reason = StopReason::Solved;
    result.summary.message = "least-squares solution (QR)";
    result = scored(std::move(result));
    result.summary.seconds = result.seconds;
    return result;
  }

  if (o.model == ModelKind::Anfis) {
    Result<FitResult> anfis = fitAnfis(estimation, validation, o, progress, stop);
    if (!anfis) return anfis;
    return scored(std::move(anfis).value());
  }

  const Normalisation scaling = Normalisation::fit(estimation.joined());
  std::vector<Start> starts(static_cast<std::size_t>(o.restarts));
  // Restarts in parallel, at most one per core (one at a time with threads = 1); the first
  // reports progress.
  const unsigned cores = o.threads == 1 ? 1u : std::max(1u, std::thread::hardware_concurrency());
  for (int first = 0; first < o.restarts; first += static_cast<int>(cores)) {
    std::vector<std::jthread> workers;
    for (int i = first; i < std::min(o.restarts, first + static_cast<int>(cores)); ++i) {
      workers.emplace_back([&, i] {
        starts[static_cast<std::size_t>(i)] =
            runStart(estimation, validation, o, scaling, o.seed + static_cast<std::uint64_t>(i),
                     i == 0 ? progress : ProgressCallback{}, stop);
      });
    }
  }
  std::vector<const Model*> trained;
  std::vector<double> startScores, training;  // held-out and training free-run MSE
  for (const Start& start : starts) {
    if (!start.error.empty()) return Error{start.error};
    trained.push_back(start.model.get());
    startScores.push_back(start.score);
    training.push_back(start.trainingFreeRun);
  }
  if (validation) result.startScores = startScores;
  const std::size_t best = bestStart(trained, startScores);
  result.keptStart = static_cast<int>(best);
  if (o.ensemble && starts.size() > 1) {
    if (std::unique_ptr<Model> mean = ensembleOf(trained, startScores, result.members, training)) {
      result.model = std::move(mean);
      result.summary = std::move(starts[best].summary);
      return scored(std::move(result));
    }
  }
  result.model = std::move(starts[best].model);
  result.summary = std::move(starts[best].summary);
  if (validation) result.holdoutMpoMse = starts[best].score;  // its held-out free-run MSE
  return scored(std::move(result));
}

}  // namespace airmotor
