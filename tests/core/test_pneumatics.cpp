// Tests of the pneumatic building blocks against ISO 6358's formula at hand-computed points and
// its defining properties (choked below b, continuous at b, zero at equal pressures, symmetric),
// the play operator, the PCV's static map and the H-bridge's port connections.

#include <QTest>
#include <cmath>

#include "plant/pneumatics.h"

using airmotor::bridgeFlows;
using airmotor::BridgeState;
using airmotor::isoFlowFunction;
using airmotor::isoMassFlow;
using airmotor::IsoValve;
using airmotor::PcvParameters;
using airmotor::pcvSetpoint;
using airmotor::playOperator;

namespace {

constexpr double kT0 = 293.15;
constexpr double kRho0 = 1.185;

IsoValve valve(double c = 1e-8, double b = 0.3) {
  return IsoValve{c, b, 0.995};
}

bool close(double a, double b, double rel) {
  return std::abs(a - b) <= rel * std::max(std::abs(a), std::abs(b));
}

}  // namespace

class TestPneumatics : public QObject {
  Q_OBJECT

 private slots:
  void chokedBelowCriticalRatio_data();
  void chokedBelowCriticalRatio();
  void continuousAtCriticalRatio();
  void zeroAndLinearAtEqualPressures();
  void handComputedFlows_data();
  void handComputedFlows();
  void symmetricInDirection();
  void decreasesWithDownstreamPressure();
  void closedValveHasNoFlow();
  void playOperatorHoldsInsideTheBand();
  void pcvSetpointMap();
  void bridgeConnectsPorts();
};

void TestPneumatics::chokedBelowCriticalRatio_data() {
  QTest::addColumn<double>("b");
  QTest::addColumn<double>("ratio");
  QTest::newRow("b=0.3 r=0") << 0.3 << 0.0;
  QTest::newRow("b=0.3 r=0.15") << 0.3 << 0.15;
  QTest::newRow("b=0.3 r=b") << 0.3 << 0.3;
  QTest::newRow("b=0.528 r=0.5") << 0.528 << 0.5;
  QTest::newRow("b=0.2 r=0.2") << 0.2 << 0.2;
}

void TestPneumatics::chokedBelowCriticalRatio() {
  QFETCH(double, b);
  QFETCH(double, ratio);
  const IsoValve v = valve(2e-8, b);
  QCOMPARE(isoFlowFunction(ratio, v), 1.0);
  // Choked: the flow depends on the upstream pressure only, m = C rho0 p1.
  const double p1 = 7e5;
  QVERIFY(close(isoMassFlow(v, p1, ratio * p1, kT0), 2e-8 * kRho0 * p1, 1e-14));
}

void TestPneumatics::continuousAtCriticalRatio() {
  for (double b : {0.2, 0.3, 0.45}) {
    const IsoValve v = valve(1e-8, b);
    // Just above b, phi = sqrt(1 - x^2) with x = eps / (1 - b): the gap to the choked value 1
    // is below x^2 and vanishes with eps.
    for (double eps : {1e-2, 1e-4, 1e-6}) {
      const double x = eps / (1.0 - b);
      const double gap = 1.0 - isoFlowFunction(b + eps, v);
      QVERIFY(gap >= 0.0);
      QVERIFY(gap <= x * x);
    }
    const double p1 = 5e5;
    QVERIFY(
        close(isoMassFlow(v, p1, (b + 1e-9) * p1, kT0), isoMassFlow(v, p1, b * p1, kT0), 1e-12));
  }
}

void TestPneumatics::zeroAndLinearAtEqualPressures() {
  const IsoValve v = valve();
  QCOMPARE(isoMassFlow(v, 3e5, 3e5, kT0), 0.0);
  QCOMPARE(isoFlowFunction(1.0, v), 0.0);
  // Laminar region r > 0.995: phi is the straight line to (1, 0) from phi(0.995), so it has a
  // finite slope at r = 1 instead of the ISO curve's infinite one.
  const double x = (0.995 - 0.3) / 0.7;
  const double phiL = std::sqrt(1.0 - x * x);
  for (double d : {1e-3, 1e-4, 1e-6}) {
    // 1 - (1 - d) loses about eps/d of relative precision.
    QVERIFY(close(isoFlowFunction(1.0 - d, v), phiL * d / 0.005, 1e-8));
  }
  // Continuous where the two branches meet.
  QVERIFY(close(isoFlowFunction(0.995 - 1e-12, v), isoFlowFunction(0.995 + 1e-12, v), 1e-9));
}

void TestPneumatics::handComputedFlows_data() {
  QTest::addColumn<double>("c");
  QTest::addColumn<double>("b");
  QTest::addColumn<double>("p1");
  QTest::addColumn<double>("p2");
  QTest::addColumn<double>("t1");
  QTest::addColumn<double>("expected");
  // m = C rho0 p1 sqrt(T0/T1) phi(p2/p1); phi = 1 (choked) or sqrt(1 - ((r - b)/(1 - b))^2).
  QTest::newRow("choked 6 -> 1 bar") << 1e-8 << 0.3 << 6e5 << 1e5 << kT0 << 1e-8 * kRho0 * 6e5;
  const double phi08 = std::sqrt(1.0 - (0.5 / 0.7) * (0.5 / 0.7));  // r = 0.8, b = 0.3
  QTest::newRow("subsonic 5 -> 4 bar")
      << 1e-8 << 0.3 << 5e5 << 4e5 << kT0 << 1e-8 * kRho0 * 5e5 * phi08;
  QTest::newRow("subsonic, cold upstream") << 1e-8 << 0.3 << 5e5 << 4e5 << 273.15
                                           << 1e-8 * kRho0 * 5e5 * std::sqrt(kT0 / 273.15) * phi08;
  const double x = (2.5 / 3.0 - 0.45) / 0.55;  // r = 0.8333, b = 0.45
  QTest::newRow("subsonic b=0.45")
      << 3e-8 << 0.45 << 3e5 << 2.5e5 << kT0 << 3e-8 * kRho0 * 3e5 * std::sqrt(1.0 - x * x);
  QTest::newRow("reverse direction")
      << 1e-8 << 0.3 << 4e5 << 5e5 << kT0 << -1e-8 * kRho0 * 5e5 * phi08;
}

void TestPneumatics::handComputedFlows() {
  QFETCH(double, c);
  QFETCH(double, b);
  QFETCH(double, p1);
  QFETCH(double, p2);
  QFETCH(double, t1);
  QFETCH(double, expected);
  const double m = isoMassFlow(valve(c, b), p1, p2, t1);
  QVERIFY2(close(m, expected, 1e-12), qPrintable(QString("%1 vs %2").arg(m).arg(expected)));
}

void TestPneumatics::symmetricInDirection() {
  const IsoValve v = valve(3e-8, 0.35);
  for (double p1 : {1.2e5, 3e5, 7e5})
    for (double p2 : {1.01325e5, 2.9e5, 6.99e5})
      QCOMPARE(isoMassFlow(v, p1, p2, kT0), -isoMassFlow(v, p2, p1, kT0));
}

void TestPneumatics::decreasesWithDownstreamPressure() {
  const IsoValve v = valve();
  const double p1 = 6e5;
  double previous = isoMassFlow(v, p1, 0.0, kT0);
  for (double p2 = 0.31 * p1; p2 <= p1; p2 += 0.01 * p1) {
    const double m = isoMassFlow(v, p1, p2, kT0);
    QVERIFY(m <= previous);
    QVERIFY(m >= 0.0);
    previous = m;
  }
}

void TestPneumatics::closedValveHasNoFlow() {
  QCOMPARE(isoMassFlow(valve(0.0), 7e5, 1e5, kT0), 0.0);
}

void TestPneumatics::playOperatorHoldsInsideTheBand() {
  // Width 1: the output moves only when the input is more than 0.5 away from it.
  double y = 0.0;
  y = playOperator(0.4, y, 1.0);
  QCOMPARE(y, 0.0);
  y = playOperator(2.0, y, 1.0);
  QCOMPARE(y, 1.5);
  y = playOperator(1.2, y, 1.0);
  QCOMPARE(y, 1.5);
  y = playOperator(0.5, y, 1.0);
  QCOMPARE(y, 1.0);
  QCOMPARE(playOperator(3.0, 1.0, 0.0), 3.0);  // zero width: no hysteresis
}

void TestPneumatics::pcvSetpointMap() {
  PcvParameters pcv;
  pcv.maxCommandVolts = 10.0;
  pcv.deadbandVolts = 2.0;
  pcv.maxGaugePressure = 6e5;
  pcv.supplySensitivity = 0.0;
  pcv.minDrop = 0.2e5;
  const double atm = 1e5;
  const double supply = 8e5;
  QCOMPARE(pcvSetpoint(pcv, 0.0, supply, supply, atm), atm);
  QCOMPARE(pcvSetpoint(pcv, 1.99, supply, supply, atm), atm);
  QVERIFY(close(pcvSetpoint(pcv, 6.0, supply, supply, atm), atm + 3e5, 1e-14));
  QVERIFY(close(pcvSetpoint(pcv, 10.0, supply, supply, atm), atm + 6e5, 1e-14));
  QVERIFY(close(pcvSetpoint(pcv, 15.0, supply, supply, atm), atm + 6e5, 1e-14));
  // A supply below the setpoint caps the output at supply - minDrop.
  QVERIFY(close(pcvSetpoint(pcv, 10.0, 5e5, supply, atm), 4.8e5, 1e-14));
  // Droop: the output follows supply deviations by the sensitivity.
  pcv.supplySensitivity = 0.05;
  QVERIFY(close(pcvSetpoint(pcv, 6.0, supply + 1e5, supply, atm), atm + 3e5 + 0.05e5, 1e-14));
  QCOMPARE(pcvSetpoint(pcv, 1.0, supply + 1e5, supply, atm), atm);
}

void TestPneumatics::bridgeConnectsPorts() {
  const IsoValve in = valve(4e-8);
  const IsoValve out = valve(3e-8);
  const double atm = 1.01325e5;
  const double pcv = 4e5, pa = 2e5, pb = 3e5;
  auto f = bridgeFlows(BridgeState::Forward, in, out, pcv, pa, pb, atm, kT0);
  QCOMPARE(f.intoA, isoMassFlow(in, pcv, pa, kT0));
  QCOMPARE(f.intoB, -isoMassFlow(out, pb, atm, kT0));
  // Reverse is forward with the ports swapped.
  auto r = bridgeFlows(BridgeState::Reverse, in, out, pcv, pb, pa, atm, kT0);
  QCOMPARE(r.intoA, f.intoB);
  QCOMPARE(r.intoB, f.intoA);
  auto brake = bridgeFlows(BridgeState::Brake, in, out, pcv, pa, pb, atm, kT0);
  QCOMPARE(brake.intoA, 0.0);
  QCOMPARE(brake.intoB, 0.0);
  auto coast = bridgeFlows(BridgeState::Coast, in, out, pcv, pa, pb, atm, kT0);
  QCOMPARE(coast.intoA, -isoMassFlow(out, pa, atm, kT0));
  QCOMPARE(coast.intoB, -isoMassFlow(out, pb, atm, kT0));
  // A chamber above the PCV output vents back through the relieving PCV.
  auto back = bridgeFlows(BridgeState::Forward, in, out, 2e5, 3e5, atm, atm, kT0);
  QVERIFY(back.intoA < 0.0);
  QCOMPARE(back.intoB, 0.0);
}

QTEST_APPLESS_MAIN(TestPneumatics)
#include "test_pneumatics.moc"
