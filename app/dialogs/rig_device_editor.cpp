#include "dialogs/rig_device_editor.h"

#include <QCheckBox>
#include <QComboBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QSpinBox>
#include <algorithm>
#include <climits>
#include <iterator>

namespace airmotor {
namespace {

constexpr ModbusRegister::Table kTables[3] = {
    ModbusRegister::Table::Input, ModbusRegister::Table::Holding, ModbusRegister::Table::Coils};

}  // namespace

RigDeviceEditor::RigDeviceEditor(QWidget* parent) : QStackedWidget(parent) {
  addWidget(makeModbusPage());
  addWidget(makeFirmataPage());
}

QSpinBox* RigDeviceEditor::intField(const QString& name, int min, int max, const QString& suffix) {
  auto* s = new QSpinBox;
  s->setObjectName(name);
  s->setRange(min, max);
  s->setSuffix(suffix);
  return s;
}

RigDeviceEditor::RegisterFields RigDeviceEditor::registerFields(const QString& name) {
  RegisterFields f;
  f.table = new QComboBox;
  f.table->setObjectName(name + QStringLiteral(".table"));
  f.table->addItems({tr("input register"), tr("holding register"), tr("coils")});
  f.address = intField(name + QStringLiteral(".address"), 0, 65535);
  f.isSigned = new QCheckBox(tr("signed (16-bit)"));
  f.isSigned->setObjectName(name + QStringLiteral(".signed"));
  return f;
}

QWidget* RigDeviceEditor::makeModbusPage() {
  auto* page = new QWidget;
  auto* form = new QFormLayout(page);
  mbUnit_ = intField(QStringLiteral("modbus.unit"), 0, 255);
  mbTimeout_ = intField(QStringLiteral("modbus.timeout_ms"), 0, INT_MAX, tr(" ms"));
  mbRetries_ = intField(QStringLiteral("modbus.retries"), 0, INT_MAX);
  mbWatchdog_ = intField(QStringLiteral("modbus.watchdog_ms"), 0, INT_MAX, tr(" ms"));
  form->addRow(tr("Unit id"), mbUnit_);
  form->addRow(tr("Timeout per request"), mbTimeout_);
  form->addRow(tr("Retries after a timeout"), mbRetries_);
  form->addRow(tr("Server watchdog (0: none)"), mbWatchdog_);
  const std::pair<RegisterFields*, QString> regs[3] = {{&mbSpeed_, tr("Speed")},
                                                       {&mbCommand_, tr("PCV command")},
                                                       {&mbValves_, tr("Valves V1..V4")}};
  const char* keys[3] = {"modbus.speed", "modbus.command", "modbus.valves"};
  for (int i = 0; i < 3; ++i) {
    *regs[i].first = registerFields(QLatin1String(keys[i]));
    auto* row = new QHBoxLayout;
    row->addWidget(regs[i].first->table);
    row->addWidget(new QLabel(tr("address")));
    row->addWidget(regs[i].first->address);
    row->addWidget(regs[i].first->isSigned);
    form->addRow(regs[i].second, row);
  }
  return page;
}

QWidget* RigDeviceEditor::makeFirmataPage() {
  auto* page = new QWidget;
  auto* form = new QFormLayout(page);
  fmBaud_ = intField(QStringLiteral("firmata.baud"), 0, INT_MAX, tr(" baud"));
  fmChannel_ = intField(QStringLiteral("firmata.speed_channel"), 0, 15);
  fmChannel_->setPrefix(QStringLiteral("A"));
  fmPcvPin_ = intField(QStringLiteral("firmata.pcv_pin"), 0, 127);
  fmPwmMax_ = intField(QStringLiteral("firmata.pwm_max"), 0, 16383);
  form->addRow(tr("Baud rate"), fmBaud_);
  form->addRow(tr("Speed: analog channel"), fmChannel_);
  form->addRow(tr("PCV: PWM pin"), fmPcvPin_);
  form->addRow(tr("PWM full scale (pwm_max)"), fmPwmMax_);
  auto* pins = new QHBoxLayout;
  for (int v = 0; v < 4; ++v) {
    fmValvePins_[std::size_t(v)] = intField(QStringLiteral("firmata.valve_pins%1").arg(v), 0, 127);
    fmValvePins_[std::size_t(v)]->setPrefix(QStringLiteral("V%1: D").arg(v + 1));
    pins->addWidget(fmValvePins_[std::size_t(v)]);
  }
  form->addRow(tr("Valve pins"), pins);
  return page;
}

void RigDeviceEditor::setMaps(const RigProfile& p) {
  mbUnit_->setValue(p.modbus.unit);
  mbTimeout_->setValue(p.modbus.timeoutMs);
  mbRetries_->setValue(p.modbus.retries);
  mbWatchdog_->setValue(p.modbus.watchdogMs);
  const std::pair<RegisterFields*, const ModbusRegister*> regs[3] = {
      {&mbSpeed_, &p.modbus.speed},
      {&mbCommand_, &p.modbus.command},
      {&mbValves_, &p.modbus.valves}};
  for (const auto& [fields, reg] : regs) {
    fields->table->setCurrentIndex(
        int(std::find(std::begin(kTables), std::end(kTables), reg->table) - std::begin(kTables)));
    fields->address->setValue(reg->address);
    fields->isSigned->setChecked(reg->isSigned);
  }
  fmBaud_->setValue(p.firmata.baud);
  fmChannel_->setValue(p.firmata.speedChannel);
  fmPcvPin_->setValue(p.firmata.pcvPin);
  for (std::size_t v = 0; v < 4; ++v)
    fmValvePins_[v]->setValue(p.firmata.valvePins[v]);
  fmPwmMax_->setValue(p.firmata.pwmMax);
}

void RigDeviceEditor::apply(RigProfile& p) const {
  p.modbus.unit = mbUnit_->value();
  p.modbus.timeoutMs = mbTimeout_->value();
  p.modbus.retries = mbRetries_->value();
  p.modbus.watchdogMs = mbWatchdog_->value();
  const std::pair<const RegisterFields*, ModbusRegister*> regs[3] = {
      {&mbSpeed_, &p.modbus.speed},
      {&mbCommand_, &p.modbus.command},
      {&mbValves_, &p.modbus.valves}};
  for (const auto& [fields, reg] : regs) {
    reg->table = kTables[std::clamp(fields->table->currentIndex(), 0, 2)];
    reg->address = fields->address->value();
    reg->isSigned = fields->isSigned->isChecked();
  }
  p.firmata.baud = fmBaud_->value();
  p.firmata.speedChannel = fmChannel_->value();
  p.firmata.pcvPin = fmPcvPin_->value();
  for (std::size_t v = 0; v < 4; ++v)
    p.firmata.valvePins[v] = fmValvePins_[v]->value();
  p.firmata.pwmMax = fmPwmMax_->value();
}

}  // namespace airmotor
