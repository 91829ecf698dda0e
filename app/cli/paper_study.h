#pragma once
// The study as `airmotor paper` runs it (docs/paper.md): its settings, what a run produces, and
// the report written from that. paper_command.cpp runs the study; paper_report.cpp writes the
// report and the figures.

#include <QByteArray>
#include <QDir>
#include <QJsonArray>
#include <QJsonObject>
#include <QSize>
#include <QString>
#include <QStringList>
#include <chrono>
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
#include "study/study_scenario.h"
#include "train/training.h"
#include "validate/validation.h"

namespace airmotor::cli::paper {

using study::kFeasible;
using study::kRunSeconds;
using study::kStudy;
using study::kTs;
using study::Scenario;

inline constexpr double kStudyOvershootNone = 44.0, kStudyOvershootWith = 11.0;  // %
inline const QSize kFigure(640, 400);  // layout pixels of a figure

/// Seconds of wall time since `since`.
inline double secondsSince(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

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

/// The output folder of a run: the files written into it so far (names relative to it, in
/// order, as paper.json lists them) and where each step's progress line goes.
struct PaperOutput {
  QDir dir;
  QStringList files;
  std::function<void(const std::string&)> progress;
  QString path(const QString& name) const { return dir.filePath(name); }
  /// Writes `bytes` to `name` atomically and lists it; fails naming the file.
  Status write(const QString& name, const QByteArray& bytes);
};

/// The steps of a run (paper_steps.cpp), each failing with its message. 1: the scenario's
/// excitation through the simulator (data.csv) and the record's halves.
Status recordStudy(StudyRun& run, PaperOutput& out);
/// 2: the NARX MLP, the Elman network and ANFIS trained on the estimation half, written and
/// validated (NAME.json, NAME_residuals.csv, NAME_validation.json), and table2.csv.
Status identifyStudyModels(StudyRun& run, PaperOutput& out);
/// 3: the PI runs on the ANFIS model without and with anti-windup (pi_none.csv, pi_clamp.csv).
Status runStudyControl(StudyRun& run, PaperOutput& out);
/// 5 (after the report, 4): paper.json, every number the report prints.
QJsonObject paperJson(const StudyRun& run, const ReportFiles& report, const QStringList& files,
                      double figureSeconds, double totalSeconds);

}  // namespace airmotor::cli::paper
