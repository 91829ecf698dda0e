#pragma once

#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <stop_token>
#include <string>
#include <string_view>
#include <vector>

#include "common/result.h"
#include "model/anfis.h"
#include "model/mlp.h"
#include "model/model.h"
#include "signal/records.h"
#include "signal/time_series.h"
#include "train/levenberg_marquardt.h"
#include "train/training.h"

namespace airmotor {

enum class ModelKind { Mlp, Elman, Arx, Anfis };
/// Br: Levenberg-Marquardt with Bayesian regularisation (MATLAB's trainbr).
enum class Algorithm { Lm, Gd, Gda, Hybrid, Br };

/// "mlp", "elman", "arx", "anfis" / "lm", "gd", "gda", "hybrid", "br" (the CLI's --model and
/// --algorithm).
std::string_view modelKindName(ModelKind kind);
std::optional<ModelKind> parseModelKind(std::string_view name);
std::string_view algorithmName(Algorithm algorithm);
std::optional<Algorithm> parseAlgorithm(std::string_view name);
/// "trainlm", "trust-region" (the CLI's --lm-strategy).
std::optional<LmStrategy> parseLmStrategy(std::string_view name);

/// The share of the estimation data that `airmotor train`, `airmotor search` and the Training
/// dock hold out by default (FitOptions::holdout; train and the dock hold none out for ARX).
inline constexpr double kDefaultHoldout = 0.2;
/// The validation checks' patience that `airmotor train`, `airmotor search` and the Training dock
/// use (FitOptions::patience): a run continues to at least three times its best held-out epoch.
inline constexpr double kDefaultPatience = 2.0;
/// The starts that `airmotor train`, `airmotor search` and the Training dock give a NARX MLP by
/// default, combined into one network (FitOptions::ensemble), their checks on the whole
/// estimation part (checksOnEstimationByDefault): on the cascaded tanks the worst of twenty
/// seeds' test free runs is then at most 1.45x the best, against 1.59-2.69x for 8 starts checked
/// on the hold-out and 3.4-5.0x for one network of five seeds (tests/bench/README.md, issue 18).
inline constexpr int kDefaultMlpRestarts = 16;
/// FitOptions::ensemble leaves out a start whose score is more than this many times the best
/// start's: one that did not learn what the others did (on narendra_1k, bypass starts that
/// stayed at their ARX start would otherwise pull the mean towards the ARX model).
inline constexpr double kEnsembleScoreScreen = 10.0;

/// Everything `airmotor train` and the Training dock choose about a fit.
struct FitOptions {
  ModelKind model = ModelKind::Mlp;
  NarxStructure structure;       ///< lags; `inputs` is taken from the data
  std::vector<int> hidden{15};   ///< hidden layer sizes (Elman: the first one)
  bool saturatedOutput = false;  ///< MLP output satlin instead of purelin
  /// MLP: a linear bypass, y = ARX(regressors) + MLP(regressors) (MlpOptions::bypass), the ARX
  /// part started from the least-squares fit on the training data and the network's output
  /// weights from zero, trained together: every start begins as the ARX model.
  bool linear = false;
  MlpInit init = MlpInit::NguyenWidrow;       ///< MLP initial weights
  int mfs = 2;                                ///< ANFIS: membership functions per regressor
  MembershipKind mf = MembershipKind::GBell;  ///< ANFIS: their kind (grid partition)
  /// ANFIS: ridge of the least-squares consequents (relative, on unit-norm columns). Larger
  /// values (1e-6 .. 1e-4) tame the consequents of rules the data hardly reaches, at some cost
  /// in fit on well-covered data.
  double ridge = 1e-9;
  /// ANFIS: choose the ridge from the data instead (ignoring `ridge`): with checking data (a
  /// hold-out), the one of 1e-9, 1e-7, 1e-5, 1e-3, 1e-1 whose initial consequents give the least
  /// free-run MSE on it; without, `ridge`. The CLI and the Training dock do this unless a ridge
  /// is given.
  bool autoRidge = false;
  /// ANFIS: gbell slopes stepped in units of 1 / their input's range (AnfisTrainingOptions::
  /// rangeScaledSlopes); false steps them as MATLAB's anfis does (the study as written).
  bool anfisRangeScaledSlopes = true;
  /// ANFIS: fit even when the parameters exceed half the training samples (else refused).
  bool force = false;
  /// ANFIS: the initial structure, a grid partition (mfs per regressor) or subtractive clustering
  /// (one rule per cluster, `radius` a share of each regressor's range) for many regressors.
  bool subtractiveClustering = false;
  double radius = 0.5;
  Algorithm algorithm = Algorithm::Lm;
  LmStrategy lmStrategy = LmStrategy::Trainlm;  ///< how Levenberg-Marquardt damps its steps
  int epochs = 500;
  double goal = 0.0;  ///< training MSE (normalised) at which to stop
  /// Lm: weight decay lambda, minimising SSE + lambda ||w||^2 in normalised units (0 = none).
  double weightDecay = 0.0;
  double learningRate = 0.01;  ///< gradient descent
  double momentum = 0.0;       ///< gradient descent
  int restarts = 1;            ///< independent starts from seeds seed, seed+1, ...; best kept
  /// MLP: the restarts are combined, not chosen: the model is the mean of the starts' networks
  /// (Mlp::mean, one network of restarts x hidden neurons), leaving out a start whose held-out
  /// free run is not finite or whose linear part (Model::linearOutputLags) is unstable; when
  /// every start is left out, or the mean's own linear part is unstable, the best start is kept
  /// alone. A mean of networks that each fit varies far less from seed to seed than any one of
  /// them (tests/bench/README.md, issue 18).
  bool ensemble = false;
  int segments = 1;  ///< train on this many consecutive segments in turn
  /// MLP with output lags: after the usual (one-step-ahead) training, this many more epochs on
  /// the free-run error (NarxMlpFreeRunProblem), so that the model does not drift in free run;
  /// restarts are then compared on the free-run MSE. 0 = off.
  int freeRunEpochs = 0;
  /// The last `holdout` share of the estimation data, held out of training (0 <= holdout < 1):
  /// it drives the validation checks of LM, GD/GDA and Elman (the weights of the best held-out
  /// epoch are kept), ANFIS's checking data (the best epoch kept), the free-run epochs' checks,
  /// and the choice among restarts, made on its free-run MSE. The test part is never seen. 0 =
  /// all of the estimation data is trained on (then a `validation` set given to fitModel plays
  /// the part). The CLI and the Training dock default to 0.2 for the networks and ANFIS.
  double holdout = 0.0;
  /// With validation data (a hold-out): a NARX MLP with output lags is checked on its free-run
  /// error there (the best free-run epoch kept), not on its one-step error.
  bool freeRunChecks = false;
  /// With freeRunChecks: the checks run on the free run of the whole estimation part (the
  /// training part and the hold-out, each record with its own initial conditions) instead of the
  /// hold-out's alone. The restarts are still compared on the hold-out, and the test part is still
  /// never seen. For an ensemble's members (checksOnEstimationByDefault): a short hold-out stops
  /// each start at a noisy epoch, the whole part's free run is a steadier check, and the mean of
  /// less regularised members is what is kept (tests/bench/README.md, issue 18).
  bool checkEstimation = false;
  /// With validation data, LM and GD/GDA (the networks) stop once the held-out error has not
  /// improved for max(6, patience * best epoch) epochs (LevenbergMarquardtOptions::patience):
  /// 0 = after 6, MATLAB's max_fail. A network's held-out error often stalls for tens of epochs
  /// before it falls again, by an order of magnitude, so the CLI and the dock use
  /// kDefaultPatience.
  double patience = 0.0;
  std::uint64_t seed = 1;
  /// Threads the fit may use: 0 = every core (restarts side by side, or one start's row
  /// accumulation); 1 = only the calling thread (a structure search runs fits side by side).
  int threads = 0;

  std::string validate() const;
};

/// What `airmotor train`, `airmotor search` and the Training dock set FitOptions::checkEstimation
/// to: on for the members of an ensemble of NARX MLPs with free-run checks, off for one network
/// (whose free run beyond its training inputs then drifts more: tests/bench/closed_loop_seeds.py).
bool checksOnEstimationByDefault(const FitOptions& o);

/// A trained model and how its training went.
struct FitResult {
  std::unique_ptr<Model> model;
  TrainingSummary summary;  ///< of the start that was kept
  int keptStart = 0;        ///< which restart (0-based) gave the model (of an ensemble: the best)
  /// An ensemble's members: the restarts (0-based, in order) its mean is made of; empty when the
  /// model is one start's.
  std::vector<int> members;
  double seconds = 0.0;  ///< the whole fit, all restarts
  /// With a hold-out (or a validation set): the kept model's one-step-ahead and free-run MSE on
  /// it, engineering units^2, from its max lag on; NaN without.
  double holdoutOsaMse = std::numeric_limits<double>::quiet_NaN();
  double holdoutMpoMse = std::numeric_limits<double>::quiet_NaN();
  /// Every start's free-run MSE on the hold-out (the restarts' scores), in start order.
  std::vector<double> startScores;
  /// ANFIS: the ridge its consequents were fitted with (chosen, with autoRidge); NaN otherwise.
  double ridge = std::numeric_limits<double>::quiet_NaN();
};

/// The estimation data split for a fit with a hold-out share: the first part is trained on,
/// the last `holdout` share (at least max lag + 2 samples) held out. Fails when either part
/// would be too short for the lags.
struct HoldoutSplit {
  TimeSeries train;
  TimeSeries held;
};
Result<HoldoutSplit> splitHoldout(const TimeSeries& estimation, double holdout, int maxLag);

/// The hold-out of several records (issue 22): the last `holdout` share of their samples laid
/// end to end (RecordSet::slice: the last records, and the tail of the one where the cut falls,
/// each piece with its own initial conditions). On one record exactly splitHoldout(TimeSeries);
/// on several, each part needs at least two regressor rows in all (a piece gives its samples
/// past its first maxLag), else it fails with a sentence giving the counts.
struct HoldoutRecords {
  RecordSet train;
  RecordSet held;
};
Result<HoldoutRecords> splitHoldout(const RecordSet& estimation, double holdout, int maxLag);

/// Fits a model to `estimation` (normalisation fitted on it; ANFIS works in engineering units on a
/// grid partition of the regressors' ranges, trained by hybrid learning or, with Gd, plain
/// backpropagation, its checking data the validation set; goal is then in output units^2). With
/// options.holdout > 0 the last share of `estimation` is the validation set (and `validation`
/// must be null); with a validation set the trainers stop on validation checks and restarts are
/// compared on its free-run MSE (else on the training error). Restarts run in parallel on the
/// available cores. Progress reports epochs of the first start.
Result<FitResult> fitModel(const TimeSeries& estimation, const TimeSeries* validation,
                           const FitOptions& options, const ProgressCallback& progress = {},
                           std::stop_token stop = {});

/// fitModel on several records of one experiment set (issue 22; docs/validation.md section 6),
/// each with its own initial conditions: the normalisation (and an ANFIS grid) is fitted on all
/// their samples; the one-step-ahead rows of every record are stacked (no regressor straddles
/// two records); an Elman network's context and a free run (free-run epochs and checks, the
/// restarts' and the hold-out's scores) start afresh on every record, from its own first maxLag
/// samples; the errors are pooled over the rows of all records (SSE over all / rows of all). The
/// hold-out and --segments cut the records laid end to end (splitHoldout, RecordSet::slice).
/// On one record exactly fitModel(TimeSeries) (the same bits). The records must share their
/// channels (RecordSet::create); fails as fitModel does, naming the record where one is at fault.
Result<FitResult> fitModel(const RecordSet& estimation, const RecordSet* validation,
                           const FitOptions& options, const ProgressCallback& progress = {},
                           std::stop_token stop = {});

/// The start a fit keeps when it keeps one (no ensemble, or none left to combine): the one of
/// least `scores` among those whose linear part (Model::linearOutputLags: an ARX model's, a NARX
/// MLP's bypass) has every pole inside the unit circle, or of least score of all when none has.
/// A start whose linear part is unstable has a free run that grows without bound where its
/// network saturates, however well it scored on a short hold-out.
std::size_t bestStart(const std::vector<const Model*>& starts, const std::vector<double>& scores);

/// FitOptions::ensemble's combination of the starts (NARX MLPs of one shape; others are left
/// out): the mean (NarxMlp::mean) of those whose `scores` (their held-out free-run MSE) are finite
/// and at most kEnsembleScoreScreen times the least, and, when `trainingScores` (their free-run
/// MSE of their own training data) are given, whose training score is at most
/// kEnsembleScoreScreen times the least too: a fit that went wrong on the data it was trained on
/// can still score well on a short hold-out (tests/cli/test_cli_validate.cpp: a 60 s record of
/// the simulated motor, where one start of eight free-runs worse than the mean speed would).
/// Then, while the mean's linear part (Model::linearOutputLags) has a pole on or outside the unit
/// circle, the mean without the start of the largest linear pole. `members` gets the indices
/// used. Null, and `members` empty, when fewer than two are left.
std::unique_ptr<Model> ensembleOf(const std::vector<const Model*>& starts,
                                  const std::vector<double>& scores, std::vector<int>& members,
                                  const std::vector<double>& trainingScores = {});

/// The largest magnitude a training channel may reach: the normalisation squares spans, and
/// beyond 1e150 they overflow.
inline constexpr double kMaxTrainingMagnitude = 1e150;

/// Why `estimation` cannot be trained on by any model, the same sentence for every trainer
/// (fitModel checks it first): a channel that is constant (nothing to identify), or whose values
/// exceed kMaxTrainingMagnitude; empty when it can be.
std::string degenerateData(const TimeSeries& estimation);
/// The same over all samples of all records.
std::string degenerateData(const RecordSet& estimation);

/// MSE of a prediction against the measured output from sample `from` on, engineering units.
double predictionMse(const Eigen::VectorXd& y, const Eigen::VectorXd& prediction,
                     Eigen::Index from);
/// The MSE pooled over several records: the squared errors of every record from its sample
/// `from` on, summed, over their count (predictions[i] is record i's; a record with no sample
/// past `from` adds none). On one record exactly predictionMse(y, prediction, from).
double predictionMse(const RecordSet& data, const std::vector<Eigen::VectorXd>& predictions,
                     Eigen::Index from);

}  // namespace airmotor
