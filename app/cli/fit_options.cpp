#include "cli/fit_options.h"

#include <QJsonArray>
#include <QString>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <optional>
#include <sstream>

namespace airmotor::cli {

const std::set<std::string>& fitOptionNames() {
  static const std::set<std::string> names{
      "model",        "ny",          "nu",       "nk",       "hidden",
      "algorithm",    "lm-strategy", "init",     "epochs",   "seed",
      "restarts",     "lr",          "momentum", "segments", "free-run-epochs",
      "mfs",          "mf",          "ridge",    "radius",   "holdout",
      "weight-decay", "patience",    "checks"};
  return names;
}

const std::set<std::string>& fitFlagNames() {
  static const std::set<std::string> names{"satlin",       "linear",   "force",      "osa-checks",
                                           "matlab-steps", "ensemble", "no-ensemble"};
  return names;
}

QJsonValue finiteOrNull(double value) {
  return std::isfinite(value) ? QJsonValue(value) : QJsonValue(QJsonValue::Null);
}

QJsonArray indexArray(const std::vector<int>& indices) {
  QJsonArray list;
  for (int i : indices)
    list.append(i);
  return list;
}

QJsonObject recordsToJson(const Model& model, const RecordSplit& parts) {
  const Eigen::Index lag = model.structure().maxLag();
  QJsonObject out;
  for (const auto& [name, set] :
       {std::pair{"estimation", &parts.estimation}, std::pair{"test", &parts.test}}) {
    QJsonArray list;
    for (const Record& r : *set) {
      const bool scored = r.data.size() > lag;
      const auto mse = [&](const Eigen::VectorXd& prediction) {
        return scored ? finiteOrNull(predictionMse(r.data.y(), prediction, lag))
                      : QJsonValue(QJsonValue::Null);
      };
      list.append(QJsonObject{{"name", QString::fromStdString(r.name)},
                              {"first", static_cast<double>(r.first)},
                              {"samples", static_cast<double>(r.data.size())},
                              {"osa_mse", mse(model.predictOsa(r.data))},
                              {"mpo_mse", mse(model.simulate(r.data))}});
    }
    out.insert(name, list);
  }
  return out;
}

std::string recordsLine(const RecordSplit& parts) {
  std::ostringstream line;
  for (const auto& [name, set] :
       {std::pair{"estimation", &parts.estimation}, std::pair{"test", &parts.test}}) {
    line << (set == &parts.test ? "; " : "") << name;
    for (std::size_t i = 0; i < set->size(); ++i) {
      const Record& r = (*set)[i];
      line << (i ? ", " : " ") << set->label(i) << " [" << r.first << ", "
           << r.first + r.data.size() << ")";
    }
  }
  return line.str();
}

Status readFitOptions(const Args& args, FitOptions& o, bool structure) {
  Result<std::string> model = args.required("model");
  if (!model) return Error{model.message()};
  const std::optional<ModelKind> kind = parseModelKind(*model);
  if (!kind) return Error{"--model: expected mlp, elman, arx or anfis, got '" + *model + "'"};
  o.model = *kind;
  const std::string algorithm =
      args.value("algorithm").value_or(o.model == ModelKind::Anfis ? "hybrid" : "lm");
  const std::optional<Algorithm> alg = parseAlgorithm(algorithm);
  if (!alg)
    return Error{"--algorithm: expected lm, br, gd, gda or hybrid, got '" + algorithm + "'"};
  o.algorithm = *alg;
  // The trust region by default: from the same starts it reaches MINPACK's minima, and over
  // seeds 0-19 of narendra_1k its median test MSE is 0.97x scipy-lm's against trainlm's 1.16x
  // (tests/bench/README.md). Bayesian regularisation and weight decay are defined on trainlm's
  // rule, so they keep it unless told otherwise (and refuse the trust region if told).
  const Result<double> decayGiven = args.number("weight-decay", 0.0);  // checked below
  const bool trainlmOnly = o.algorithm == Algorithm::Br || (decayGiven && *decayGiven > 0.0);
  const std::string strategy =
      args.value("lm-strategy").value_or(trainlmOnly ? "trainlm" : "trust-region");
  const std::optional<LmStrategy> lmStrategy = parseLmStrategy(strategy);
  if (!lmStrategy)
    return Error{"--lm-strategy: expected trainlm or trust-region, got '" + strategy + "'"};
  o.lmStrategy = *lmStrategy;
  if (o.model == ModelKind::Anfis) {
    const std::string init = args.value("init").value_or("grid");
    if (init != "grid" && init != "subclust")
      return Error{"--init: an ANFIS starts from grid or subclust, got '" + init + "'"};
    o.subtractiveClustering = init == "subclust";
  } else {
    const std::string init = args.value("init").value_or("nguyen-widrow");
    const std::optional<MlpInit> mlpInit = parseMlpInit(init);
    if (!mlpInit) return Error{"--init: expected nguyen-widrow or initnw, got '" + init + "'"};
    o.init = *mlpInit;
  }
  Result<double> radius = args.number("radius", o.radius);
  if (!radius || !(*radius > 0 && *radius <= 1))
    return Error{"--radius: expected a share of the data range in (0, 1]"};
  o.radius = *radius;
  const auto whole = [&args](const char* name, int& target, int min, int max) -> Status {
    Result<long long> v = args.integer(name, target, min, max);
    if (!v) return v.error();
    target = static_cast<int>(*v);
    return {};
  };
  if (structure) {
    for (Status st : {whole("ny", o.structure.ny, 0, 100), whole("nu", o.structure.nu, 1, 100),
                      whole("nk", o.structure.nk, 0, 100)})
      if (!st) return st;
  }
  for (Status st :
       {whole("epochs", o.epochs, 1, 10'000'000), whole("restarts", o.restarts, 1, 256),
        whole("segments", o.segments, 1, 1000),
        whole("free-run-epochs", o.freeRunEpochs, 0, 10'000'000), whole("mfs", o.mfs, 1, 100)}) {
    if (!st) return st;
  }
  if (std::optional<std::string> hidden = structure ? args.value("hidden") : std::nullopt) {
    o.hidden.clear();
    for (std::size_t start = 0; start <= hidden->size();) {
      const std::size_t comma = std::min(hidden->find(',', start), hidden->size());
      const std::string part = hidden->substr(start, comma - start);
      char* end = nullptr;
      const long n = std::strtol(part.c_str(), &end, 10);
      if (part.empty() || *end != '\0' || n < 0 || n > 10000 || (n == 0 && *hidden != "0"))
        return Error{"--hidden: expected neuron counts like 15 or 10,5 (0: none), got '" + *hidden +
                     "'"};
      if (n > 0) o.hidden.push_back(static_cast<int>(n));
      start = comma + 1;
    }
  }
  // A NARX MLP has, unless told otherwise, kDefaultMlpRestarts starts combined into one
  // network: on measured records its free run then varies little from seed to seed.
  if (args.flag("ensemble") && args.flag("no-ensemble"))
    return Error{"--ensemble and --no-ensemble: give one of them"};
  const bool mlp = o.model == ModelKind::Mlp;
  o.saturatedOutput = args.flag("satlin");
  o.linear = args.flag("linear");
  o.ensemble = args.flag("ensemble") || (mlp && !o.saturatedOutput && !args.flag("no-ensemble"));
  if (mlp && !args.has("restarts")) {
    int widest = 1;
    for (int h : o.hidden)
      widest = std::max(widest, h);
    o.restarts = std::clamp(MlpOptions::kMaxNeurons / widest, 1, kDefaultMlpRestarts);
  }
  if (std::optional<std::string> mf = args.value("mf")) {
    std::optional<MembershipKind> k = parseMembershipKind(*mf);
    if (!k) k = parseMembershipKind(*mf + "mf");  // gbell, gauss, trim, trap as well
    if (!k && *mf == "triangle") k = MembershipKind::Triangle;
    if (!k) return Error{"--mf: expected gbell, gauss, trimf or trapmf, got '" + *mf + "'"};
    o.mf = *k;
  }
  Result<long long> seed = args.integer("seed", 1, 0, 9'007'199'254'740'991LL);
  if (!seed) return Error{seed.message()};
  o.seed = static_cast<std::uint64_t>(*seed);
  Result<double> lr = args.number("lr", o.learningRate);
  if (!lr || *lr <= 0) return Error{"--lr: expected a positive learning rate"};
  o.learningRate = *lr;
  Result<double> momentum = args.number("momentum", o.momentum);
  if (!momentum || *momentum < 0 || *momentum >= 1)
    return Error{"--momentum: expected a number in [0, 1)"};
  o.momentum = *momentum;
  Result<double> decay = args.number("weight-decay", 0.0);
  if (!decay || !(*decay >= 0.0) || !std::isfinite(*decay))
    return Error{"--weight-decay: expected a number >= 0"};
  o.weightDecay = *decay;
  Result<double> ridge = args.number("ridge", o.ridge);
  if (!ridge || !(*ridge >= 0)) return Error{"--ridge: expected a number >= 0"};
  o.ridge = *ridge;
  o.autoRidge = !args.has("ridge");  // chosen on the hold-out unless given
  o.force = args.flag("force");
  o.anfisRangeScaledSlopes = !args.flag("matlab-steps");
  // The hold-out: the last share of the estimation part, for early stopping and the choice
  // among restarts; the test part stays unseen.
  Result<double> holdout =
      args.number("holdout", o.model == ModelKind::Arx ? 0.0 : kDefaultHoldout);
  if (!holdout || !(*holdout >= 0.0 && *holdout < 1.0))
    return Error{"--holdout: expected a share of the estimation part in [0, 1)"};
  o.holdout = *holdout;
  o.freeRunChecks = !args.flag("osa-checks");
  // An ensemble's members are checked on the whole estimation part's free run, one network on
  // the hold-out's (checksOnEstimationByDefault).
  o.checkEstimation = checksOnEstimationByDefault(o);
  if (std::optional<std::string> checks = args.value("checks")) {
    if (*checks != "estimation" && *checks != "holdout")
      return Error{"--checks: expected estimation or holdout, got '" + *checks + "'"};
    if (!o.freeRunChecks || o.model != ModelKind::Mlp)
      return Error{
          "--checks: only a NARX MLP's free-run checks (not --osa-checks) run on a "
          "chosen part"};
    o.checkEstimation = *checks == "estimation";
  }
  Result<double> patience = args.number("patience", kDefaultPatience);
  if (!patience || !(*patience >= 0.0 && *patience <= 1e6))
    return Error{"--patience: expected a number in [0, 1e6] (0 = stop after 6 checks)"};
  o.patience = *patience;
  return {};
}

}  // namespace airmotor::cli
