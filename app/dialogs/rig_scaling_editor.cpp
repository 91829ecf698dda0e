#include "dialogs/rig_scaling_editor.h"

#include <QGridLayout>
#include <QLabel>
#include <QLocale>
#include <cmath>
#include <limits>

namespace airmotor {

RigNumberEdit::RigNumberEdit(QWidget* parent) : QLineEdit(parent) {
  setAlignment(Qt::AlignRight);
  setMaximumWidth(110);
}

double RigNumberEdit::value() const {
  const QString t = text().trimmed();
  bool ok = false;
  double v = QLocale::c().toDouble(t, &ok);
  if (!ok) v = locale().toDouble(t, &ok);
  return ok ? v : std::numeric_limits<double>::quiet_NaN();
}

void RigNumberEdit::setValue(double v) {
  // Shortest round trip: the JSON writer's digits, so that nothing is rounded on the way.
  setText(QLocale::c().toString(v, 'g', QLocale::FloatingPointShortest));
}

RigScalingEditor::RigScalingEditor(const QString& prefix, const QString& rawWhat, QWidget* parent)
    : QWidget(parent), unitLabel_(new QLabel), preview_(new QLabel) {
  auto* grid = new QGridLayout(this);
  grid->setContentsMargins(0, 0, 0, 0);
  grid->addWidget(new QLabel(tr("point 1")), 0, 1);
  grid->addWidget(new QLabel(tr("point 2")), 0, 2);
  const char* scales[3] = {"raw", "volts", "units"};
  const QString rowNames[3] = {tr("raw (%1)").arg(rawWhat), tr("volts (V)"), QString()};
  for (int row = 0; row < 3; ++row) {
    QLabel* label = row == 2 ? unitLabel_ : new QLabel(rowNames[row]);
    grid->addWidget(label, row + 1, 0);
    for (int point = 0; point < 2; ++point) {
      auto* f = new RigNumberEdit;
      f->setObjectName(QStringLiteral("%1.%2%3").arg(prefix).arg(scales[row]).arg(point));
      f->setToolTip(tr("%1.%2[%3]: the two points must differ on every scale")
                        .arg(prefix, scales[row])
                        .arg(point));
      connect(f, &QLineEdit::textChanged, this, [this] {
        updatePreview();
        emit edited();
      });
      fields_[std::size_t(row * 2 + point)] = f;
      grid->addWidget(f, row + 1, point + 1);
    }
  }
  preview_->setObjectName(prefix + QStringLiteral(".preview"));
  preview_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  grid->addWidget(preview_, 4, 0, 1, 3);
  setUnit(QString());
}

LinearScaling RigScalingEditor::scaling() const {
  LinearScaling s;
  for (int p = 0; p < 2; ++p) {
    s.raw[std::size_t(p)] = fields_[std::size_t(p)]->value();
    s.volts[std::size_t(p)] = fields_[std::size_t(2 + p)]->value();
    s.units[std::size_t(p)] = fields_[std::size_t(4 + p)]->value();
  }
  return s;
}

void RigScalingEditor::setScaling(const LinearScaling& s) {
  for (int p = 0; p < 2; ++p) {
    fields_[std::size_t(p)]->setValue(s.raw[std::size_t(p)]);
    fields_[std::size_t(2 + p)]->setValue(s.volts[std::size_t(p)]);
    fields_[std::size_t(4 + p)]->setValue(s.units[std::size_t(p)]);
  }
  updatePreview();
}

void RigScalingEditor::setUnit(const QString& unit) {
  unit_ = unit;
  unitLabel_->setText(tr("units (%1)").arg(unit.isEmpty() ? tr("none") : unit));
  updatePreview();
}

QString RigScalingEditor::previewText() const {
  return preview_->text();
}

void RigScalingEditor::updatePreview() {
  const LinearScaling s = scaling();
  if (const std::string e = s.validate(); !e.empty()) {
    preview_->setText(QString::fromStdString(e));
    return;
  }
  const auto n = [](double v) { return QLocale::c().toString(v, 'g', 6); };
  const auto range = [&n](const std::array<double, 2>& a) {
    return n(a[0]) + QStringLiteral("..") + n(a[1]);
  };
  // One raw step in engineering units: what the device can resolve.
  const double step = std::abs(s.rawToUnits(1.0) - s.rawToUnits(0.0));
  preview_->setText(tr("raw %1 -> %2 V -> %3 %4 (one raw step = %5 %4)")
                        .arg(range(s.raw), range(s.volts), range(s.units), unit_, n(step)));
}

}  // namespace airmotor
