#pragma once
// A form label whose mnemonic focuses the widget it names (QLabel::setBuddy), for the docks'
// grid layouts.

#include <QLabel>
#include <QString>
#include <QWidget>

namespace airmotor {

inline QLabel* buddyLabel(const QString& text, QWidget* buddy) {
  auto* label = new QLabel(text);
  label->setBuddy(buddy);
  return label;
}

}  // namespace airmotor
