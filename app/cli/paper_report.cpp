// The report of `airmotor paper` and its figures, from a StudyRun (paper_study.h): the
// counterparts of the study's Fig. 4-10, 12, 15, 17 and 18 drawn with the workbench's plot
// widgets, the tables, and the PDF and HTML through ReportDocument.
#include <qcustomplot.h>
#include <QCoreApplication>
#include <QDate>
#include <QJsonObject>
#include <cmath>

#include "cli/paper_study.h"
#include "plot/plot_export.h"
#include "plot/step_response_plot.h"
#include "plot/time_series_plot.h"
#include "plot/training_plot.h"
#include "plot/validation_plots.h"
#include "report/report_document.h"

namespace airmotor::cli::paper {
namespace {

std::vector<double> concat(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  std::vector<double> v(a.data(), a.data() + a.size());
  v.insert(v.end(), b.data(), b.data() + b.size());
  return v;
}

// Lays a plot widget out at the figure's size (legends that wrap to the width need the resize
// events of a shown widget; WA_DontShowOnScreen keeps it off any screen).
void layOut(QWidget& w, QSize size) {
  w.setAttribute(Qt::WA_DontShowOnScreen);
  w.resize(size);
  w.show();
  QCoreApplication::processEvents();
}

// Head room above the data of every panel, so that a legend in the top corner hides none of it.
void roomForLegend(QCustomPlot* plot, double share = 0.35) {
  for (QCPAxisRect* rect : plot->axisRects()) {
    QCPAxis* y = rect->axis(QCPAxis::atLeft);
    y->setRangeUpper(y->range().upper + share * y->range().size());
  }
}

class Figures {
 public:
  Figures(const QDir& dir, ReportDocument& doc) : dir_(dir), doc_(doc) {}

  // Adds the figure to the report and writes NAME.png and NAME.pdf.
  Status add(QCustomPlot* plot, const QString& name, const QString& caption, QSize size = kFigure) {
    plot->replot();
    const int number = doc_.addFigure({plot}, caption, name, size);
    for (const char* suffix : {".png", ".pdf"}) {
      const QString path = dir_.filePath(name + QLatin1String(suffix));
      if (Status st = exportPlot(plot, path, size.width(), size.height()); !st) return st;
      files_.append(name + QLatin1String(suffix));
    }
    list_.append(QJsonObject{{"name", name},
                             {"number", number},
                             {"caption", caption},
                             {"png", name + QStringLiteral(".png")},
                             {"pdf", name + QStringLiteral(".pdf")}});
    return {};
  }
  QJsonArray list() const { return list_; }
  QStringList files() const { return files_; }

 private:
  QDir dir_;
  ReportDocument& doc_;
  QJsonArray list_;
  QStringList files_;
};

// A row of Table 2: model, prediction and the five integral/sum errors (and fit).
std::vector<ReportCell> metricsRow(const QString& model, const QString& kind,
                                   const ErrorMetrics& m) {
  return {model, kind, m.itae, m.iae, m.ise, m.sse, m.mse, m.fitPercent};
}

QString verdict(const CorrelationTest& t) {
  if (!t.failedBecause.empty()) return QStringLiteral("FAIL (diverged)");
  if (!t.notApplicable.empty()) return QStringLiteral("n/a");
  if (t.pass)
    return t.outside.empty() ? QStringLiteral("pass")
                             : QStringLiteral("pass (%1 out)").arg(t.outside.size());
  return QStringLiteral("FAIL (%1 out)").arg(t.outside.size());
}

// Section 1: the experiment, and the record (Figure 1).
Status reportExperiment(const StudyRun& run, ReportDocument& doc, Figures& figures) {
  const std::uint64_t seed = run.seed;
  const std::string& plantSpec = run.plantSpec;
  const PlantPreset* preset = &run.preset;
  const TimeSeries& record = run.record;
  const TimeSeries& estimation = run.split.estimation;
  const Scenario& scenario = *run.scenario;
  const std::string& uUnit = run.record.inputs().front().unit;
  const double splitTime = run.split.test.t0();
  const auto failure = [](const std::string& message) { return Error{message}; };
  doc.addHeading(QStringLiteral("1. Experiment"));
  doc.addParagraph(
      QStringLiteral(
          "The simulated air motor at its low-speed preset (%1) was excited with a %11 "
          "between %2 and %3 %4 (a new level every %5 samples), sampled every %6 s "
          "for %7 s (%8 samples, seed %9), as the study excites its rig. The first half of the "
          "record (%10 samples) is the estimation set, the second half the test set that no "
          "model sees in training.")
          .arg(q(plantSpec))
          .arg(preset->uMin)
          .arg(preset->uMax)
          .arg(q(uUnit))
          .arg(scenario.clock)
          .arg(kTs)
          .arg(scenario.duration)
          .arg(record.size())
          .arg(seed)
          .arg(estimation.size())
          .arg(scenario.signal == SignalKind::Prbs
                   ? QStringLiteral("pseudo-random binary sequence, as the study does,")
                   : QStringLiteral("%1-level pseudo-random sequence (a maximum-length sequence "
                                    "that visits every level equally often; the study's binary "
                                    "one leaves the amplitudes between its two levels unseen)")
                         .arg(scenario.levels)));
  {
    TimeSeriesPlot plot;
    plot.setSeries(record, QStringLiteral("Identification record, sim:low, PRBS"));
    layOut(plot, kFigure);
    roomForLegend(plot.customPlot());
    if (Status st = figures.add(
            plot.customPlot(), QStringLiteral("fig00_record"),
            QStringLiteral("The identification record: measured speed (above) and the "
                           "PRBS valve command (below). The study's experiment of section III; "
                           "estimation half 0-%1 s, test half after.")
                .arg(splitTime));
        !st)
      return failure(st.message());
  }
  return {};
}

// Section 2: the models and their training (Table 1), and Figures 2-5: the MLP's training,
// its predictions, the Elman network on the test half, ANFIS's predictions.
Status reportIdentification(const StudyRun& run, ReportDocument& doc, Figures& figures) {
  const TimeSeries& estimation = run.split.estimation;
  const TimeSeries& test = run.split.test;
  const std::vector<Identified>& models = run.models;
  const Identified& mlp = run.models[0];
  const Identified& elman = run.models[1];
  const Identified& anfis = run.models[2];
  const std::string& yUnit = run.record.outputs().front().unit;
  const QString yLabel = QStringLiteral("Speed (%1)").arg(q(run.record.outputs().front().unit));
  const double splitTime = run.split.test.t0();
  const auto failure = [](const std::string& message) { return Error{message}; };
  doc.addHeading(QStringLiteral("2. Identification"));
  doc.addParagraph(QStringLiteral(
      "Three NARX models of the speed y(k) from y(k-1), y(k-2), u(k-1) and u(k-2) were fitted "
      "to the estimation half, as in the study. Training errors in the curves are on the "
      "normalised scale the trainers work on; every other error is in rev/min."));
  {
    ReportTable t;
    t.caption = QStringLiteral("Table 1: the models and their training.");
    t.header = {QStringLiteral("Model"),  QStringLiteral("Training"), QStringLiteral("Parameters"),
                QStringLiteral("Epochs"), QStringLiteral("Stop"),     QStringLiteral("Time (s)")};
    for (const Identified& id : models)
      t.rows.push_back(
          {id.label, id.training, double(id.model->parameterCount()), double(id.summary.epochs),
           QString::fromLatin1(stopReasonName(id.summary.reason)), ReportCell(id.trainSeconds, 2)});
    doc.addTable(t);
  }
  {
    TrainingPlot plot;
    plot.setStepLabel(QStringLiteral("mu"));
    for (const EpochRecord& e : mlp.summary.history)
      plot.addEpoch(e);
    layOut(plot, kFigure);
    if (Status st = figures.add(plot.customPlot(), QStringLiteral("fig04_mlp_training_mse"),
                                QStringLiteral("(the study's Fig. 4, mean square "
                                               "error): the NARX MLP's training MSE per epoch "
                                               "of Levenberg-Marquardt (normalised), with mu "
                                               "and the gradient norm below."));
        !st)
      return failure(st.message());
  }
  const auto overlay = [&](const Identified& id, const QString& name, const QString& caption,
                           const QString& title) -> Status {
    OverlayPlot plot;
    const std::vector<double> t = concat(estimation.timeVector(), test.timeVector());
    plot.setLines(
        {{QStringLiteral("measured"), t, concat(estimation.y(), test.y())},
         {QStringLiteral("%1 OSA").arg(id.label), t,
          concat(id.validation.estimation.osa.prediction, id.validation.test.osa.prediction)},
         {QStringLiteral("%1 MPO (free run)").arg(id.label), t,
          concat(id.validation.estimation.mpo.prediction, id.validation.test.mpo.prediction)}},
        title, yLabel, splitTime);
    layOut(plot, kFigure);
    return figures.add(plot.customPlot(), name, caption);
  };
  if (Status st = overlay(mlp, QStringLiteral("fig05_mlp_actual_predicted"),
                          QStringLiteral("(the study's Fig. 5, actual and predicted "
                                         "output): measured speed and the NARX MLP's one-step-"
                                         "ahead (OSA) and free-run (MPO) predictions over both "
                                         "halves; the dashed line marks the test half."),
                          QStringLiteral("NARX MLP: actual and predicted output"));
      !st)
    return failure(st.message());
  {
    // The study's Fig. 12: target, network output and their difference on data it never saw.
    const SetValidation& v = elman.validation.test;
    const Eigen::VectorXd e = test.y() - v.mpo.prediction;
    Result<TimeSeries> series = TimeSeries::create(
        kTs, {{"error y - Elman", yUnit, e}},
        {{"target (measured)", yUnit, test.y()}, {"Elman output (MPO)", yUnit, v.mpo.prediction}},
        test.t0());
    if (!series) return failure(series.message());
    TimeSeriesPlot plot;
    plot.setSeries(*series, QStringLiteral("Elman network on the test half"));
    layOut(plot, kFigure);
    roomForLegend(plot.customPlot());
    if (Status st = figures.add(
            plot.customPlot(), QStringLiteral("fig12_elman_generalisation"),
            QStringLiteral("(the study's Fig. 12, generalisation capability): the "
                           "Elman network's free-run output against the measured speed on the "
                           "test half, which it never saw, and the error between them below."));
        !st)
      return failure(st.message());
  }
  if (Status st = overlay(anfis, QStringLiteral("fig15_anfis_prediction"),
                          QStringLiteral("(the study's Fig. 15, adaptation using "
                                         "ANFIS): measured speed and the ANFIS model's OSA and "
                                         "MPO predictions over both halves."),
                          QStringLiteral("ANFIS: actual and predicted output"));
      !st)
    return failure(st.message());
  return {};
}

// Section 3: Tables 2-4 (the errors on both halves, the correlation tests), a warning for a
// free run that diverged, and Figures 6-10: the MLP's five correlation tests.
Status reportValidation(const StudyRun& run, ReportDocument& doc, Figures& figures) {
  const std::vector<Identified>& models = run.models;
  const Identified& mlp = run.models[0];
  const auto failure = [](const std::string& message) { return Error{message}; };
  doc.addHeading(QStringLiteral("3. Validation"));
  doc.addParagraph(QStringLiteral(
      "Each model was run one step ahead (OSA: measured outputs in the regressor) and in free "
      "run (MPO: its own outputs fed back) over both halves. ITAE = sum t|e|Ts, IAE = sum "
      "|e|Ts, ISE = sum e^2 Ts, SSE = sum e^2 and MSE = SSE/N, e = y - prediction in rev/min, "
      "from the third sample of each half on (t from that sample)."));
  const QStringList metricsHeader{QStringLiteral("Model"), QStringLiteral("Prediction"),
                                  QStringLiteral("ITAE"),  QStringLiteral("IAE"),
                                  QStringLiteral("ISE"),   QStringLiteral("SSE"),
                                  QStringLiteral("MSE"),   QStringLiteral("Fit (%)")};
  for (const auto& [caption, test2] :
       {std::pair{QStringLiteral("Table 2 (the study's Table 2, model training results): the "
                                 "errors on the test half."),
                  true},
        std::pair{QStringLiteral("Table 3: the same on the estimation half."), false}}) {
    ReportTable t;
    t.caption = caption;
    t.header = metricsHeader;
    for (const Identified& id : models) {
      const SetValidation& s = test2 ? id.validation.test : id.validation.estimation;
      t.rows.push_back(metricsRow(id.label, QStringLiteral("OSA"), s.osa.metrics));
      t.rows.push_back(metricsRow(
          id.label, s.mpo.diverged ? QStringLiteral("MPO (diverged)") : QStringLiteral("MPO"),
          s.mpo.metrics));
    }
    doc.addTable(t);
  }
  // A free run that diverged is no prediction: said in words, not only marked in the tables.
  for (const Identified& id : models) {
    for (const auto& [half, s] : {std::pair{"estimation", &id.validation.estimation},
                                  std::pair{"test", &id.validation.test}}) {
      if (!s->mpo.diverged) continue;
      doc.addParagraph(
          QStringLiteral("Warning: the %1's free run diverged on the %2 half, so its "
                         "MPO errors above are not those of a prediction and its "
                         "correlation tests fail. %3")
              .arg(id.label, QLatin1String(half), QString::fromStdString(s->mpo.verdict)));
    }
  }
  {
    ReportTable t;
    t.caption = QStringLiteral(
        "Table 4: the five correlation tests of the OSA residuals on the test half (95 % band, "
        "lags -20..20; a test passes with no more lags outside than chance allows).");
    t.header = {QStringLiteral("Model"), QStringLiteral("ee"),   QStringLiteral("ue"),
                QStringLiteral("u2e"),   QStringLiteral("u2e2"), QStringLiteral("eeu")};
    for (const Identified& id : models) {
      std::vector<ReportCell> row{id.label};
      for (const CorrelationTest& c : id.validation.test.osa.tests.tests)
        row.push_back(verdict(c));
      t.rows.push_back(row);
    }
    doc.addTable(t);
  }
  {
    const char* const names[] = {"fig06_mlp_corr_ee", "fig07_mlp_corr_ue", "fig08_mlp_corr_u2e",
                                 "fig09_mlp_corr_u2e2", "fig10_mlp_corr_eeu"};
    const char* const study[] = {"auto-correlation of residuals",
                                 "cross-correlation of residuals and input",
                                 "cross-correlation of residuals and input square",
                                 "cross-correlation of residuals square and input square",
                                 "cross-correlation of residuals and (input*residuals)"};
    for (int i = 0; i < 5; ++i) {
      CorrelationPlot plot;
      plot.setTest(mlp.validation.test.osa.tests.tests[std::size_t(i)],
                   QStringLiteral("NARX MLP, OSA, test half"));
      const QSize size(640, 250);  // three to a page
      layOut(plot, size);
      if (Status st =
              figures.add(plot.customPlot(), QLatin1String(names[i]),
                          QStringLiteral("(the study's Fig. %1, %2): %3 of the "
                                         "NARX MLP's OSA residuals on the test half, "
                                         "with the 95 % band.")
                              .arg(6 + i)
                              .arg(QLatin1String(study[i]),
                                   CorrelationPlot::testLabel(
                                       mlp.validation.test.osa.tests.tests[std::size_t(i)].kind)),
                          size);
          !st)
        return failure(st.message());
    }
  }
  return {};
}

// Section 4: the PI runs on the ANFIS model (Table 5, Figures 11-12); `progress` hears when
// the setpoint is out of the model's reach.
Status reportControl(const StudyRun& run, ReportDocument& doc, Figures& figures,
                     const std::function<void(const std::string&)>& progress) {
  const std::vector<ControlRun>& runs = run.runs;
  const InputRange& limits = run.limits;
  const SignalInfo& plantInput = run.plantInput;
  const SignalInfo& plantOutput = run.plantOutput;
  const Scenario& scenario = *run.scenario;
  const std::string& yUnit = run.record.outputs().front().unit;
  const std::string& uUnit = run.record.inputs().front().unit;
  const auto failure = [](const std::string& message) { return Error{message}; };
  doc.addHeading(QStringLiteral("4. PI control"));
  doc.addParagraph(
      QStringLiteral(
          "As in the study, the ANFIS model of the low-speed region served as the test bed: a "
          "PI controller (position form, Kp %1, Ki %2 per s; negative because the speed rises "
          "as the command falls) stepped the setpoint to %3 %4 from rest, with the control "
          "signal limited to %9 (%5 .. %6 %7), for %8 s, "
          "once without anti-windup and once with it (conditional integration).")
          .arg(scenario.kp)
          .arg(scenario.ki)
          .arg(scenario.setpoint)
          .arg(q(yUnit))
          .arg(limits.min)
          .arg(limits.max)
          .arg(q(uUnit))
          .arg(kRunSeconds)
          .arg(scenario.signal == SignalKind::Prbs
                   ? QStringLiteral("the study's 33 % of the travel the model was trained on")
                   : QStringLiteral(
                         "38 % of the motor's travel from rest, on the model as on the motor "
                         "(the study's Kp -0.5, Ki -3 and 33 % are not feasible on the simulated "
                         "motor: 33 % of its travel lies in its dead band, and 33 % of the "
                         "trained travel does not reach 200 rev/min; docs/paper.md)")));
  {
    ReportTable t;
    t.caption = QStringLiteral(
        "Table 5: the step responses (the study: 44 % overshoot without "
        "anti-windup, 11 % with it).");
    t.header = {QStringLiteral("Run"),
                QStringLiteral("Overshoot (%)"),
                QStringLiteral("Study (%)"),
                QStringLiteral("Rise (s)"),
                QStringLiteral("Settling (s)"),
                QStringLiteral("Steady error (rev/min)"),
                QStringLiteral("IAE (rev/min s)"),
                QStringLiteral("Saturated (s)")};
    for (const ControlRun& c : runs) {
      const StepMetrics& m = c.run.metrics;
      t.rows.push_back(
          {c.name, ReportCell(m.overshootPercent, 3),
           ReportCell(c.mode == AntiWindup::None ? kStudyOvershootNone : kStudyOvershootWith, 2),
           m.riseTime, m.settlingTime,
           std::abs(m.steadyStateError) < 1e-6 ? 0.0 : m.steadyStateError,  // rounding noise
           m.iae, m.timeSaturated});
    }
    doc.addTable(t);
    const bool reached = setpointReached(runs[0].run, scenario.setpoint) &&
                         setpointReached(runs[1].run, scenario.setpoint);
    if (!reached) progress("note: the setpoint is out of reach of this seed's ANFIS model");
    doc.addParagraph(
        reached
            ? QStringLiteral(
                  "Without anti-windup the integral keeps summing while the command sits at the "
                  "limit, so the command stays there after the speed has passed the setpoint and "
                  "the speed runs on towards what the limit allows before it comes back; with "
                  "conditional integration the integral is held while the command is limited. "
                  "The study reports 44 % and 11 %.")
            : QStringLiteral(
                  "On this seed's ANFIS model the speed does not reach the setpoint in at least "
                  "one run (see the steady-state error): the model's static gain at the limit is "
                  "too low or too high, so the overshoots do not measure windup here. A PRBS "
                  "visits only the two ends of the input range, and how the model behaves at "
                  "constant inputs between them is left to extrapolation; `--scenario study --seed "
                  "2` "
                  "reproduces the study's scenario (docs/paper.md)."));
  }
  {
    StepResponsePlot plot;
    plot.setSignals(plantInput, plantOutput);
    for (const ControlRun& c : runs) {
      plot.beginRun(c.name, kRunSeconds, limits.min, limits.max);
      std::vector<StepResponsePlot::Sample> samples;
      for (Eigen::Index k = 0; k < c.run.t.size(); ++k)
        samples.push_back({c.run.t[k], c.run.r[k], c.run.y[k], c.run.u[k], c.run.uUnsat[k]});
      plot.appendSamples(samples);
      plot.finishRun();
    }
    layOut(plot, QSize(kFigure.width(), 2 * 320));
    plot.resetView();
    // Drawn apart, the upper plot needs its own time axis.
    plot.outputPlot()->xAxis->setTickLabels(true);
    plot.outputPlot()->xAxis->setLabel(QStringLiteral("Time (s)"));
    if (Status st = figures.add(plot.outputPlot(), QStringLiteral("fig17_pi_response"),
                                QStringLiteral("(the study's Fig. 17, system "
                                               "response): the speed with and without "
                                               "anti-windup and the setpoint (dashed)."),
                                QSize(640, 340));
        !st)
      return failure(st.message());
    if (Status st = figures.add(plot.controlPlot(), QStringLiteral("fig18_pi_control_signal"),
                                QStringLiteral("(the study's Fig. 18, control "
                                               "signal): the applied command (solid) and the "
                                               "controller's request before the 33 % limit "
                                               "(dotted), colours as in the figure above; shaded: "
                                               "time in saturation."),
                                QSize(640, 340));
        !st)
      return failure(st.message());
  }
  return {};
}

}  // namespace

bool setpointReached(const ClosedLoopRun& run, double setpoint) {
  if (run.y.size() == 0) return false;
  const double band = 0.02 * std::abs(setpoint - run.y[0]);
  return ((run.y.array() - setpoint).abs() <= band).any();
}

Result<ReportFiles> writeStudyReport(const StudyRun& run, const QDir& dir,
                                     const std::function<void(const std::string&)>& progress) {
  const auto path = [&dir](const QString& name) { return dir.filePath(name); };
  const std::uint64_t seed = run.seed;
  QStringList files;
  ReportDocument doc(
      {QStringLiteral("Modelling, simulation and PI control of a pneumatic motor"),
       QStringLiteral("The study reproduced on the simulated air motor (seed %1)").arg(seed),
       QStringLiteral("Identification of the low-speed region with NARX MLP, "
                      "Elman and ANFIS models; PI control with anti-windup"),
       QDate::currentDate()});
  Figures figures(dir, doc);
  for (Status (*section)(const StudyRun&, ReportDocument&, Figures&) :
       {&reportExperiment, &reportIdentification, &reportValidation})
    if (Status st = section(run, doc, figures); !st) return Error{st.message()};
  if (Status st = reportControl(run, doc, figures, progress); !st) return Error{st.message()};
  doc.addHeading(QStringLiteral("5. Files"));
  doc.addParagraph(
      QStringLiteral("Everything above is in %1: the record (data.csv), the models as JSON, "
                     "their validation (MODEL_validation.json, MODEL_residuals.csv), Table 2 as "
                     "table2.csv, the control runs (pi_none.csv, pi_clamp.csv; columns "
                     "t,r,y,u,u_unsat), each figure as PNG and PDF, and every number of this "
                     "report in paper.json. Reproduce with: airmotor paper --out DIR --seed %2.")
          .arg(dir.absolutePath())
          .arg(seed));
  files << figures.files();
  if (Status st = doc.writePdf(path(QStringLiteral("report.pdf"))); !st) return Error{st.message()};
  if (Status st = doc.writeHtml(path(QStringLiteral("report.html"))); !st)
    return Error{st.message()};
  files << QStringLiteral("report.pdf") << QStringLiteral("report.html");
  return ReportFiles{figures.list(), files, doc.pageCount()};
}

}  // namespace airmotor::cli::paper
