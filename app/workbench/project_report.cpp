#include "workbench/project_report.h"

#include <qcustomplot.h>

#include <QCoreApplication>
#include <QHeaderView>
#include <QTableWidget>
#include <algorithm>
#include <cmath>

#include "anfis/membership_editor.h"
#include "docks/control_dock.h"
#include "docks/training_dock.h"
#include "docks/validation_dock.h"
#include "model/mimo.h"
#include "model/narx.h"
#include "model/narx_anfis.h"
#include "plot/step_metrics_table.h"
#include "plot/step_response_plot.h"
#include "plot/time_series_plot.h"
#include "plot/training_plot.h"
#include "plot/validation_plots.h"
#include "workbench/main_window.h"

namespace airmotor {
namespace {

// The report's strings, context "ProjectReport" for lupdate.
class Text {
  Q_DECLARE_TR_FUNCTIONS(ProjectReport)
};

// Columns [first, last] of a table widget as shown (its sort order included), after the
// `keep` leading ones, as a report table: an A4 page holds about nine columns.
ReportTable tableOf(const QTableWidget& widget, const QString& caption, int keep = 0, int first = 0,
                    int last = -1) {
  if (last < 0) last = widget.columnCount() - 1;
  std::vector<int> columns;
  for (int c = 0; c < keep; ++c)
    columns.push_back(c);
  for (int c = std::max(first, keep); c <= last && c < widget.columnCount(); ++c)
    columns.push_back(c);
  ReportTable t;
  t.caption = caption;
  for (int c : columns) {
    const QTableWidgetItem* h = widget.horizontalHeaderItem(c);
    t.header << (h ? h->text() : QString());
  }
  for (int r = 0; r < widget.rowCount(); ++r) {
    std::vector<ReportCell> row;
    for (int c : columns) {
      const QString text = widget.item(r, c) ? widget.item(r, c)->text() : QString();
      bool number = false;
      const double v = text.toDouble(&number);
      ReportCell cell(text);
      cell.numeric = number && std::isfinite(v);
      row.push_back(cell);
    }
    t.rows.push_back(std::move(row));
  }
  return t;
}

// A wide table widget as as many report tables as it takes, each with the `keep` leading
// (naming) columns and at most `perTable` of the others.
void addWideTable(ReportDocument& doc, const QTableWidget& widget, const QString& caption, int keep,
                  int perTable) {
  const int columns = widget.columnCount();
  for (int first = keep, part = 0; first < columns; first += perTable, ++part) {
    doc.addTable(tableOf(widget, part == 0 ? caption : Text::tr("%1 (continued)").arg(caption),
                         keep, first, std::min(columns - 1, first + perTable - 1)));
  }
}

QString channelNames(const std::vector<Channel>& channels) {
  QStringList names;
  for (const Channel& c : channels)
    names << (c.unit.empty() ? QString::fromStdString(c.name)
                             : QStringLiteral("%1 (%2)").arg(QString::fromStdString(c.name),
                                                             QString::fromStdString(c.unit)));
  return names.join(QStringLiteral(", "));
}

void addDataSets(ReportDocument& doc, const MainWindow& window) {
  doc.addHeading(Text::tr("Data sets"));
  const std::vector<ProjectSeries>& sets = window.dataSets();
  if (sets.empty()) {
    doc.addParagraph(Text::tr("The project has no data sets."));
    return;
  }
  ReportTable t;
  t.caption = Text::tr("Table 1: the data sets.");
  t.header = QStringList{Text::tr("Data set"),   Text::tr("Samples"), Text::tr("Ts (s)"),
                         Text::tr("Length (s)"), Text::tr("Inputs"),  Text::tr("Outputs")};
  for (const ProjectSeries& s : sets) {
    t.rows.push_back({QString::fromStdString(s.name), ReportCell(double(s.data.size())),
                      ReportCell(s.data.ts()), ReportCell(double(s.data.size()) * s.data.ts()),
                      channelNames(s.data.inputs()), channelNames(s.data.outputs())});
  }
  doc.addTable(t);
  int figure = 1;
  for (const ProjectSeries& s : sets) {
    TimeSeriesPlot plot;
    plot.resize(800, 420);
    const QString name = QString::fromStdString(s.name);
    plot.setSeries(s.data, name);
    doc.addFigure({plot.customPlot()},
                  Text::tr("Data set %1: its inputs (below) and outputs (above).").arg(name),
                  QStringLiteral("data%1").arg(figure++), QSize(800, 420));
  }
}

// The unit of regressor `input` of a NARX model (the output's for y(k-i), else its input
// channel's), from the record it was trained on; empty when not recorded.
std::string regressorUnit(const NarxStructure& st, const ModelData& data, int input) {
  if (input < st.ny) return data.outputUnits.empty() ? data.outputUnit : data.outputUnits.front();
  const auto channel = std::size_t((input - st.ny) / std::max(1, st.nu));
  if (channel < data.inputUnits.size()) return data.inputUnits[channel];
  return data.inputUnit;
}

// Every ANFIS model's membership functions: one plot per regressor, over its training range
// (issue 23).
void addAnfisFigures(ReportDocument& doc, const MainWindow& window) {
  int figure = 1;
  for (const TrainingDock::TrainedModel& m : window.trainingDock()->models()) {
    const auto* anfis = dynamic_cast<const NarxAnfis*>(m.model.get());
    if (!anfis || anfis->anfis().inputCount() == 0) continue;
    const Anfis& a = anfis->anfis();
    const NarxStructure& st = anfis->structure();
    const std::vector<std::string> names = narxRegressorNames(st);
    MembershipEditor editor;
    editor.setInputCount(a.inputCount());
    QList<QCustomPlot*> plots;
    for (int j = 0; j < a.inputCount(); ++j) {
      MembershipInput in;
      in.memberships = a.memberships()[std::size_t(j)];
      in.low = a.rangeLow()(j);
      in.high = a.rangeHigh()(j);
      const QString name = j < int(names.size()) ? QString::fromStdString(names[std::size_t(j)])
                                                 : Text::tr("input %1").arg(j + 1);
      const std::string unit = regressorUnit(st, m.data, j);
      in.label =
          unit.empty() ? name : QStringLiteral("%1 (%2)").arg(name, QString::fromStdString(unit));
      editor.setInput(j, in);
      editor.plot(j)->resize(800, 220);
      plots << editor.plot(j);
    }
    doc.addFigure(plots,
                  Text::tr("Membership functions of %1, one plot per regressor over the range it "
                           "was trained on.")
                      .arg(m.name),
                  QStringLiteral("anfis%1").arg(figure++), QSize(800, 220 * a.inputCount()));
  }
}

void addModels(ReportDocument& doc, const MainWindow& window) {
  doc.addHeading(Text::tr("Models"));
  const auto& models = window.trainingDock()->models();
  if (models.empty()) {
    doc.addParagraph(Text::tr("The project has no trained models."));
    return;
  }
  ReportTable t;
  t.caption = Text::tr(
      "Table 2: the models and their training (test MSE: one step ahead, on the "
      "test part, in the output's unit squared).");
  t.header = QStringList{Text::tr("Model"),   Text::tr("Type"), Text::tr("ny"),
                         Text::tr("nu"),      Text::tr("nk"),   Text::tr("Parameters"),
                         Text::tr("Epochs"),  Text::tr("Stop"), Text::tr("Time (s)"),
                         Text::tr("Test MSE")};
  const auto row = [&t](const QString& name, const Model& model, const TrainingSummary& training,
                        double testMse) {
    const NarxStructure& s = model.structure();
    t.rows.push_back(
        {name, QString::fromStdString(model.type()), ReportCell(double(s.ny)),
         ReportCell(double(s.nu)), ReportCell(double(s.nk)),
         ReportCell(double(model.parameterCount())), ReportCell(double(training.epochs)),
         QString::fromLatin1(stopReasonName(training.reason)), ReportCell(training.seconds),
         testMse >= 0 ? ReportCell(testMse) : ReportCell("-")});
  };
  for (const TrainingDock::TrainedModel& m : models) {
    if (!m.mimo) {
      row(m.name, *m.model, m.summary, m.testMse);
      continue;
    }
    // Several outputs: a row per output, its member (the other outputs among its inputs).
    for (int i = 0; i < m.mimo->outputCount(); ++i) {
      const auto k = std::size_t(i);
      const QString output = k < m.data.outputColumns.size()
                                 ? QString::fromStdString(m.data.outputColumns[k])
                                 : Text::tr("output %1").arg(i + 1);
      row(QStringLiteral("%1: %2").arg(m.name, output), m.mimo->member(i),
          k < m.memberTraining.size() ? m.memberTraining[k] : TrainingSummary{},
          k < m.memberTestMse.size() ? m.memberTestMse[k] : -1.0);
    }
  }
  doc.addTable(t);
  int figure = 1;
  for (const TrainingDock::TrainedModel& m : models) {
    if (m.summary.history.size() < 2) continue;
    TrainingPlot plot;
    plot.resize(800, 420);
    for (const EpochRecord& e : m.summary.history)
      plot.addEpoch(e);
    const QString name =
        m.mimo && !m.data.outputColumns.empty()
            ? QStringLiteral("%1: %2").arg(m.name, QString::fromStdString(m.data.outputColumns[0]))
            : m.name;
    doc.addFigure({plot.customPlot()},
                  Text::tr("Training of %1: mean square error per epoch (normalised units) above, "
                           "the step size (mu or the learning rate) and the gradient norm below.")
                      .arg(name),
                  QStringLiteral("training%1").arg(figure++), QSize(800, 420));
  }
  addAnfisFigures(doc, window);
}

void addValidation(ReportDocument& doc, MainWindow& window) {
  doc.addHeading(Text::tr("Validation"));
  ValidationDock* v = window.validationDock();
  if (v->table()->rowCount() == 0) {
    doc.addParagraph(
        Text::tr("No model was validated in this session (Validation dock > Validate)."));
    return;
  }
  doc.addParagraph(
      Text::tr("One step ahead (OSA: measured outputs in the regressors) and free run (MPO: the "
               "model's own outputs fed back) on the estimation and test parts of %1. Errors are "
               "e = y - prediction on the output's own scale.")
          .arg(v->validatedDataName()));
  // Diverged free runs and unstable models, said before the numbers that they invalidate.
  for (const QString& warning : v->warnings())
    doc.addParagraph(Text::tr("Warning: %1").arg(warning));
  // The first three columns name the model, the part and the prediction; the metrics follow.
  addWideTable(doc, *v->table(), Text::tr("Table 3: validation metrics"), 3, 6);
  doc.addFigure({v->osaPlot()->customPlot()},
                Text::tr("One-step-ahead predictions against the measured output."),
                QStringLiteral("osa"));
  doc.addFigure({v->mpoPlot()->customPlot()},
                Text::tr("Free-run (MPO) predictions against the measured output."),
                QStringLiteral("mpo"));
  for (int model = 0; model < v->outcomeCount(); ++model) {
    if (!v->outcomeOk(model)) continue;
    v->showCorrelations(model, 1);  // OSA residuals, test part
    QList<QCustomPlot*> plots;
    QStringList verdicts;
    for (int test = 0; test < 5; ++test) {
      CorrelationPlot* p = v->correlationPlot(test);
      plots << p->customPlot();
      verdicts << p->verdict();
    }
    doc.addFigure(
        plots,
        Text::tr("The five correlation tests of %1's OSA residuals on the test part, with "
                 "the 95 % band (ee, ue, u2e, u2e2, eeu: %2).")
            .arg(v->outcomeName(model), verdicts.join(QStringLiteral(", "))),
        QStringLiteral("correlations%1").arg(model + 1), QSize(800, 1000));
  }
  v->showSelectedCorrelations();  // what the dock's choosers say again
}

void addControl(ReportDocument& doc, const MainWindow& window) {
  doc.addHeading(Text::tr("PI control"));
  ControlDock* c = window.controlDock();
  if (c->runCount() == 0) {
    doc.addParagraph(Text::tr("The project has no control runs."));
    return;
  }
  doc.addParagraph(
      Text::tr("%n closed-loop run(s) of the PI controller with its limit stage; the speed and the "
               "setpoint above, the control signal with its limits below.",
               nullptr, c->runCount()));
  doc.addFigure({c->plot()->outputPlot(), c->plot()->controlPlot()},
                Text::tr("The step responses (above) and control signals (below) of every run."),
                QStringLiteral("control"), QSize(800, 700));
  addWideTable(doc, *c->metricsTable(), Text::tr("Table 4: step metrics of each run"), 1, 6);
  // A run on a model is evidence about the plant only where the model had training data
  // (issue 19): the share of each such run spent elsewhere.
  QStringList outside;
  for (const ControlDock::RunRecord& run : c->runs())
    if (std::isfinite(run.outsideTrainingShare))
      outside << Text::tr("%1 on %2: %3 %")
                     .arg(run.name, run.plant,
                          QString::number(100.0 * run.outsideTrainingShare, 'f', 1));
  if (!outside.isEmpty())
    doc.addParagraph(
        Text::tr("Share of each run on a model spent outside the model's training data (its input "
                 "or output outside the range it was trained on, or in a part of it that held "
                 "under 1 % of the training samples), where the model's response is no evidence "
                 "of the plant's: %1.")
            .arg(outside.join(QStringLiteral("; "))));
}

}  // namespace

ReportDocument projectReport(MainWindow& window) {
  ReportTitlePage title;
  title.title = Text::tr("Air Motor Workbench report");
  title.project = window.projectName();
  title.subtitle = Text::tr("%1 data set(s), %2 model(s), %3 control run(s)")
                       .arg(window.dataSets().size())
                       .arg(window.trainingDock()->models().size())
                       .arg(window.controlDock()->runCount());
  ReportDocument doc(title);
  addDataSets(doc, window);
  addModels(doc, window);
  addValidation(doc, window);
  addControl(doc, window);
  return doc;
}

}  // namespace airmotor
