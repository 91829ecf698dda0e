#pragma once
// The study as `airmotor paper` runs it (docs/paper.md): its settings, what a run produces, and
// the report written from that. paper_command.cpp runs the study; paper_report.cpp writes the
// report and the figures.

#include <QDir>
#include <QJsonArray>
#include <QSize>
#include <QString>
#include <QStringList>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "common/result.h"
#include "control/closed_loop.h"
#include "io/plant_spec.h"
#include "model/anfis.h"
#include "model/model.h"
#include "signal/excitation_spec.h"
#include "signal/split.h"
#include "train/training.h"
#include "validate/validation.h"

namespace airmotor::cli::paper {

inline constexpr double kTs = 0.055;  // s
inline constexpr double kRunSeconds = 20.0;

/// The experiment, the ANFIS test bed and the PI scenario of a run of the paper (docs/paper.md).
struct Scenario {
  const char* name;  ///< --scenario NAME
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
inline constexpr double kStudyOvershootNone = 44.0, kStudyOvershootWith = 11.0;  // %
inline const QSize kFigure(640, 400);  // layout pixels of a figure

/// A std::string as a QString (UTF-8), for the paper's files and report.
inline QString q(const std::string& s) {
  return QString::fromStdString(s);
}

/// One trained and validated model.
struct Identified {
  std::string key;   ///< "mlp", "elman", "anfis": its files' stem
  QString label;     ///< "NARX MLP"
  QString training;  ///< how it was trained, for the report
  std::unique_ptr<Model> model;
  TrainingSummary summary;
  double trainSeconds = 0.0;
  ModelValidation validation;
};

/// One PI run on the ANFIS model.
struct ControlRun {
  AntiWindup mode = AntiWindup::None;
  QString name;  ///< its legend entry
  QString file;  ///< its CSV in the output folder
  ClosedLoopRun run;
};

/// Everything a run of the study produced.
struct StudyRun {
  std::uint64_t seed = 2;
  const Scenario* scenario = &kFeasible;
  std::string plantSpec;  ///< "sim:low"
  PlantPreset preset;
  TimeSeries record;               ///< t,u,y of the PRBS experiment
  DataSplit split;                 ///< its estimation and test halves
  std::vector<Identified> models;  ///< mlp, elman, anfis
  std::vector<ControlRun> runs;    ///< without anti-windup, with it
  InputRange limits;               ///< the scenario's limit, in counts
  SignalInfo plantInput, plantOutput;
};

/// Whether the speed ever came within the settling band (2 % of the step) of the setpoint: on
/// some records' ANFIS models the 33 % limit cannot drive the speed that far, and then the
/// overshoot says nothing about windup.
bool setpointReached(const ClosedLoopRun& run, double setpoint);

/// What writeStudyReport wrote: the figures ({name, caption, png, pdf}), the files (relative to
/// the folder) and the PDF's pages.
struct ReportFiles {
  QJsonArray figures;
  QStringList files;
  int pages = 0;
};

/// Writes every figure as figNN_*.png and .pdf, report.pdf and report.html (with report_files/)
/// into `dir`. Needs a QApplication (the figures are QCustomPlot widgets, laid out offscreen).
/// `progress` gets a line for anything worth telling (a setpoint out of reach). Fails naming the
/// file that cannot be written.
Result<ReportFiles> writeStudyReport(const StudyRun& run, const QDir& dir,
                                     const std::function<void(const std::string&)>& progress);

}  // namespace airmotor::cli::paper
