#include "plant/pneumatics.h"

#include <algorithm>
#include <cmath>

namespace airmotor {

namespace {

// The subsonic ISO 6358 branch, without the laminar linearisation.
double subsonic(double ratio, double b) {
  const double x = (ratio - b) / (1.0 - b);
  return std::sqrt(std::max(0.0, 1.0 - x * x));
}

}  // namespace

double isoFlowFunction(double ratio, const IsoValve& valve) {
  const double b = valve.criticalRatio;
  if (ratio <= b) return 1.0;
  if (ratio >= 1.0) return 0.0;
  const double rl = valve.laminarRatio;
  if (ratio <= rl) return subsonic(ratio, b);
  // Laminar region: the straight line from (rl, phi(rl)) to (1, 0) (eq. 7 of docs/plant-model.md).
  return subsonic(rl, b) * (1.0 - ratio) / (1.0 - rl);
}

double isoMassFlow(const IsoValve& valve, double p1, double p2, double upstreamTemperature) {
  if (valve.sonicConductance <= 0.0 || p1 == p2) return 0.0;
  const double up = std::max(p1, p2);
  const double down = std::min(p1, p2);
  if (up <= 0.0) return 0.0;
  const double m = valve.sonicConductance * kReferenceDensity * up *
                   std::sqrt(kReferenceTemperature / upstreamTemperature) *
                   isoFlowFunction(down / up, valve);
  return p1 > p2 ? m : -m;
}

double playOperator(double input, double previousOutput, double width) {
  const double half = 0.5 * width;
  return std::clamp(previousOutput, input - half, input + half);
}

double pcvSetpoint(const PcvParameters& pcv, double commandVolts, double supplyPressure,
                   double nominalSupplyPressure, double atmosphericPressure) {
  const double span = pcv.maxCommandVolts - pcv.deadbandVolts;
  const double active = std::clamp(commandVolts - pcv.deadbandVolts, 0.0, span);
  double gauge = pcv.maxGaugePressure * active / span;
  // The droop only acts on a valve that regulates at all (no output, no supply effect).
  if (gauge > 0.0) gauge += pcv.supplySensitivity * (supplyPressure - nominalSupplyPressure);
  const double ceiling = std::max(atmosphericPressure, supplyPressure - pcv.minDrop);
  return std::clamp(atmosphericPressure + gauge, atmosphericPressure, ceiling);
}

const char* bridgeStateName(BridgeState state) {
  switch (state) {
    case BridgeState::Forward:
      return "forward";
    case BridgeState::Reverse:
      return "reverse";
    case BridgeState::Brake:
      return "brake";
    case BridgeState::Coast:
      return "coast";
  }
  return "coast";
}

PortFlows bridgeFlows(BridgeState state, const IsoValve& supply, const IsoValve& exhaust,
                      double pcvPressure, double pressureA, double pressureB,
                      double atmosphericPressure, double temperature) {
  PortFlows f;
  switch (state) {
    case BridgeState::Forward:
      f.intoA = isoMassFlow(supply, pcvPressure, pressureA, temperature);
      f.intoB = -isoMassFlow(exhaust, pressureB, atmosphericPressure, temperature);
      break;
    case BridgeState::Reverse:
      f.intoA = -isoMassFlow(exhaust, pressureA, atmosphericPressure, temperature);
      f.intoB = isoMassFlow(supply, pcvPressure, pressureB, temperature);
      break;
    case BridgeState::Brake:
      break;
    case BridgeState::Coast:
      f.intoA = -isoMassFlow(exhaust, pressureA, atmosphericPressure, temperature);
      f.intoB = -isoMassFlow(exhaust, pressureB, atmosphericPressure, temperature);
      break;
  }
  return f;
}

}  // namespace airmotor
