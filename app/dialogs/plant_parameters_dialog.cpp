#include "dialogs/plant_parameters_dialog.h"

#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

#include "common/numbers.h"
#include "io/sim_preset_json.h"
#include "plant/air_motor_fields.h"

namespace airmotor {
namespace {

enum Column { kKey, kValue, kUnit, kDescription };

QDoubleSpinBox* levelBox() {
  auto* b = new QDoubleSpinBox;
  b->setRange(-1e6, 1e6);
  b->setDecimals(2);
  return b;
}

}  // namespace

PlantParametersDialog::PlantParametersDialog(const SimPreset& preset, QWidget* parent)
    : QDialog(parent),
      base_(preset),
      name_(new QLineEdit),
      ts_(new QDoubleSpinBox),
      uMin_(levelBox()),
      uMax_(levelBox()),
      table_(new QTableWidget),
      problem_(new QLabel) {
  setWindowTitle(tr("Simulated air motor: parameters"));
  ts_->setRange(0.001, 60);
  ts_->setDecimals(4);
  ts_->setSuffix(tr(" s"));
  table_->setColumnCount(4);
  table_->setHorizontalHeaderLabels({tr("Parameter"), tr("Value"), tr("Unit"), tr("Meaning")});
  table_->horizontalHeader()->setStretchLastSection(true);
  table_->verticalHeader()->hide();
  name_->setToolTip(tr("Name under which the edited parameters are saved as a preset"));
  ts_->setToolTip(tr("Sample time of the simulated rig, in seconds"));
  uMin_->setToolTip(tr("Lowest DAC command of the excitation, in counts"));
  uMax_->setToolTip(tr("Highest DAC command of the excitation, in counts"));
  table_->setToolTip(tr("The simulator's physical parameters: edit the Value column"));
  problem_->setStyleSheet(QStringLiteral("color: #b00020"));
  problem_->setWordWrap(true);

  auto* form = new QFormLayout;
  form->addRow(tr("Preset name"), name_);
  form->addRow(tr("Sample time"), ts_);
  form->addRow(tr("Excitation low level (counts)"), uMin_);
  form->addRow(tr("Excitation high level (counts)"), uMax_);
  auto* buttons = new QDialogButtonBox;
  QPushButton* open = buttons->addButton(tr("Open preset..."), QDialogButtonBox::ActionRole);
  QPushButton* save =
      buttons->addButton(tr("Save as preset and use it..."), QDialogButtonBox::AcceptRole);
  buttons->addButton(QDialogButtonBox::Cancel);
  open->setToolTip(tr("Load the parameters of a preset saved as JSON"));
  save->setToolTip(tr("Save the parameters as a preset and use it for the next acquisition"));
  connect(open, &QPushButton::clicked, this, &PlantParametersDialog::openInteractively);
  connect(save, &QPushButton::clicked, this, &PlantParametersDialog::saveInteractively);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);

  auto* layout = new QVBoxLayout(this);
  layout->addLayout(form);
  layout->addWidget(table_, 1);
  layout->addWidget(problem_);
  layout->addWidget(buttons);
  resize(900, 700);
  load(preset);
}

void PlantParametersDialog::load(const SimPreset& preset) {
  base_ = preset;
  name_->setText(QString::fromStdString(preset.name));
  ts_->setValue(preset.ts);
  uMin_->setValue(preset.uMin);
  uMax_->setValue(preset.uMax);
  const std::vector<ParameterField> fields = parameterFields(base_.motor);
  table_->setRowCount(static_cast<int>(fields.size()));
  for (int row = 0; row < table_->rowCount(); ++row) {
    const ParameterField& f = fields[static_cast<std::size_t>(row)];
    const auto fixed = [](const QString& text) {
      auto* item = new QTableWidgetItem(text);
      item->setFlags(item->flags() & ~Qt::ItemIsEditable);
      return item;
    };
    table_->setItem(row, kKey, fixed(QString::fromStdString(f.key)));
    table_->setItem(row, kValue,
                    new QTableWidgetItem(QString::fromStdString(shortestNumber(f.get()))));
    table_->setItem(row, kUnit, fixed(QString::fromStdString(f.unit)));
    table_->setItem(row, kDescription, fixed(QString::fromStdString(f.description)));
  }
  table_->resizeColumnsToContents();
  problem_->clear();
}

Result<SimPreset> PlantParametersDialog::edited() const {
  SimPreset p = base_;
  p.name = name_->text().trimmed().toStdString();
  if (p.name.empty()) return Error{"The preset needs a name."};
  p.ts = ts_->value();
  p.uMin = uMin_->value();
  p.uMax = uMax_->value();
  const std::vector<ParameterField> fields = parameterFields(p.motor);
  for (int row = 0; row < table_->rowCount(); ++row) {
    const ParameterField& f = fields[static_cast<std::size_t>(row)];
    bool ok = false;
    const double v = table_->item(row, kValue)->text().trimmed().toDouble(&ok);
    if (!ok) {
      return Error{f.key + ": '" + table_->item(row, kValue)->text().toStdString() +
                   "' is not a number"};
    }
    f.set(v);
  }
  if (Status s = p.motor.validate(); !s) return Error{s.message()};
  return p;
}

QString PlantParametersDialog::saveTo(const QString& path) {
  Result<SimPreset> p = edited();
  if (!p) return QString::fromStdString(p.message());
  if (Status s = writeSimPreset(path, *p); !s) return QString::fromStdString(s.message());
  savedPath_ = path;
  return {};
}

void PlantParametersDialog::saveInteractively() {
  if (Result<SimPreset> p = edited(); !p) {
    problem_->setText(QString::fromStdString(p.message()));
    return;
  }
  const QString path = QFileDialog::getSaveFileName(this, tr("Save simulator preset"),
                                                    name_->text() + QStringLiteral(".json"),
                                                    tr("Simulator presets (*.json)"));
  if (path.isEmpty()) return;
  if (const QString error = saveTo(path); !error.isEmpty()) {
    problem_->setText(error);
    return;
  }
  accept();
}

void PlantParametersDialog::openInteractively() {
  const QString path = QFileDialog::getOpenFileName(this, tr("Open simulator preset"), {},
                                                    tr("Simulator presets (*.json)"));
  if (path.isEmpty()) return;
  Result<SimPreset> p = readSimPreset(path);
  if (!p) {
    problem_->setText(QString::fromStdString(p.message()));
    return;
  }
  load(*p);
}

}  // namespace airmotor
