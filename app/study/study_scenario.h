#pragma once
// The study's scenarios (docs/paper.md): the experiment, the three models' settings and the PI
// test of a run of the study, as data. `airmotor paper` runs them; the workbench's Tools > Set
// up the study puts the same settings into its docks, so that both give the same numbers.

#include <cstdint>
#include <string>
#include <string_view>

#include "model/anfis.h"
#include "signal/excitation_spec.h"
#include "train/fit.h"

namespace airmotor::study {

inline constexpr double kTs = 0.055;         ///< s
inline constexpr double kRunSeconds = 20.0;  ///< s of each PI run
inline constexpr double kSplit = 0.5;        ///< the estimation half of the record
inline constexpr std::uint64_t kDefaultSeed = 2;
inline constexpr const char* kPlant = "sim:low";

/// The experiment, the ANFIS test bed and the PI scenario of a run of the study.
struct Scenario {
  const char* name;  ///< `airmotor paper --scenario NAME`
  SignalKind signal;
  int levels;       ///< of a multi-level PRBS
  int clock;        ///< samples per bit (per level)
  double duration;  ///< s of record
  /// The ANFIS test bed: lags, membership functions, epochs; `trainDefaults` takes the rest as
  /// `airmotor train` does (hold-out 0.2 for checking, ridge chosen on it, free-run checks),
  /// else the study's (no hold-out, 100 epochs).
  int anfisNy, anfisNu;
  MembershipKind anfisMf;
  int anfisEpochs;
  bool trainDefaults;
  double kp, ki, setpoint;
  const char* limit;  ///< as `airmotor control --limit`
};

/// The default: feasible on the simulated motor and a test bed on any seed (issue 19): a 5-level
/// PRBS, each level held 1.98 s, 220 s; ANFIS ny 1, nu 2, 2 Gaussian MFs per regressor, trained
/// as `airmotor train` does; Kp -1, Ki -4 and a 38 % limit (-778 .. 778 counts on the motor and
/// on every model of it).
inline constexpr Scenario kFeasible{"feasible", SignalKind::MultilevelPrbs,
                                    5,          36,
                                    220.0,      1,
                                    2,          MembershipKind::Gauss,
                                    500,        true,
                                    -1.0,       -4.0,
                                    200.0,      "38%"};
/// The study as written: its PRBS (-850 / -650, a bit every 5 samples, 110 s); ANFIS ny 2, nu 2,
/// 2 gbell MFs, 100 epochs; Kp -0.5, Ki -3 and its 33 % limit of the -850 .. -650 travel its
/// model was trained on, in counts (the record carries the motor's actuator, on which "33%" is
/// -676 .. 675, inside the dead band). Infeasible on the motor itself: at -716 counts it does not
/// reach 200 rev/min.
inline constexpr Scenario kStudy{
    "study", SignalKind::Prbs, 2, 5, 110.0, 2, 2, MembershipKind::GBell, 100, false, -0.5, -3.0,
    200.0,   "-716:-650"};

/// kFeasible or kStudy by name; nullptr for another.
const Scenario* findScenario(std::string_view name);

/// The record's excitation on a plant whose preset travels over [uMin, uMax] (sim:low: -850 ..
/// -650 counts), seeded with `seed`.
ExcitationSpec excitation(const Scenario& s, double uMin, double uMax, std::uint64_t seed);

/// The study's three models.
enum class StudyModel { Mlp, Elman, Anfis };
inline constexpr StudyModel kStudyModels[] = {StudyModel::Mlp, StudyModel::Elman,
                                              StudyModel::Anfis};

/// How the study fits `model` on the estimation half, for one input, trained from `seed`: the
/// NARX MLP and the Elman network ny 2, nu 2, 15 tansig, Levenberg-Marquardt, 500 epochs (the
/// MLP stopped on its held-out free run with trainDefaults, the Elman network always on its last
/// quarter); the ANFIS model as the scenario says.
FitOptions fitOptions(const Scenario& s, StudyModel model, std::uint64_t seed);

/// "mlp", "elman", "anfis": the model's files' stem in `airmotor paper`'s output.
const char* modelKey(StudyModel model);
/// How fitOptions trains it, in words, for the report.
std::string trainingText(const Scenario& s, StudyModel model);

}  // namespace airmotor::study
