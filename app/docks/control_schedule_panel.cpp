#include "docks/control_schedule_panel.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QGridLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLocale>
#include <QPushButton>
#include <QTableWidget>
#include <cmath>
#include <limits>
#include <utility>

#include "docks/buddy_label.h"
#include "io/atomic_file.h"
#include "plot/value_text.h"

namespace airmotor {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// A number cell keeps the exact value it was given here, shown to 6 digits: a file read and
// saved again is the same file, and a cell the user retypes takes the typed value.
constexpr int kExactRole = Qt::UserRole;
// The name cell keeps how the point's gains were found (the file's "tuning").
constexpr int kTuningRole = Qt::UserRole + 1;

QString cellText(double v) {
  return std::isnan(v) ? QString() : QString::number(v, 'g', 6);
}

QTableWidgetItem* numberItem(double v) {
  auto* item = new QTableWidgetItem(cellText(v));
  if (!std::isnan(v)) item->setData(kExactRole, v);
  item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
  return item;
}

}  // namespace

ControlSchedulePanel::ControlSchedulePanel(SetupSource source, QWidget* parent)
    : QGroupBox(tr("Gain schedule"), parent),
      source_(std::move(source)),
      table_(new QTableWidget(0, ColumnCount)),
      add_(new QPushButton(tr("Add point"))),
      remove_(new QPushButton(tr("Remove point"))),
      variable_(new QComboBox),
      blend_(new QComboBox),
      hysteresis_(new QDoubleSpinBox),
      load_(new QPushButton(tr("Load..."))),
      save_(new QPushButton(tr("Save..."))),
      method_(new QComboBox),
      tune_(new QPushButton(tr("Tune schedule"))),
      status_(new QLabel) {
  setCheckable(true);
  setChecked(false);
  setToolTip(
      tr("On: a run takes its gains (and actuator range) from this table, region by region, "
         "changed bumplessly as it goes. Off: the fixed Kp and Ki of the PI controller"));
  table_->setToolTip(
      tr("One operating point a row, in increasing 'At'. Empty u min, u max: the run's limit; "
         "empty 'Up to': halfway to the next point"));
  table_->verticalHeader()->setDefaultSectionSize(table_->fontMetrics().height() + 6);
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  table_->horizontalHeader()->setMinimumSectionSize(48);
  table_->setMinimumHeight(4 * (table_->fontMetrics().height() + 6) + 8);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  add_->setToolTip(tr("Add an operating point after the selected one"));
  remove_->setToolTip(tr("Remove the selected operating point"));
  variable_->addItem(tr("Setpoint"), int(ScheduleVariable::Setpoint));
  variable_->addItem(tr("Measurement"), int(ScheduleVariable::Measurement));
  variable_->setToolTip(
      tr("What picks the region: the setpoint (regions change with the steps) or the measured "
         "output (they follow the speed)"));
  blend_->addItem(tr("Switched"), int(ScheduleBlend::Switched));
  blend_->addItem(tr("Interpolated"), int(ScheduleBlend::Interpolated));
  blend_->setToolTip(
      tr("Switched: the gains of the region the variable is in. Interpolated: linear between "
         "neighbouring points, held beyond the first and the last"));
  hysteresis_->setRange(0.0, 1e6);
  hysteresis_->setDecimals(1);
  hysteresis_->setSingleStep(5.0);
  hysteresis_->setKeyboardTracking(false);
  hysteresis_->setToolTip(
      tr("Switched: how far beyond a boundary the variable must go to leave a region, so that a "
         "noisy measurement at a boundary does not chatter between gains"));
  load_->setToolTip(tr("Read a gain schedule file (JSON, as airmotor tune-schedule writes)"));
  save_->setToolTip(tr("Write this schedule to a file airmotor control --schedule reads"));
  method_->addItem(tr("SIMC"), int(TuningMethod::Simc));
  method_->addItem(tr("ITAE"), int(TuningMethod::Itae));
  method_->setToolTip(
      tr("How each region's PI is tuned: SIMC from a step test's FOPDT, or SIMC refined for the "
         "least ITAE of the step into the region from the one below (overshoot at most 10 %)"));
  status_->setWordWrap(true);
  status_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  status_->setText(tr("No schedule: load one, tune one or add points."));

  // The table above two rows: what it is scheduled on; editing, the file and the tuning.
  auto* grid = new QGridLayout;
  grid->addWidget(table_, 0, 0, 1, 8);
  grid->addWidget(buddyLabel(tr("On"), variable_), 1, 0);
  grid->addWidget(variable_, 1, 1, 1, 2);
  grid->addWidget(blend_, 1, 3, 1, 2);
  grid->addWidget(buddyLabel(tr("Hysteresis"), hysteresis_), 1, 5);
  grid->addWidget(hysteresis_, 1, 6, 1, 2);
  grid->addWidget(add_, 2, 0, 1, 2);
  grid->addWidget(remove_, 2, 2);
  grid->addWidget(load_, 2, 3);
  grid->addWidget(save_, 2, 4);
  grid->addWidget(buddyLabel(tr("Tune"), method_), 2, 5);
  grid->addWidget(method_, 2, 6);
  grid->addWidget(tune_, 2, 7);
  grid->addWidget(status_, 3, 0, 1, 8);
  grid->setRowStretch(0, 1);
  setLayout(grid);
  updateHeaders();

  connect(add_, &QPushButton::clicked, this, [this] {
    const int row = table_->currentRow() >= 0 ? table_->currentRow() + 1 : table_->rowCount();
    table_->insertRow(row);
    table_->setItem(row, Name, new QTableWidgetItem);
    for (int c = At; c < ColumnCount; ++c)
      table_->setItem(row, c, numberItem(kNaN));
    table_->setCurrentCell(row, Name);
  });
  connect(remove_, &QPushButton::clicked, this, [this] {
    if (table_->currentRow() >= 0) table_->removeRow(table_->currentRow());
  });
  connect(load_, &QPushButton::clicked, this, &ControlSchedulePanel::loadInteractively);
  connect(save_, &QPushButton::clicked, this, &ControlSchedulePanel::saveInteractively);
  // One button: Tune schedule, and Cancel while the regions are being tuned.
  connect(tune_, &QPushButton::clicked, this, [this] {
    if (isTuning())
      cancelTuning();
    else
      tuneSchedule(TuningMethod(method_->currentData().toInt()));
  });
  tuning_.setPriority(Job::Priority::Background);  // computation: the window first
  connect(&tuning_, &Job::finished, this, &ControlSchedulePanel::finishTuning);
  setTunable(true);
}

ControlSchedulePanel::~ControlSchedulePanel() = default;  // tuning_ stops and waits

void ControlSchedulePanel::updateHeaders() {
  const QString in = unitText(input_), out = unitText(output_);
  const auto withUnit = [](const QString& name, const QString& unit) {
    return unit.isEmpty() ? name : QStringLiteral("%1 (%2)").arg(name, unit);
  };
  table_->setHorizontalHeaderLabels({tr("Name"), withUnit(tr("At"), out), tr("Kp"), tr("Ki"),
                                     withUnit(tr("u min"), in), withUnit(tr("u max"), in),
                                     withUnit(tr("Up to"), out)});
  const QString tips[ColumnCount] = {
      tr("The region's name, shown on the plot and in the run's region column"),
      tr("The scheduling variable's value at the operating point, output units"),
      tr("The proportional gain there, input units per output unit"),
      tr("The integral gain there, input units per output unit and second"),
      tr("The region's lowest actuator command; empty: the run's limit"),
      tr("The region's highest actuator command; empty: the run's limit"),
      tr("Switched: the top of the region, where the next begins; empty: halfway to the next "
         "point")};
  for (int c = 0; c < ColumnCount; ++c)
    if (QTableWidgetItem* h = table_->horizontalHeaderItem(c)) h->setToolTip(tips[c]);
  hysteresis_->setSuffix(out.isEmpty() ? QString() : QLatin1Char(' ') + out);
}

void ControlSchedulePanel::setUnits(const SignalInfo& input, const SignalInfo& output) {
  input_ = input;
  output_ = output;
  updateHeaders();
}

void ControlSchedulePanel::setTunable(bool tunable, const QString& reason) {
  tuneReason_ = tunable ? QString() : reason;
  if (isTuning()) return;  // the button is Cancel meanwhile
  tune_->setEnabled(tunable);
  tune_->setToolTip(tunable ? tr("Tune a PI at the simulator's low, medium and high operating "
                                 "points with this limit and anti-windup, as airmotor "
                                 "tune-schedule does, and fill the table")
                            : reason);
}

QString ControlSchedulePanel::statusText() const {
  return status_->text();
}

void ControlSchedulePanel::setStatus(const QString& text, bool error) {
  status_->setText(text);
  status_->setStyleSheet(error ? QStringLiteral("color: #b00020") : QString());
}

// ---- The table ------------------------------------------------------------------------------

void ControlSchedulePanel::addRow(const ScheduledPoint& p, const QString& tuning) {
  const int row = table_->rowCount();
  table_->insertRow(row);
  auto* name = new QTableWidgetItem(QString::fromStdString(p.name));
  name->setData(kTuningRole, tuning);
  name->setToolTip(tuning);
  table_->setItem(row, Name, name);
  const double values[] = {p.at, p.kp, p.ki, p.uMin, p.uMax, p.upTo};
  for (int c = At; c < ColumnCount; ++c)
    table_->setItem(row, c, numberItem(values[c - At]));
}

void ControlSchedulePanel::clear() {
  table_->setRowCount(0);
}

void ControlSchedulePanel::setFile(const ScheduleFile& file) {
  clear();
  for (std::size_t i = 0; i < file.schedule.points.size(); ++i)
    addRow(file.schedule.points[i],
           i < file.tuning.size() ? QString::fromStdString(file.tuning[i]) : QString());
  variable_->setCurrentIndex(variable_->findData(int(file.schedule.variable)));
  blend_->setCurrentIndex(blend_->findData(int(file.schedule.blend)));
  hysteresis_->setValue(file.schedule.hysteresis);
  meta_ = file;
  meta_.schedule.points.clear();
  meta_.tuning.clear();
}

Result<GainSchedule> ControlSchedulePanel::schedule() const {
  GainSchedule s;
  s.variable = ScheduleVariable(variable_->currentData().toInt());
  s.blend = ScheduleBlend(blend_->currentData().toInt());
  s.hysteresis = hysteresis_->value();
  if (table_->rowCount() == 0)
    return Error{tr("Gain schedule: the table has no operating point; load, tune or add one.")
                     .toStdString()};
  for (int row = 0; row < table_->rowCount(); ++row) {
    ScheduledPoint p;
    const QTableWidgetItem* name = table_->item(row, Name);
    p.name = name ? name->text().trimmed().toStdString() : std::string();
    double* fields[] = {&p.at, &p.kp, &p.ki, &p.uMin, &p.uMax, &p.upTo};
    for (int c = At; c < ColumnCount; ++c) {
      const QTableWidgetItem* item = table_->item(row, c);
      const QString text = item ? item->text().trimmed() : QString();
      const bool required = c == At || c == Kp || c == Ki;
      double v = kNaN;
      if (!text.isEmpty()) {
        const QVariant exact = item->data(kExactRole);
        bool ok = false;
        if (exact.isValid() && text == cellText(exact.toDouble())) {
          v = exact.toDouble();
          ok = true;
        } else {
          v = QLocale().toDouble(text, &ok);
          if (!ok) v = text.toDouble(&ok);  // a number typed with a point in any locale
        }
        if (!ok || !std::isfinite(v))
          return Error{tr("Gain schedule, row %1, %2: '%3' is not a number.")
                           .arg(row + 1)
                           .arg(table_->horizontalHeaderItem(c)->text(), text)
                           .toStdString()};
      } else if (required) {
        return Error{tr("Gain schedule, row %1, %2: a number is needed.")
                         .arg(row + 1)
                         .arg(table_->horizontalHeaderItem(c)->text())
                         .toStdString()};
      }
      *fields[c - At] = v;
    }
    s.points.push_back(p);
  }
  if (const std::string e = s.validate(); !e.empty())
    return Error{tr("Gain schedule: %1 (points[0] is the table's first row).")
                     .arg(QString::fromStdString(e))
                     .toStdString()};
  return s;
}

Result<ScheduleFile> ControlSchedulePanel::file() const {
  Result<GainSchedule> s = schedule();
  if (!s) return s.error();
  ScheduleFile f = meta_;
  f.schedule = *s;
  if (f.inputUnit.empty()) f.inputUnit = input_.unit;
  if (f.outputUnit.empty()) f.outputUnit = output_.unit;
  f.tuning.clear();
  bool anyTuning = false;
  for (int row = 0; row < table_->rowCount(); ++row) {
    const QTableWidgetItem* name = table_->item(row, Name);
    f.tuning.push_back(name ? name->data(kTuningRole).toString().toStdString() : std::string());
    anyTuning = anyTuning || !f.tuning.back().empty();
  }
  if (!anyTuning) f.tuning.clear();
  return f;
}

// ---- Files ----------------------------------------------------------------------------------

bool ControlSchedulePanel::loadFile(const QString& path) {
  Result<ScheduleFile> read = readScheduleFile(path);
  if (!read) {
    setStatus(QString::fromStdString(read.message()), true);
    return false;
  }
  setFile(*read);
  QString text = tr("Read %n operating point(s) from %1.", nullptr, table_->rowCount())
                     .arg(QFileInfo(path).fileName());
  if (!read->outputUnit.empty() && !output_.unit.empty() && read->outputUnit != output_.unit)
    text +=
        QLatin1Char(' ') + tr("Warning: its operating points are in %1, the plant measures %2.")
                               .arg(QString::fromStdString(read->outputUnit), unitText(output_));
  setStatus(text);
  return true;
}

bool ControlSchedulePanel::saveFile(const QString& path) {
  Result<ScheduleFile> f = file();
  if (!f) {
    setStatus(QString::fromStdString(f.message()), true);
    return false;
  }
  if (Status st = writeFileAtomically(path, scheduleToJson(*f)); !st) {
    setStatus(QString::fromStdString(st.message()), true);
    return false;
  }
  setStatus(tr("Wrote %n operating point(s) to %1.", nullptr, int(f->schedule.points.size()))
                .arg(QFileInfo(path).fileName()));
  return true;
}

void ControlSchedulePanel::loadInteractively() {
  const QString path = QFileDialog::getOpenFileName(this, tr("Load gain schedule"), QString(),
                                                    tr("Gain schedules (*.json)"));
  if (!path.isEmpty()) loadFile(path);
}

void ControlSchedulePanel::saveInteractively() {
  QString path =
      QFileDialog::getSaveFileName(this, tr("Save gain schedule"), QStringLiteral("schedule.json"),
                                   tr("Gain schedules (*.json)"));
  if (path.isEmpty()) return;
  if (QFileInfo(path).suffix().isEmpty()) path += QStringLiteral(".json");
  saveFile(path);
}

// ---- Tuning ---------------------------------------------------------------------------------

bool ControlSchedulePanel::tuneSchedule(TuningMethod method) {
  const auto fail = [this](const QString& message) {
    setStatus(message, true);
    emit refused(message);
    return false;
  };
  if (isTuning()) return fail(tr("A schedule is being tuned."));
  if (!tuneReason_.isEmpty()) return fail(tuneReason_);
  const Setup setup = source_();
  if (!setup.open) return fail(tr("Choose a plant first."));
  if (!setup.limits) return fail(QString::fromStdString(setup.limits.message()));

  // The regions' operating points and boundaries, as `airmotor tune-schedule --regions
  // low,medium,high` takes them.
  std::vector<ScheduledPoint> points = simulatorRegions({"low", "medium", "high"}).value();
  TuningRequest base;
  base.method = method;
  base.duration = kTuningDuration;
  base.limits = *setup.limits;
  base.antiWindup = setup.antiWindup;
  base.tt = setup.tt;
  base.seed = setup.seed;
  std::vector<TuningRequest> requests;
  for (std::size_t i = 0; i < points.size(); ++i)
    requests.push_back(regionTuningRequest(base, points, i));
  tuningMeta_ = ScheduleFile{};
  tuningMeta_.plant = setup.key.toStdString();
  tuningMeta_.inputUnit = setup.input.unit;
  tuningMeta_.outputUnit = setup.output.unit;
  tuningMeta_.ts = setup.ts;
  tunedPlant_ = setup.plant;
  tunedMethod_ = method_->itemText(method_->findData(int(method)));
  outcome_.reset();
  const auto makePlant = [open = setup.open, seed = setup.seed] { return open(seed); };
  tuning_.start([this, makePlant, requests, points](std::stop_token stop) mutable {
    Tuned tuned;
    for (std::size_t i = 0; i < points.size(); ++i) {
      const QString name = QString::fromStdString(points[i].name);
      tuning_.post([this, name, i, n = points.size()] {
        setStatus(tr("Tuning %1 (%2 of %3) on %4...").arg(name).arg(i + 1).arg(n).arg(tunedPlant_));
      });
      Result<TuningResult> r = suggestPiGains(makePlant, requests[i], stop);
      if (!r) {
        auto failed = std::make_shared<Result<Tuned>>(Error{
            tr("region %1: %2").arg(name, QString::fromStdString(r.message())).toStdString()});
        tuning_.post([this, failed] { outcome_ = failed; });
        return Status{};
      }
      points[i].kp = r->gains.kp;
      points[i].ki = r->gains.ki;
      tuned.tuning.push_back(r->summary);
    }
    tuned.points = points;
    auto done = std::make_shared<Result<Tuned>>(std::move(tuned));
    tuning_.post([this, done] { outcome_ = done; });
    return Status{};
  });
  tune_->setText(tr("Cancel"));
  tune_->setToolTip(tr("Stop the tuning; the table stays as it was"));
  setStatus(
      tr("Tuning the low, medium and high regions by %1 on %2...").arg(tunedMethod_, tunedPlant_));
  return true;
}

void ControlSchedulePanel::cancelTuning() {
  tuning_.requestStop();
}

void ControlSchedulePanel::finishTuning() {
  tune_->setText(tr("Tune schedule"));
  setTunable(tuneReason_.isEmpty(), tuneReason_);
  const Result<Tuned> outcome =
      outcome_ ? *outcome_ : Result<Tuned>(Error{"the tuning returned nothing"});
  outcome_.reset();
  if (!outcome) {
    setStatus(tr("No schedule tuned: %1").arg(QString::fromStdString(outcome.message())), true);
    emit tuningFinished(false);
    return;
  }
  ScheduleFile file = tuningMeta_;
  file.schedule.points = outcome->points;
  file.schedule.variable = ScheduleVariable(variable_->currentData().toInt());
  file.schedule.blend = ScheduleBlend(blend_->currentData().toInt());
  file.schedule.hysteresis = hysteresis_->value();
  file.tuning = outcome->tuning;
  if (const std::string e = file.schedule.validate(); !e.empty()) {
    setStatus(tr("The tuned gains make no schedule: %1").arg(QString::fromStdString(e)), true);
    emit tuningFinished(false);
    return;
  }
  setFile(file);
  QStringList gains;
  for (const ScheduledPoint& p : file.schedule.points)
    gains << tr("%1 Kp %2, Ki %3")
                 .arg(QString::fromStdString(p.name), shortNumber(p.kp), shortNumber(p.ki));
  setStatus(tr("Tuned by %1 on %2: %3.")
                .arg(tunedMethod_, tunedPlant_, gains.join(QStringLiteral("; "))));
  emit tuningFinished(true);
}

}  // namespace airmotor
