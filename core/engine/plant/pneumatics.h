#pragma once

// Pneumatic building blocks of the simulated rig (docs/plant-model.md, sections 1-3): valve mass
// flow per ISO 6358, the pressure control valve's command path (dead band, play-operator
// hysteresis, first-order pressure response) and the four-valve H-bridge. Pressures are absolute
// in Pa, temperatures in K, mass flows in kg/s.

namespace airmotor {

/// Standard atmosphere, Pa.
inline constexpr double kStandardAtmosphere = 101325.0;
/// Specific gas constant of dry air, J/(kg K).
inline constexpr double kAirGasConstant = 287.05;
/// ISO 8778 standard reference atmosphere (ANR) used by ISO 6358: 20 degC, 100 kPa, 1.185 kg/m^3.
inline constexpr double kReferenceTemperature = 293.15;
inline constexpr double kReferenceDensity = 1.185;

/// Flow rating of a pneumatic component per ISO 6358.
struct IsoValve {
  /// Sonic conductance C, m^3/(s Pa) (1 dm^3/(s bar) = 1e-8 m^3/(s Pa)). 0 = closed.
  double sonicConductance = 0.0;
  /// Critical pressure ratio b (0 <= b < 1).
  double criticalRatio = 0.3;
  /// Above this downstream/upstream ratio the flow is linearised to zero at ratio 1 (laminar
  /// region), which removes the infinite slope of the ISO curve at equal pressures; b < r < 1.
  double laminarRatio = 0.995;
};

/// ISO 6358 flow function phi(r) of the pressure ratio r = p2/p1 in [0, 1]: 1 when choked
/// (r <= b), the elliptic subsonic branch sqrt(1 - ((r - b)/(1 - b))^2) up to laminarRatio, then
/// linear to 0 at r = 1. Continuous in r.
double isoFlowFunction(double ratio, const IsoValve& valve);

/// Mass flow from port 1 to port 2 (negative when p2 > p1), kg/s:
/// m = C rho0 p_up sqrt(T0 / T_up) phi(p_down / p_up), the upstream port being the one at the
/// higher pressure; symmetric in direction. `upstreamTemperature` in K.
double isoMassFlow(const IsoValve& valve, double p1, double p2, double upstreamTemperature);

/// Play (backlash) operator of width `width`: the output follows the input only once the input
/// has moved more than width/2 away from it, otherwise it holds. This is the PCV's hysteresis.
double playOperator(double input, double previousOutput, double width);

/// The pressure control valve (proportional pressure regulator) driven by the D/A.
struct PcvParameters {
  double maxCommandVolts = 10.0;    ///< command for full output pressure, V
  double deadbandVolts = 2.0;       ///< no output below this command, V
  double hysteresisVolts = 0.1;     ///< play-operator width on the command, V
  double maxGaugePressure = 6.0e5;  ///< output at maxCommandVolts, Pa above atmosphere
  double timeConstant = 0.12;       ///< first-order pressure response, s
  /// Regulator droop: change of the regulated pressure per change of supply pressure (the
  /// "supply pressure effect" of a regulator), dimensionless.
  double supplySensitivity = 0.02;
  /// Pressure drop the PCV needs to regulate: its output never exceeds supply - minDrop, Pa.
  double minDrop = 0.2e5;
};

/// Absolute pressure setpoint of the PCV for a command (after the play operator) in volts,
/// the current supply pressure and its nominal value; between atmosphere and supply - minDrop.
double pcvSetpoint(const PcvParameters& pcv, double commandVolts, double supplyPressure,
                   double nominalSupplyPressure, double atmosphericPressure);

/// The pneumatic H-bridge: which motor port sees the PCV output and which the exhaust.
enum class BridgeState {
  Forward,  ///< PCV -> port A, port B -> exhaust
  Reverse,  ///< PCV -> port B, port A -> exhaust
  Brake,    ///< both motor ports closed
  Coast     ///< both motor ports to exhaust
};

const char* bridgeStateName(BridgeState state);

/// Net mass flows into the motor's chambers A and B through the bridge, kg/s.
struct PortFlows {
  double intoA = 0.0;
  double intoB = 0.0;
};

/// The bridge's flow paths: `supply` from the PCV output to a motor port (PCV plus bridge
/// valve in series), `exhaust` from a motor port to atmosphere (bridge valve plus silencer).
/// Air returning from a chamber to the PCV (p > p_pcv) vents through the relieving PCV.
PortFlows bridgeFlows(BridgeState state, const IsoValve& supply, const IsoValve& exhaust,
                      double pcvPressure, double pressureA, double pressureB,
                      double atmosphericPressure, double temperature);

}  // namespace airmotor
