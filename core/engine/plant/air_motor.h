#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "common/random.h"
#include "common/result.h"
#include "plant/friction.h"
#include "plant/plant.h"
#include "plant/pneumatics.h"

namespace airmotor {

/// Every physical parameter of the simulated rig: D/A, supply, pressure control valve, H-bridge,
/// vane motor, friction, encoder/F2V/A/D chain and integration. The in-class defaults are the
/// calibrated default rig (docs/plant-model.md, sections 8 and 10); SI units, absolute pressures.
struct AirMotorParameters {
  struct Dac {
    int bits = 12;                 ///< signed counts -2^(bits-1) .. 2^(bits-1)-1
    double fullScaleVolts = 10.0;  ///< |volts| at 2^(bits-1) counts
  };
  struct Supply {
    double pressure = 8.0e5;  ///< nominal supply, absolute (7 bar gauge)
    double atmosphericPressure = kStandardAtmosphere;
    double temperature = 293.15;   ///< supply and chamber temperature, K
    double fluctuation = 0.1e5;    ///< standard deviation of the supply pressure, Pa
    double fluctuationTime = 3.0;  ///< correlation time of the fluctuation, s
  };
  struct Bridge {
    /// PCV plus bridge valve, PCV output -> motor port.
    IsoValve supply{8.0e-8, 0.3, 0.995};
    /// Bridge valve plus silencer, motor port -> atmosphere.
    IsoValve exhaust{4.8e-8, 0.3, 0.995};
  };
  struct Motor {
    double displacement = 3.5e-4;   ///< swept volume per output-shaft revolution, m^3
    double chamberVolume = 1.2e-4;  ///< each lumped chamber incl. port and line volume, m^3
    double polytropicIndex = 1.2;
    double leakage = 4.0e-9;  ///< laminar A <-> B leakage, kg/(s Pa)
    double mechanicalEfficiency = 0.9;
    double inertia = 0.03;    ///< rotor, gearbox and load referred to the shaft, kg m^2
    double loadTorque = 0.0;  ///< external load opposing rotation (brake-like), N m
  };
  struct Sensor {
    double pulsesPerRevolution = 100.0;  ///< shaft encoder
    double fullScaleFrequency = 1250.0;  ///< encoder frequency giving fullScaleVolts, Hz
    double fullScaleVolts = 5.0;         ///< F2V output range 0..fullScaleVolts, V
    double timeConstant = 0.05;          ///< F2V output filter, s
    int adcBits = 12;                    ///< unipolar A/D over 0..fullScaleVolts
    double noiseVolts = 0.005;           ///< white noise on the F2V output (std), V
  };
  struct Integration {
    double maxStep = 1.0e-3;  ///< largest internal step, s; the step is ts / ceil(ts / maxStep)
  };

  Dac dac;
  Supply supply;
  PcvParameters pcv;
  Bridge bridge;
  Motor motor;
  FrictionParameters friction{4.70, 4.60, 4.0, 2.0, 0.015, 0.0};
  Sensor sensor;
  Integration integration;

  /// The measured-speed range (F2V full scale), rev/min.
  double fullScaleSpeed() const;
  /// Checks every field; the message names the first bad one ("motor.displacement ...").
  Status validate() const;
};

/// A named operating region of the default rig: the motor, a sample time and suggested
/// excitation levels (DAC counts) for that region.
struct SimPreset {
  std::string name;
  std::string description;
  AirMotorParameters motor;
  double ts = 0.055;       ///< s
  double uMin = 0.0;       ///< suggested PRBS/excitation low level, counts
  double uMax = 0.0;       ///< suggested PRBS/excitation high level, counts
  double speedFrom = 0.0;  ///< the region's measured-speed range, rev/min (static map bands)
  double speedTo = 0.0;
};

/// "low" (the study's region, -850..-650 counts, ts = 0.055 s), "medium", "high"; nullopt for
/// any other name.
std::optional<SimPreset> simPreset(std::string_view name);
/// The preset names in order of speed.
std::vector<std::string> simPresetNames();

/// The simulator's full state, for tests and diagnostics.
struct AirMotorState {
  double time = 0.0;            ///< s since reset
  double speed = 0.0;           ///< true signed shaft speed, rad/s (> 0 forward)
  double speedRevPerMin = 0.0;  ///< the same in rev/min
  double pressureA = 0.0;       ///< chamber A, Pa absolute
  double pressureB = 0.0;       ///< chamber B, Pa absolute
  double pcvPressure = 0.0;     ///< PCV output, Pa absolute
  double supplyPressure = 0.0;  ///< current (fluctuating) supply, Pa absolute
  double commandVolts = 0.0;    ///< D/A output magnitude after the PCV's play operator, V
  double f2vVolts = 0.0;        ///< noise-free F2V output before clipping, V
  double motorTorque = 0.0;     ///< pressure torque on the shaft, N m
  bool stuck = true;            ///< held by static friction
  BridgeState bridge = BridgeState::Coast;
};

/// The built-in physical simulator of the rig: D/A -> PCV -> H-bridge -> vane motor -> encoder
/// -> F2V -> A/D. Input u in DAC counts (sign: bridge direction, magnitude: PCV command),
/// output the measured speed magnitude in rev/min, quantised by the A/D.
class AirMotor : public Plant {
 public:
  /// Fails, naming the field, when the parameters or ts are invalid. `label` goes into name().
  static Result<AirMotor> create(const AirMotorParameters& parameters, double ts,
                                 std::string label = "sim");
  /// The named preset's rig and sample time; fails for an unknown name.
  static Result<AirMotor> fromPreset(std::string_view preset);

  std::string name() const override;
  double ts() const override { return ts_; }
  Status setTs(double ts) override;
  SignalInfo input() const override;
  SignalInfo output() const override;
  double safeInput() const override { return 0.0; }
  void reset(std::uint64_t seed) override;
  double measure() const override { return measured_; }
  double step(double u) override;

  /// Forces the bridge into `state` regardless of the command's sign (nullopt: back to the
  /// command's sign); the PCV still follows the command's magnitude.
  void setBridgeOverride(std::optional<BridgeState> state) { override_ = state; }
  const AirMotorState& state() const { return state_; }
  const AirMotorParameters& parameters() const { return p_; }
  /// The fixed internal integration step, s.
  double internalStep() const { return h_; }
  /// The A/D resolution in rev/min: every measurement is a multiple of it.
  double speedLsb() const;

 private:
  AirMotor(const AirMotorParameters& parameters, double ts, std::string label);

  struct X {  // integrated state
    double pA, pB, w, pPcv, vF2v;
  };
  X derivative(const X& x, bool stuck) const;
  double pressureTorque(const X& x) const;
  void integrateStep();
  void sampleOutput();
  void publishState();
  double gaussian();

  AirMotorParameters p_;
  FrictionParameters friction_;  // friction plus the load torque
  std::string label_;
  double ts_ = 0.055;
  double h_ = 1e-3;
  int substeps_ = 55;
  std::optional<BridgeState> override_;

  Random random_{1};
  X x_{};
  bool stuck_ = true;
  double direction_ = 1.0;  // sign of the sliding friction in the current step
  BridgeState bridge_ = BridgeState::Coast;
  double play_ = 0.0;       // play-operator output, V
  double pcvTarget_ = 0.0;  // PCV setpoint for the current sample, Pa
  double supplyDeviation_ = 0.0;
  double time_ = 0.0;
  double measured_ = 0.0;
  AirMotorState state_;
};

}  // namespace airmotor
