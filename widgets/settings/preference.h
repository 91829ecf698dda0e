#pragma once

#include <QSettings>
#include <QString>
#include <QVariant>

namespace airmotor {

/// A typed setting declared where it is used: `Preference<QByteArray>
/// geometry{"MainWindow/geometry"};` Stored in the user's QSettings (organisation
/// "AirMotorWorkbench", application "workbench"). GUI state only: project contents belong in the
/// project file.
template <class T>
class Preference {
 public:
  explicit Preference(QString key, T defaultValue = T())
      : key_(std::move(key)), default_(defaultValue) {}

  T get() const {
    const QVariant v = QSettings().value(key_);
    return v.isValid() && v.canConvert<T>() ? v.value<T>() : default_;
  }
  void set(const T& value) const { QSettings().setValue(key_, QVariant::fromValue(value)); }
  const QString& key() const { return key_; }

 private:
  QString key_;
  T default_;
};

}  // namespace airmotor
