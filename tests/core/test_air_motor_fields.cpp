// The parameter table that preset files and the GUI editor use
// (core/engine/plant/air_motor_fields.h).
#include <QtTest>
#include <set>

#include "plant/air_motor_fields.h"

using namespace airmotor;

class TestAirMotorFields : public QObject {
  Q_OBJECT

 private slots:
  void keysAreUniqueAndDocumented() {
    AirMotorParameters p;
    std::set<std::string> keys;
    for (const ParameterField& f : parameterFields(p)) {
      QVERIFY2(keys.insert(f.key).second, f.key.c_str());
      QVERIFY2(!f.description.empty(), f.key.c_str());
    }
    // dac 2, supply 5, pcv 7, bridge 2 x 3, motor 7, friction 6, sensor 6, integration 1
    QCOMPARE(int(keys.size()), 40);
  }

  // Each field points at the member its key names: breaking the value through the field makes
  // validate() -- written independently, by member -- complain about exactly that key.
  void everyFieldReachesTheMemberItNames() {
    AirMotorParameters reference;
    for (std::size_t i = 0; i < parameterFields(reference).size(); ++i) {
      AirMotorParameters p;
      const ParameterField f = parameterFields(p)[i];
      if (f.key == "friction.quadratic" || f.key == "motor.loadTorque" ||
          f.key == "supply.fluctuation" || f.key == "sensor.noiseVolts" || f.key == "pcv.minDrop" ||
          f.key == "pcv.supplySensitivity" || f.key == "motor.leakage" ||
          f.key == "pcv.hysteresisVolts" || f.key == "pcv.deadbandVolts") {
        f.set(-1.0);  // zero is allowed for these; negative is not
      } else if (f.key == "friction.staticTorque") {
        f.set(0.5 * p.friction.coulombTorque);  // below Coulomb friction
      } else {
        f.set(f.isInteger() ? -5.0 : std::nan(""));
      }
      const Status s = p.validate();
      QVERIFY2(!s.ok(), f.key.c_str());
      QVERIFY2(s.message().find(f.key) != std::string::npos,
               qPrintable(QString::fromStdString(f.key + ": " + s.message())));
    }
  }

  void getAndSetRoundTrip() {
    AirMotorParameters p;
    for (const ParameterField& f : parameterFields(p)) {
      const double v = f.get();
      f.set(v);
      QCOMPARE(f.get(), v);
    }
    ParameterField bits = parameterFields(p).front();
    QVERIFY(bits.isInteger());
    bits.set(9.6);
    QCOMPARE(p.dac.bits, 10);
  }
};

QTEST_APPLESS_MAIN(TestAirMotorFields)
#include "test_air_motor_fields.moc"
