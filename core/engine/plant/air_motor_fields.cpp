#include "plant/air_motor_fields.h"

#include <cmath>

namespace airmotor {

double ParameterField::get() const {
  return std::visit([](auto* v) { return static_cast<double>(*v); }, value);
}

void ParameterField::set(double v) const {
  if (int* const* i = std::get_if<int*>(&value)) {
    **i = static_cast<int>(std::lround(v));
  } else {
    *std::get<double*>(value) = v;
  }
}

std::vector<ParameterField> parameterFields(AirMotorParameters& p) {
  const auto valve = [](IsoValve& v, const std::string& prefix, const std::string& what) {
    return std::vector<ParameterField>{
        {prefix + ".sonicConductance", "m^3/(s Pa)", "ISO 6358 sonic conductance C, " + what,
         &v.sonicConductance},
        {prefix + ".criticalRatio", "", "ISO 6358 critical pressure ratio b, " + what,
         &v.criticalRatio},
        {prefix + ".laminarRatio", "", "pressure ratio above which the flow is linearised",
         &v.laminarRatio}};
  };
  std::vector<ParameterField> f = {
      {"dac.bits", "bits", "D/A resolution, signed counts", &p.dac.bits},
      {"dac.fullScaleVolts", "V", "D/A output at full scale", &p.dac.fullScaleVolts},
      {"supply.pressure", "Pa abs", "nominal supply pressure", &p.supply.pressure},
      {"supply.atmosphericPressure", "Pa abs", "atmospheric pressure",
       &p.supply.atmosphericPressure},
      {"supply.temperature", "K", "supply and chamber temperature", &p.supply.temperature},
      {"supply.fluctuation", "Pa", "standard deviation of the supply pressure",
       &p.supply.fluctuation},
      {"supply.fluctuationTime", "s", "correlation time of the supply fluctuation",
       &p.supply.fluctuationTime},
      {"pcv.maxCommandVolts", "V", "PCV command for full output pressure", &p.pcv.maxCommandVolts},
      {"pcv.deadbandVolts", "V", "PCV dead band: no output below this command",
       &p.pcv.deadbandVolts},
      {"pcv.hysteresisVolts", "V", "PCV hysteresis (play width on the command)",
       &p.pcv.hysteresisVolts},
      {"pcv.maxGaugePressure", "Pa", "PCV output at full command, above atmosphere",
       &p.pcv.maxGaugePressure},
      {"pcv.timeConstant", "s", "PCV pressure response time constant", &p.pcv.timeConstant},
      {"pcv.supplySensitivity", "", "share of supply changes passed to the PCV output",
       &p.pcv.supplySensitivity},
      {"pcv.minDrop", "Pa", "least pressure drop across the PCV", &p.pcv.minDrop},
  };
  for (auto* group : {&p.bridge.supply, &p.bridge.exhaust}) {
    const bool supply = group == &p.bridge.supply;
    for (ParameterField& field : valve(*group, supply ? "bridge.supply" : "bridge.exhaust",
                                       supply ? "PCV to motor port" : "motor port to exhaust"))
      f.push_back(std::move(field));
  }
  const std::vector<ParameterField> rest = {
      {"motor.displacement", "m^3/rev", "swept volume per shaft revolution", &p.motor.displacement},
      {"motor.chamberVolume", "m^3", "each lumped chamber incl. port and line",
       &p.motor.chamberVolume},
      {"motor.polytropicIndex", "", "polytropic index of the chamber air",
       &p.motor.polytropicIndex},
      {"motor.leakage", "kg/(s Pa)", "laminar leakage between the chambers", &p.motor.leakage},
      {"motor.mechanicalEfficiency", "", "share of the pressure torque reaching the shaft",
       &p.motor.mechanicalEfficiency},
      {"motor.inertia", "kg m^2", "rotor, gearbox and load inertia", &p.motor.inertia},
      {"motor.loadTorque", "N m", "external load opposing rotation", &p.motor.loadTorque},
      {"friction.staticTorque", "N m", "breakaway (static friction) torque",
       &p.friction.staticTorque},
      {"friction.coulombTorque", "N m", "Coulomb (kinetic) friction torque",
       &p.friction.coulombTorque},
      {"friction.stribeckVelocity", "rad/s", "Stribeck speed", &p.friction.stribeckVelocity},
      {"friction.stribeckExponent", "", "Stribeck shape exponent", &p.friction.stribeckExponent},
      {"friction.viscous", "N m s/rad", "viscous friction coefficient", &p.friction.viscous},
      {"friction.quadratic", "N m s^2/rad^2", "quadratic (windage) friction coefficient",
       &p.friction.quadratic},
      {"sensor.pulsesPerRevolution", "1/rev", "shaft encoder pulses per revolution",
       &p.sensor.pulsesPerRevolution},
      {"sensor.fullScaleFrequency", "Hz", "encoder frequency at the F2V full scale",
       &p.sensor.fullScaleFrequency},
      {"sensor.fullScaleVolts", "V", "F2V output range", &p.sensor.fullScaleVolts},
      {"sensor.timeConstant", "s", "F2V output filter time constant", &p.sensor.timeConstant},
      {"sensor.adcBits", "bits", "A/D resolution over the F2V range", &p.sensor.adcBits},
      {"sensor.noiseVolts", "V", "measurement noise on the F2V output (std)", &p.sensor.noiseVolts},
      {"integration.maxStep", "s", "largest internal integration step", &p.integration.maxStep},
  };
  f.insert(f.end(), rest.begin(), rest.end());
  return f;
}

}  // namespace airmotor
