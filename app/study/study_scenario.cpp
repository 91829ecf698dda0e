#include "study/study_scenario.h"

#include <cmath>

namespace airmotor::study {

const Scenario* findScenario(std::string_view name) {
  for (const Scenario* s : {&kFeasible, &kStudy})
    if (name == s->name) return s;
  return nullptr;
}

ExcitationSpec excitation(const Scenario& s, double uMin, double uMax, std::uint64_t seed) {
  ExcitationSpec e;
  e.kind = s.signal;
  e.levels = s.levels;
  e.min = uMin;
  e.max = uMax;
  e.clockPeriod = s.clock;
  e.ts = kTs;
  e.samples = static_cast<Eigen::Index>(std::floor(s.duration / kTs + 1e-9));
  e.seed = seed;
  return e;
}

FitOptions fitOptions(const Scenario& s, StudyModel model, std::uint64_t seed) {
  FitOptions o;
  o.structure.inputs = 1;
  o.seed = seed;
  switch (model) {
    case StudyModel::Mlp:
      o.model = ModelKind::Mlp;
      o.algorithm = Algorithm::Lm;
      o.lmStrategy = LmStrategy::Trainlm;  // the study's (MATLAB's trainlm), whatever the default
      o.hidden = {15};
      o.epochs = 500;
      if (s.trainDefaults) {  // as `airmotor train --model mlp` (cli/fit_options.cpp)
        o.holdout = kDefaultHoldout;
        o.freeRunChecks = true;
      }
      break;
    case StudyModel::Elman:
      // Early stopping, as the study suggests for the Elman network's generalisation: the last
      // quarter of the estimation half checks, the best checking epoch is kept.
      o.model = ModelKind::Elman;
      o.algorithm = Algorithm::Lm;
      o.lmStrategy = LmStrategy::Trainlm;
      o.hidden = {15};
      o.epochs = 500;
      o.holdout = 0.25;
      break;
    case StudyModel::Anfis:
      o.model = ModelKind::Anfis;
      o.algorithm = Algorithm::Hybrid;
      o.structure.ny = s.anfisNy;
      o.structure.nu = s.anfisNu;
      o.mfs = 2;
      o.mf = s.anfisMf;
      o.epochs = s.anfisEpochs;
      if (s.trainDefaults) {  // as `airmotor train --model anfis` (cli/fit_options.cpp)
        o.holdout = kDefaultHoldout;
        o.autoRidge = true;
        o.freeRunChecks = true;
      }
      // The study as written trained with MATLAB's anfis, which steps the gbell slopes in the
      // same raw units as the widths and centres.
      o.anfisRangeScaledSlopes = s.trainDefaults;
      break;
  }
  return o;
}

const char* modelKey(StudyModel model) {
  switch (model) {
    case StudyModel::Mlp:
      return "mlp";
    case StudyModel::Elman:
      return "elman";
    case StudyModel::Anfis:
      return "anfis";
  }
  return "";
}

std::string trainingText(const Scenario& s, StudyModel model) {
  switch (model) {
    case StudyModel::Mlp:
      return s.trainDefaults ? "ny 2, nu 2, 15 tansig, Levenberg-Marquardt, up to 500 epochs, "
                               "stopped on the free run of the last 20 % of the estimation half "
                               "(the best epoch kept)"
                             : "ny 2, nu 2, 15 tansig, Levenberg-Marquardt, 500 epochs";
    case StudyModel::Elman:
      return "ny 2, nu 2, 15 recurrent tansig, Levenberg-Marquardt, 500 epochs, early stopping "
             "on the last quarter of the estimation half";
    case StudyModel::Anfis: {
      const int rules = 1 << (s.anfisNy + s.anfisNu);
      return "ny " + std::to_string(s.anfisNy) + ", nu " + std::to_string(s.anfisNu) + ", 2 " +
             (s.anfisMf == MembershipKind::Gauss ? "Gaussian" : "gbell") + " MFs per regressor (" +
             std::to_string(rules) + " rules), hybrid learning, " + std::to_string(s.anfisEpochs) +
             " epochs" +
             (s.trainDefaults ? ", checked on the last 20 % of the estimation half (the best "
                                "epoch kept, the ridge chosen there)"
                              : "");
    }
  }
  return {};
}

}  // namespace airmotor::study
