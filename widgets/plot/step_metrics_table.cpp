#include "plot/step_metrics_table.h"

#include <QColor>
#include <QHeaderView>
#include <QStringList>
#include <cmath>

#include "plot/frozen_column.h"
#include "plot/value_text.h"

namespace airmotor {
namespace {

enum Column {
  kRunColumn,
  kPlantColumn,
  kKpColumn,
  kKiColumn,
  kAntiWindupColumn,
  kLimitsColumn,
  kSetpointColumn,
  kOvershootColumn,
  kWarningColumn,  // beside the overshoot, which reads 0 % for a motor that never moved
  kRiseColumn,
  kSettlingColumn,
  kPeakColumn,
  kSteadyColumn,
  kIaeColumn,
  kIseColumn,
  kItaeColumn,
  kMaxUColumn,
  kSaturatedColumn,
  kEndColumn,
  kColumnCount
};

// A number cell: the exact value in Qt::UserRole, a readable one as text.
QTableWidgetItem* numberItem(double v, const QString& unit = {}) {
  auto* item =
      new QTableWidgetItem(std::isfinite(v) ? QString::number(v, 'g', 5) : QStringLiteral("—"));
  item->setData(Qt::UserRole, v);
  item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
  if (!unit.isEmpty()) item->setToolTip(unit);
  return item;
}

// A gain as it started; one changed while the run went follows an arrow.
QTableWidgetItem* gainItem(double start, double end) {
  QTableWidgetItem* item = numberItem(start);
  if (start != end)
    item->setText(QStringLiteral("%1→%2").arg(shortNumber(start), shortNumber(end)));
  return item;
}

}  // namespace

StepMetricsTable::StepMetricsTable(QWidget* parent) : QTableWidget(parent) {
  setColumnCount(kColumnCount);
  setEditTriggers(QAbstractItemView::NoEditTriggers);
  setSelectionBehavior(QAbstractItemView::SelectRows);
  verticalHeader()->setVisible(false);
  horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  setToolTip(tr("Step metrics of every run, measured from y(0) to the final setpoint"));
  setUnits({}, {});
  freezeFirstColumn(this);  // the run's name stays in view while the metrics scroll
}

void StepMetricsTable::setUnits(const SignalInfo& input, const SignalInfo& output) {
  input_ = input;
  output_ = output;
  const QString y = unitText(output).isEmpty() ? tr("y's unit") : unitText(output);
  const QString u = unitText(input).isEmpty() ? tr("u's unit") : unitText(input);
  QStringList h(kColumnCount);
  h[kRunColumn] = tr("Run");
  h[kPlantColumn] = tr("Plant");
  h[kKpColumn] = tr("Kp");
  h[kKiColumn] = tr("Ki");
  h[kAntiWindupColumn] = tr("Anti-windup");
  h[kLimitsColumn] = tr("Limits (%1)").arg(u);
  h[kSetpointColumn] = tr("Setpoint (%1)").arg(y);
  h[kOvershootColumn] = tr("Overshoot (%)");
  h[kRiseColumn] = tr("Rise time (s)");
  h[kSettlingColumn] = tr("Settling time (s)");
  h[kPeakColumn] = tr("Peak time (s)");
  h[kSteadyColumn] = tr("Steady-state error (%1)").arg(y);
  h[kIaeColumn] = tr("IAE (%1·s)").arg(y);
  h[kIseColumn] = tr("ISE ((%1)²·s)").arg(y);
  h[kItaeColumn] = tr("ITAE (%1·s²)").arg(y);
  h[kMaxUColumn] = tr("max |u| (%1)").arg(u);
  h[kSaturatedColumn] = tr("Saturated (s)");
  h[kWarningColumn] = tr("Warning");
  h[kEndColumn] = tr("End");
  setHorizontalHeaderLabels(h);
  horizontalHeaderItem(kSettlingColumn)
      ->setToolTip(tr("Within 2 % of the step for good; — when it never settled"));
  horizontalHeaderItem(kSaturatedColumn)
      ->setToolTip(tr("Time during which the limit stage changed u"));
  horizontalHeaderItem(kWarningColumn)
      ->setToolTip(tr("A run that never moved, or one that did not settle but oscillates"));
}

void StepMetricsTable::addRun(const StepMetricsRow& run) {
  const StepMetrics& m = run.metrics;
  const int row = rowCount();
  const QString y = unitText(output_), u = unitText(input_);
  insertRow(row);
  auto* name = new QTableWidgetItem(run.name);
  name->setData(Qt::DecorationRole, run.colour);
  name->setToolTip(run.toolTip);
  setItem(row, kRunColumn, name);
  setItem(row, kPlantColumn, new QTableWidgetItem(run.plant));
  setItem(row, kKpColumn, gainItem(run.kp, run.kpEnd));
  setItem(row, kKiColumn, gainItem(run.ki, run.kiEnd));
  setItem(row, kAntiWindupColumn, new QTableWidgetItem(run.antiWindup));
  setItem(row, kLimitsColumn,
          new QTableWidgetItem(QStringLiteral("%1 .. %2")
                                   .arg(shortNumber(run.limits.min), shortNumber(run.limits.max))));
  setItem(row, kSetpointColumn, numberItem(run.setpoint, y));
  setItem(row, kOvershootColumn, numberItem(m.overshootPercent, tr("%")));
  setItem(row, kRiseColumn, numberItem(m.riseTime, tr("s")));
  setItem(row, kSettlingColumn, numberItem(m.settlingTime, tr("s")));
  setItem(row, kPeakColumn, numberItem(m.peakTime, tr("s")));
  setItem(row, kSteadyColumn, numberItem(m.steadyStateError, y));
  setItem(row, kIaeColumn, numberItem(m.iae, y + tr("·s")));
  setItem(row, kIseColumn, numberItem(m.ise, QStringLiteral("(%1)²·s").arg(y)));
  setItem(row, kItaeColumn, numberItem(m.itae, y + tr("·s²")));
  setItem(row, kMaxUColumn, numberItem(m.maxAbsU, u));
  setItem(row, kSaturatedColumn, numberItem(m.timeSaturated, tr("s")));
  auto* warning = new QTableWidgetItem(warningText(m, y));
  if (!warning->text().isEmpty()) warning->setForeground(QColor(0xb0, 0x00, 0x20));
  setItem(row, kWarningColumn, warning);
  auto* end = new QTableWidgetItem(run.end);
  end->setToolTip(run.endToolTip);
  setItem(row, kEndColumn, end);
  scrollToBottom();
}

QString StepMetricsTable::warningText(const StepMetrics& m, const QString& unit) {
  QStringList parts;
  if (std::isfinite(m.peakResponsePercent) && m.peakResponsePercent < 10.0)
    parts << tr("never reached 10 % of the step (at most %1 %)")
                 .arg(shortNumber(m.peakResponsePercent));
  if (m.oscillationAmplitude > 0.0)
    parts << tr("sustained oscillation of ±%1 %2, period %3 s")
                 .arg(shortNumber(m.oscillationAmplitude), unit, shortNumber(m.oscillationPeriod));
  return parts.join(QStringLiteral("; "));
}

void StepMetricsTable::clearRuns() {
  setRowCount(0);
}

QString StepMetricsTable::text() const {
  QStringList lines;
  QStringList header;
  for (int c = 0; c < columnCount(); ++c)
    header << horizontalHeaderItem(c)->text();
  lines << header.join(QLatin1Char('\t'));
  for (int r = 0; r < rowCount(); ++r) {
    QStringList row;
    for (int c = 0; c < columnCount(); ++c)
      row << (item(r, c) ? item(r, c)->text() : QString());
    lines << row.join(QLatin1Char('\t'));
  }
  return lines.join(QLatin1Char('\n')) + QLatin1Char('\n');
}

}  // namespace airmotor
