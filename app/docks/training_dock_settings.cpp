// The Training dock's settings as JSON, for the project file (issue 23).
#include <QSpinBox>

#include "docks/training_dock.h"
#include "model/membership.h"
#include "train/levenberg_marquardt.h"

namespace airmotor {

QJsonObject TrainingDock::settingsJson() const {
  const FitOptions o = options();
  return QJsonObject{
      {"model",
       QString::fromUtf8(modelKindName(o.model).data(), qsizetype(modelKindName(o.model).size()))},
      {"ny", o.structure.ny},
      {"nu", o.structure.nu},
      {"nk", o.structure.nk},
      {"hidden", o.hidden.empty() ? 0 : o.hidden.front()},
      {"algorithm", QString::fromUtf8(algorithmName(o.algorithm).data(),
                                      qsizetype(algorithmName(o.algorithm).size()))},
      {"lm_strategy", QString::fromLatin1(lmStrategyName(o.lmStrategy))},
      {"epochs", o.epochs},
      {"restarts", o.restarts},
      {"linear", o.linear},
      {"ensemble", o.ensemble},
      {"free_run_epochs", o.freeRunEpochs},
      {"seed", double(o.seed)},
      {"holdout", holdout()},  // the dock's, also while ARX (which trains on all of it) is chosen
      {"patience", o.patience},
      {"mfs", o.mfs},
      {"mf", QString::fromLatin1(membershipKindName(o.mf))},
      {"split", split()},
  };
}

void TrainingDock::applySettingsJson(const QJsonObject& json) {
  FitOptions o = options();
  o.holdout = holdout();
  const auto integer = [&json](const char* key, int& target) {
    if (json.value(QLatin1String(key)).isDouble()) target = json.value(QLatin1String(key)).toInt();
  };
  if (std::optional<ModelKind> kind = parseModelKind(json.value("model").toString().toStdString()))
    o.model = *kind;
  integer("ny", o.structure.ny);
  integer("nu", o.structure.nu);
  integer("nk", o.structure.nk);
  if (json.value("hidden").isDouble()) o.hidden = {json.value("hidden").toInt()};
  if (std::optional<Algorithm> a = parseAlgorithm(json.value("algorithm").toString().toStdString()))
    o.algorithm = *a;
  if (std::optional<LmStrategy> st =
          parseLmStrategy(json.value("lm_strategy").toString().toStdString()))
    o.lmStrategy = *st;
  integer("epochs", o.epochs);
  integer("restarts", o.restarts);
  if (json.value("linear").isBool()) o.linear = json.value("linear").toBool();
  if (json.value("ensemble").isBool()) o.ensemble = json.value("ensemble").toBool();
  integer("free_run_epochs", o.freeRunEpochs);
  if (json.value("seed").isDouble()) o.seed = std::uint64_t(json.value("seed").toDouble());
  if (json.value("holdout").isDouble()) o.holdout = json.value("holdout").toDouble();
  if (json.value("patience").isDouble()) o.patience = json.value("patience").toDouble();
  integer("mfs", o.mfs);
  if (std::optional<MembershipKind> mf =
          parseMembershipKind(json.value("mf").toString().toStdString()))
    o.mf = *mf;
  // An ANFIS trains by hybrid learning whatever the algorithm box says (it is greyed out then):
  // the box keeps a network's algorithm.
  if (o.algorithm == Algorithm::Hybrid) o.algorithm = Algorithm::Lm;
  const ModelKind chosen = o.model;
  o.model = ModelKind::Mlp;  // so that setOptions() takes the hold-out whatever the model
  setOptions(o);
  o.model = chosen;
  setOptions(o);
  if (json.value("split").isDouble()) setSplit(json.value("split").toDouble());
}

}  // namespace airmotor
