#include "dialogs/rig_profile_dialog.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QSpinBox>
#include <QTabWidget>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

#include "dialogs/rig_device_editor.h"
#include "dialogs/rig_scaling_editor.h"

namespace airmotor {
namespace {

constexpr RigProfile::Kind kKinds[2] = {RigProfile::Kind::Modbus, RigProfile::Kind::Firmata};

QString plainNumber(double v) {
  return QLocale::c().toString(v, 'g', 6);
}

// "V1 + V4", or "none".
QString energised(const std::array<int, 4>& valves) {
  QStringList on;
  for (int i = 0; i < 4; ++i)
    if (valves[std::size_t(i)] != 0) on << QStringLiteral("V%1").arg(i + 1);
  return on.isEmpty() ? RigProfileDialog::tr("none") : on.join(QStringLiteral(" + "));
}

}  // namespace

RigProfileDialog::RigProfileDialog(QWidget* parent)
    : QDialog(parent),
      kind_(new QComboBox),
      name_(new QLineEdit),
      description_(new QLineEdit),
      limitsPreview_(new QLabel),
      bridgePreview_(new QLabel),
      device_(new RigDeviceEditor),
      message_(new QLabel) {
  setWindowTitle(tr("Rig profile"));
  setObjectName(QStringLiteral("rigProfileDialog"));
  kind_->setObjectName(QStringLiteral("kind"));
  kind_->addItem(tr("Modbus (registers and coils)"), int(RigProfile::Kind::Modbus));
  kind_->addItem(tr("Firmata (Arduino pins)"), int(RigProfile::Kind::Firmata));
  name_->setObjectName(QStringLiteral("name"));
  description_->setObjectName(QStringLiteral("description"));
  ts_ = numberField(QStringLiteral("ts"));
  ts_->setToolTip(tr("The sample time in seconds (> 0); 0.055 is the study's"));

  auto* tabs = new QTabWidget;
  tabs->addTab(makeSignalsPage(), tr("Signals and scaling"));
  tabs->addTab(makeValvesPage(), tr("H-bridge valves"));
  tabs->addTab(device_, tr("Device"));

  auto* general = new QFormLayout;
  general->addRow(tr("Kind"), kind_);
  general->addRow(tr("Name"), name_);
  general->addRow(tr("Description"), description_);
  auto* tsRow = new QHBoxLayout;
  tsRow->addWidget(ts_);
  tsRow->addWidget(new QLabel(tr("s")));
  tsRow->addStretch();
  general->addRow(tr("Sample time"), tsRow);

  message_->setObjectName(QStringLiteral("message"));
  message_->setWordWrap(true);
  message_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
  ok_ = buttons->button(QDialogButtonBox::Ok);
  QPushButton* load = buttons->addButton(tr("Load..."), QDialogButtonBox::ActionRole);
  QPushButton* save = buttons->addButton(tr("Save as..."), QDialogButtonBox::ActionRole);
  load->setObjectName(QStringLiteral("load"));
  save->setObjectName(QStringLiteral("saveAs"));
  save->setToolTip(tr("Write the profile to a JSON file (a built-in profile is saved as a copy)"));
  connect(load, &QPushButton::clicked, this, &RigProfileDialog::loadInteractively);
  connect(save, &QPushButton::clicked, this, &RigProfileDialog::saveInteractively);
  connect(buttons, &QDialogButtonBox::accepted, this, &RigProfileDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &RigProfileDialog::reject);
  auto* bottom = new QHBoxLayout;
  bottom->addWidget(message_, 1);
  bottom->addWidget(buttons);

  auto* layout = new QVBoxLayout(this);
  layout->addLayout(general);
  layout->addWidget(tabs, 1);
  layout->addLayout(bottom);

  connect(kind_, &QComboBox::currentIndexChanged, device_, &RigDeviceEditor::setCurrentIndex);
  for (QLineEdit* e : findChildren<QLineEdit*>())
    connect(e, &QLineEdit::textChanged, this, &RigProfileDialog::revalidate);
  for (QSpinBox* s : findChildren<QSpinBox*>())
    connect(s, &QSpinBox::valueChanged, this, &RigProfileDialog::revalidate);
  for (QCheckBox* c : findChildren<QCheckBox*>())
    connect(c, &QCheckBox::toggled, this, &RigProfileDialog::revalidate);
  for (QComboBox* c : findChildren<QComboBox*>())
    connect(c, &QComboBox::currentIndexChanged, this, &RigProfileDialog::revalidate);
  connect(inUnit_, &QLineEdit::textChanged, inScaling_, &RigScalingEditor::setUnit);
  connect(outUnit_, &QLineEdit::textChanged, outScaling_, &RigScalingEditor::setUnit);

  Result<RigProfile> start = builtinRigProfile("virtual-modbus");
  setProfile(start ? *start : RigProfile{});
}

RigNumberEdit* RigProfileDialog::numberField(const QString& name) {
  auto* f = new RigNumberEdit;
  f->setObjectName(name);
  return f;
}

QWidget* RigProfileDialog::makeSignalsPage() {
  auto* page = new QWidget;
  auto* grid = new QGridLayout(page);
  inName_ = new QLineEdit, inUnit_ = new QLineEdit, outName_ = new QLineEdit;
  outUnit_ = new QLineEdit;
  inMin_ = numberField(QStringLiteral("input.min"));
  inMax_ = numberField(QStringLiteral("input.max"));
  safe_ = numberField(QStringLiteral("input.safe"));
  outMin_ = numberField(QStringLiteral("output.min"));
  outMax_ = numberField(QStringLiteral("output.max"));
  inName_->setObjectName(QStringLiteral("input.name"));
  inUnit_->setObjectName(QStringLiteral("input.unit"));
  outName_->setObjectName(QStringLiteral("output.name"));
  outUnit_->setObjectName(QStringLiteral("output.unit"));
  safe_->setToolTip(tr("Written when the rig is made safe (stop, error, lost device)"));
  const QStringList heads = {tr("name"), tr("unit"), tr("min"), tr("max"), tr("safe")};
  for (int c = 0; c < heads.size(); ++c)
    grid->addWidget(new QLabel(heads[c]), 0, c + 1);
  grid->addWidget(new QLabel(tr("Command (input)")), 1, 0);
  grid->addWidget(inName_, 1, 1);
  grid->addWidget(inUnit_, 1, 2);
  grid->addWidget(inMin_, 1, 3);
  grid->addWidget(inMax_, 1, 4);
  grid->addWidget(safe_, 1, 5);
  grid->addWidget(new QLabel(tr("Speed (output)")), 2, 0);
  grid->addWidget(outName_, 2, 1);
  grid->addWidget(outUnit_, 2, 2);
  grid->addWidget(outMin_, 2, 3);
  grid->addWidget(outMax_, 2, 4);

  inScaling_ = new RigScalingEditor(QStringLiteral("scaling.input"), tr("PWM or register"));
  outScaling_ = new RigScalingEditor(QStringLiteral("scaling.output"), tr("A/D or register"));
  grid->addWidget(new QLabel(tr("<b>Command scaling</b>: |u| to the pressure control valve")), 3, 0,
                  1, 6);
  grid->addWidget(inScaling_, 4, 0, 1, 6);
  grid->addWidget(new QLabel(tr("<b>Speed scaling</b>: the F2V reading to the speed")), 5, 0, 1, 6);
  grid->addWidget(outScaling_, 6, 0, 1, 6);
  limitsPreview_->setObjectName(QStringLiteral("limitsPreview"));
  limitsPreview_->setWordWrap(true);
  grid->addWidget(limitsPreview_, 7, 0, 1, 6);
  grid->setRowStretch(8, 1);
  return page;
}

QWidget* RigProfileDialog::makeValvesPage() {
  auto* page = new QWidget;
  auto* grid = new QGridLayout(page);
  const QString rows[3] = {tr("forward (u > 0)"), tr("reverse (u < 0)"), tr("stop (u = 0)")};
  const char* keys[3] = {"forward", "reverse", "stop"};
  for (int v = 0; v < 4; ++v)
    grid->addWidget(new QLabel(QStringLiteral("V%1").arg(v + 1)), 0, v + 1, Qt::AlignCenter);
  for (int r = 0; r < 3; ++r) {
    grid->addWidget(new QLabel(rows[r]), r + 1, 0);
    for (int v = 0; v < 4; ++v) {
      auto* c = new QCheckBox;
      c->setObjectName(QStringLiteral("bridge.%1%2").arg(keys[r]).arg(v));
      c->setToolTip(tr("Checked: V%1 energised").arg(v + 1));
      bridge_[std::size_t(r)][std::size_t(v)] = c;
      grid->addWidget(c, r + 1, v + 1, Qt::AlignCenter);
    }
  }
  bridgePreview_->setObjectName(QStringLiteral("bridgePreview"));
  bridgePreview_->setWordWrap(true);
  grid->addWidget(bridgePreview_, 4, 0, 1, 6);
  grid->setRowStretch(5, 1);
  grid->setColumnStretch(5, 1);
  return page;
}

void RigProfileDialog::setProfile(const RigProfile& p, const QString& source) {
  loading_ = true;
  kind_->setCurrentIndex(p.kind == RigProfile::Kind::Firmata ? 1 : 0);
  name_->setText(QString::fromStdString(p.name));
  description_->setText(QString::fromStdString(p.description));
  description_->setCursorPosition(0);
  ts_->setValue(p.ts);
  inName_->setText(QString::fromStdString(p.input.name));
  inUnit_->setText(QString::fromStdString(p.input.unit));
  inMin_->setValue(p.input.min);
  inMax_->setValue(p.input.max);
  safe_->setValue(p.safeInput);
  outName_->setText(QString::fromStdString(p.output.name));
  outUnit_->setText(QString::fromStdString(p.output.unit));
  outMin_->setValue(p.output.min);
  outMax_->setValue(p.output.max);
  inScaling_->setScaling(p.inputScaling);
  outScaling_->setScaling(p.outputScaling);
  const std::array<int, 4>* patterns[3] = {&p.bridge.forward, &p.bridge.reverse, &p.bridge.stop};
  for (std::size_t r = 0; r < 3; ++r)
    for (std::size_t v = 0; v < 4; ++v)
      bridge_[r][v]->setChecked((*patterns[r])[v] != 0);
  device_->setMaps(p);
  source_ = source;
  loading_ = false;
  revalidate();
}

RigProfile RigProfileDialog::profile() const {
  RigProfile p;
  p.kind = kKinds[std::clamp(kind_->currentIndex(), 0, 1)];
  p.name = name_->text().toStdString();
  p.description = description_->text().toStdString();
  p.ts = ts_->value();
  p.input = {inName_->text().toStdString(), inUnit_->text().toStdString(), inMin_->value(),
             inMax_->value()};
  p.safeInput = safe_->value();
  p.output = {outName_->text().toStdString(), outUnit_->text().toStdString(), outMin_->value(),
              outMax_->value()};
  p.inputScaling = inScaling_->scaling();
  p.outputScaling = outScaling_->scaling();
  std::array<int, 4>* patterns[3] = {&p.bridge.forward, &p.bridge.reverse, &p.bridge.stop};
  for (std::size_t r = 0; r < 3; ++r)
    for (std::size_t v = 0; v < 4; ++v)
      (*patterns[r])[v] = bridge_[r][v]->isChecked() ? 1 : 0;
  device_->apply(p);
  return p;
}

QString RigProfileDialog::message() const {
  return QString::fromStdString(profile().validate());
}

void RigProfileDialog::revalidate() {
  if (loading_) return;
  const RigProfile p = profile();
  const QString e = QString::fromStdString(p.validate());
  message_->setText(
      e.isEmpty()
          ? QString()
          : QStringLiteral("<span style=\"color:#b00020\">%1</span>").arg(e.toHtmlEscaped()));
  message_->setToolTip(e);
  ok_->setEnabled(e.isEmpty());
  updatePreviews(p);
}

void RigProfileDialog::updatePreviews(const RigProfile& p) {
  const QString in = QString::fromStdString(p.input.unit);
  const QString out = QString::fromStdString(p.output.unit);
  QString limits;
  if (p.inputScaling.validate().empty() && p.outputScaling.validate().empty()) {
    // What the limits come to on the device: the largest |u| the limit stage lets through.
    const double uMax = std::max(std::abs(p.input.min), std::abs(p.input.max));
    const double raw = p.inputScaling.unitsToRaw(uMax);
    limits = tr("|u| up to %1 %2 -> %3 V -> raw %4")
                 .arg(plainNumber(uMax), in, plainNumber(p.inputScaling.unitsToVolts(uMax)),
                      plainNumber(raw));
    if (p.kind == RigProfile::Kind::Firmata && raw > p.firmata.pwmMax)
      limits += tr(" (beyond pwm_max %1: clamped)").arg(p.firmata.pwmMax);
    limits += tr("; speed %1..%2 %3 reads raw %4..%5")
                  .arg(plainNumber(p.output.min), plainNumber(p.output.max), out,
                       plainNumber(p.outputScaling.unitsToRaw(p.output.min)),
                       plainNumber(p.outputScaling.unitsToRaw(p.output.max)));
  }
  limitsPreview_->setText(limits);
  bridgePreview_->setText(tr("u > 0 energises %1; u < 0 energises %2; u = 0 and the safe value "
                             "(%3 %4) energise %5")
                              .arg(energised(p.bridge.forward), energised(p.bridge.reverse),
                                   plainNumber(p.safeInput), in, energised(p.bridge.stop)));
}

Status RigProfileDialog::load(const QString& path) {
  Result<RigProfile> p = readRigProfile(path);
  if (!p) return p.error();
  setProfile(*p, path);
  return {};
}

Status RigProfileDialog::saveAs(const QString& path) {
  if (path.startsWith(QLatin1Char(':')))
    return Error{tr("%1 is a built-in profile: save a copy to a file").arg(path).toStdString()};
  const RigProfile p = profile();
  if (std::string e = p.validate(); !e.empty()) return Error{e};
  if (Status st = writeRigProfile(path, p); !st) return st;
  source_ = path;
  return {};
}

void RigProfileDialog::accept() {
  if (!message().isEmpty()) return;
  QDialog::accept();
}

void RigProfileDialog::loadInteractively() {
  const QString path = QFileDialog::getOpenFileName(this, tr("Load rig profile"), source_,
                                                    tr("Rig profiles (*.json)"));
  if (path.isEmpty()) return;
  if (Status st = load(path); !st) message_->setText(QString::fromStdString(st.message()));
}

void RigProfileDialog::saveInteractively() {
  const QString suggested = source_.isEmpty()
                                ? QString::fromStdString(profile().name) + QStringLiteral(".json")
                                : source_;
  const QString path = QFileDialog::getSaveFileName(this, tr("Save rig profile"), suggested,
                                                    tr("Rig profiles (*.json)"));
  if (path.isEmpty()) return;
  if (Status st = saveAs(path); !st) message_->setText(QString::fromStdString(st.message()));
}

}  // namespace airmotor
