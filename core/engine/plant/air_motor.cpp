#include "plant/air_motor.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <utility>

namespace airmotor {

namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
constexpr double kRadPerSecToRevPerMin = 60.0 / kTwoPi;

Status invalid(const char* field, const char* rule, double value) {
  char text[256];
  std::snprintf(text, sizeof text, "Invalid air motor parameter %s: %s (got %g).", field, rule,
                value);
  return Error{text};
}

// Validation is a list of (condition, field, rule, value); the first failing one is reported.
struct Rule {
  bool ok;
  const char* field;
  const char* rule;
  double value;
};

bool finite(double v) {
  return std::isfinite(v);
}
bool positive(double v) {
  return finite(v) && v > 0.0;
}
bool nonNegative(double v) {
  return finite(v) && v >= 0.0;
}

Status checkValve(const IsoValve& v, const char* conductance, const char* ratio,
                  const char* laminar) {
  const Rule rules[] = {
      {nonNegative(v.sonicConductance), conductance, "must be >= 0 m^3/(s Pa)", v.sonicConductance},
      {finite(v.criticalRatio) && v.criticalRatio >= 0.0 && v.criticalRatio < 1.0, ratio,
       "must be in [0, 1)", v.criticalRatio},
      {finite(v.laminarRatio) && v.laminarRatio > v.criticalRatio && v.laminarRatio < 1.0, laminar,
       "must lie between the critical ratio and 1", v.laminarRatio},
  };
  for (const Rule& r : rules)
    if (!r.ok) return invalid(r.field, r.rule, r.value);
  return {};
}

}  // namespace

double AirMotorParameters::fullScaleSpeed() const {
  return sensor.fullScaleFrequency * 60.0 / sensor.pulsesPerRevolution;
}

Status AirMotorParameters::validate() const {
  const auto& s = supply;
  const auto& m = motor;
  const auto& f = friction;
  const auto& n = sensor;
  const Rule rules[] = {
      {dac.bits >= 2 && dac.bits <= 24, "dac.bits", "must be in 2..24", double(dac.bits)},
      {positive(dac.fullScaleVolts), "dac.fullScaleVolts", "must be > 0 V", dac.fullScaleVolts},
      {positive(s.atmosphericPressure), "supply.atmosphericPressure", "must be > 0 Pa",
       s.atmosphericPressure},
      {finite(s.pressure) && s.pressure > s.atmosphericPressure, "supply.pressure",
       "must exceed the atmospheric pressure (absolute Pa)", s.pressure},
      {positive(s.temperature), "supply.temperature", "must be > 0 K", s.temperature},
      {nonNegative(s.fluctuation), "supply.fluctuation", "must be >= 0 Pa", s.fluctuation},
      {positive(s.fluctuationTime), "supply.fluctuationTime", "must be > 0 s", s.fluctuationTime},
      {positive(pcv.maxCommandVolts), "pcv.maxCommandVolts", "must be > 0 V", pcv.maxCommandVolts},
      {nonNegative(pcv.deadbandVolts) && pcv.deadbandVolts < pcv.maxCommandVolts,
       "pcv.deadbandVolts", "must be in [0, pcv.maxCommandVolts)", pcv.deadbandVolts},
      {nonNegative(pcv.hysteresisVolts), "pcv.hysteresisVolts", "must be >= 0 V",
       pcv.hysteresisVolts},
      {positive(pcv.maxGaugePressure), "pcv.maxGaugePressure", "must be > 0 Pa",
       pcv.maxGaugePressure},
      {positive(pcv.timeConstant), "pcv.timeConstant", "must be > 0 s", pcv.timeConstant},
      {finite(pcv.supplySensitivity) && pcv.supplySensitivity >= 0.0 && pcv.supplySensitivity < 1.0,
       "pcv.supplySensitivity", "must be in [0, 1)", pcv.supplySensitivity},
      {nonNegative(pcv.minDrop), "pcv.minDrop", "must be >= 0 Pa", pcv.minDrop},
      {positive(m.displacement), "motor.displacement", "must be > 0 m^3", m.displacement},
      {positive(m.chamberVolume), "motor.chamberVolume", "must be > 0 m^3", m.chamberVolume},
      {finite(m.polytropicIndex) && m.polytropicIndex >= 1.0 && m.polytropicIndex <= 1.4,
       "motor.polytropicIndex", "must be in [1, 1.4]", m.polytropicIndex},
      {nonNegative(m.leakage), "motor.leakage", "must be >= 0 kg/(s Pa)", m.leakage},
      {positive(m.mechanicalEfficiency) && m.mechanicalEfficiency <= 1.0,
       "motor.mechanicalEfficiency", "must be in (0, 1]", m.mechanicalEfficiency},
      {positive(m.inertia), "motor.inertia", "must be > 0 kg m^2", m.inertia},
      {nonNegative(m.loadTorque), "motor.loadTorque", "must be >= 0 N m", m.loadTorque},
      {nonNegative(f.coulombTorque), "friction.coulombTorque", "must be >= 0 N m", f.coulombTorque},
      {finite(f.staticTorque) && f.staticTorque >= f.coulombTorque, "friction.staticTorque",
       "must be >= friction.coulombTorque", f.staticTorque},
      {positive(f.stribeckVelocity), "friction.stribeckVelocity", "must be > 0 rad/s",
       f.stribeckVelocity},
      {positive(f.stribeckExponent), "friction.stribeckExponent", "must be > 0",
       f.stribeckExponent},
      {nonNegative(f.viscous), "friction.viscous", "must be >= 0 N m s/rad", f.viscous},
      {nonNegative(f.quadratic), "friction.quadratic", "must be >= 0 N m s^2/rad^2", f.quadratic},
      {positive(n.pulsesPerRevolution), "sensor.pulsesPerRevolution", "must be > 0",
       n.pulsesPerRevolution},
      {positive(n.fullScaleFrequency), "sensor.fullScaleFrequency", "must be > 0 Hz",
       n.fullScaleFrequency},
      {positive(n.fullScaleVolts), "sensor.fullScaleVolts", "must be > 0 V", n.fullScaleVolts},
      {positive(n.timeConstant), "sensor.timeConstant", "must be > 0 s", n.timeConstant},
      {n.adcBits >= 1 && n.adcBits <= 24, "sensor.adcBits", "must be in 1..24", double(n.adcBits)},
      {nonNegative(n.noiseVolts), "sensor.noiseVolts", "must be >= 0 V", n.noiseVolts},
      // From 1 us (issue 17): a thousandth of the default 1 ms (55 steps per sample of the
      // study's 55 ms), and a bound on the steps per sample, ts / maxStep <= 6e7 at ts = 60 s.
      {finite(integration.maxStep) && integration.maxStep >= 1e-6 && integration.maxStep <= 0.01,
       "integration.maxStep", "must be in [1e-06, 0.01] s", integration.maxStep},
  };
  for (const Rule& r : rules)
    if (!r.ok) return invalid(r.field, r.rule, r.value);
  if (Status st = checkValve(bridge.supply, "bridge.supply.sonicConductance",
                             "bridge.supply.criticalRatio", "bridge.supply.laminarRatio");
      !st)
    return st;
  return checkValve(bridge.exhaust, "bridge.exhaust.sonicConductance",
                    "bridge.exhaust.criticalRatio", "bridge.exhaust.laminarRatio");
}

std::vector<std::string> simPresetNames() {
  return {"low", "medium", "high"};
}

std::optional<SimPreset> simPreset(std::string_view name) {
  SimPreset p;
  p.name = std::string(name);
  p.ts = 0.055;
  if (name == "low") {
    p.description =
        "Low-speed region of the study, 0-380 rev/min in reverse: PRBS between -850 and -650 "
        "counts, just above breakaway, where stick-slip and hysteresis make the plant most "
        "nonlinear.";
    p.uMin = -850;
    p.uMax = -650;
    p.speedFrom = 0;
    p.speedTo = 380;
  } else if (name == "medium") {
    p.description =
        "Medium-speed region, about 380-520 rev/min in reverse: -1100..-850 counts; the motor "
        "runs clear of static friction and the speed starts to saturate.";
    p.uMin = -1100;
    p.uMax = -850;
    p.speedFrom = 380;
    p.speedTo = 520;
  } else if (name == "high") {
    p.description =
        "High-speed region, about 520 rev/min up to the free speed (about 670 rev/min) in "
        "reverse: -2047..-1100 counts; the flow through the exhaust limits the speed.";
    p.uMin = -2047;
    p.uMax = -1100;
    p.speedFrom = 520;
    p.speedTo = 700;
  } else {
    return std::nullopt;
  }
  return p;
}

Result<AirMotor> AirMotor::create(const AirMotorParameters& parameters, double ts,
                                  std::string label) {
  if (Status st = parameters.validate(); !st) return Error{st.message()};
  AirMotor motor(parameters, 0.055, std::move(label));
  if (Status st = motor.setTs(ts); !st) return Error{st.message()};
  motor.reset(1);
  return motor;
}

Result<AirMotor> AirMotor::fromPreset(std::string_view preset) {
  auto p = simPreset(preset);
  if (!p)
    return Error{"Unknown simulator preset \"" + std::string(preset) +
                 "\" (expected low, medium or high)."};
  return create(p->motor, p->ts, "sim:" + p->name + " air motor");
}

AirMotor::AirMotor(const AirMotorParameters& parameters, double ts, std::string label)
    : p_(parameters), friction_(parameters.friction), label_(std::move(label)), ts_(ts) {
  // A brake-like load acts as extra static and Coulomb friction.
  friction_.staticTorque += p_.motor.loadTorque;
  friction_.coulombTorque += p_.motor.loadTorque;
}

std::string AirMotor::name() const {
  return label_;
}

Status AirMotor::setTs(double ts) {
  if (!std::isfinite(ts) || ts < kMinPlantTs || ts > 60.0) {
    char text[128];
    std::snprintf(text, sizeof text,
                  "Invalid sample time ts = %g s for the air motor: must be in [%g, 60] s.", ts,
                  kMinPlantTs);
    return Error{text};
  }
  ts_ = ts;
  // The tiny relative slack keeps ts = 0.055, maxStep = 1e-3 at 55 steps, not 56.
  substeps_ = std::max(1, static_cast<int>(std::ceil(ts / p_.integration.maxStep - 1e-9)));
  h_ = ts / substeps_;
  return {};
}

SignalInfo AirMotor::input() const {
  const double half = std::ldexp(1.0, p_.dac.bits - 1);
  return {"u", "counts", -half, half - 1.0};
}

SignalInfo AirMotor::output() const {
  return {"y", "rev/min", 0.0, p_.fullScaleSpeed()};
}

double AirMotor::speedLsb() const {
  return p_.fullScaleSpeed() / std::ldexp(1.0, p_.sensor.adcBits);
}

double AirMotor::gaussian() {
  // Box-Muller on the platform-independent uniform source; 1 - u keeps log() finite.
  const double u1 = 1.0 - random_.uniform();
  const double u2 = random_.uniform();
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(kTwoPi * u2);
}

void AirMotor::reset(std::uint64_t seed) {
  random_ = Random(seed);
  const double atm = p_.supply.atmosphericPressure;
  x_ = {atm, atm, 0.0, atm, 0.0};
  stuck_ = true;
  bridge_ = override_.value_or(BridgeState::Coast);
  play_ = 0.0;
  pcvTarget_ = atm;
  supplyDeviation_ = p_.supply.fluctuation * gaussian();
  time_ = 0.0;
  sampleOutput();
  publishState();
}

double AirMotor::pressureTorque(const X& x) const {
  return p_.motor.mechanicalEfficiency * p_.motor.displacement / kTwoPi * (x.pA - x.pB);
}

AirMotor::X AirMotor::derivative(const X& x, bool stuck) const {
  const auto& m = p_.motor;
  const double temperature = p_.supply.temperature;
  const double rt = kAirGasConstant * temperature;
  const PortFlows flows = bridgeFlows(bridge_, p_.bridge.supply, p_.bridge.exhaust, x.pPcv, x.pA,
                                      x.pB, p_.supply.atmosphericPressure, temperature);
  // The vanes carry the swept volume from the upstream to the downstream chamber at the
  // upstream density (eq. 10 of docs/plant-model.md); positive from A to B.
  const double carried = (x.w >= 0.0 ? x.pA : x.pB) / rt * m.displacement / kTwoPi * x.w;
  const double leak = m.leakage * (x.pA - x.pB);
  const double k = m.polytropicIndex * rt / m.chamberVolume;
  X d;
  d.pA = k * (flows.intoA - carried - leak);
  d.pB = k * (flows.intoB + carried + leak);
  const double torque = pressureTorque(x);
  d.w = stuck ? 0.0 : (torque - slidingFriction(friction_, x.w, direction_)) / m.inertia;
  d.pPcv = (pcvTarget_ - x.pPcv) / p_.pcv.timeConstant;
  const double gain = p_.sensor.fullScaleVolts * p_.sensor.pulsesPerRevolution /
                      (kTwoPi * p_.sensor.fullScaleFrequency);
  d.vF2v = (gain * std::abs(x.w) - x.vF2v) / p_.sensor.timeConstant;
  return d;
}

void AirMotor::integrateStep() {
  // Karnopp stick logic around a classical RK4 step: a stuck shaft stays at w = 0 while the
  // pressure torque is within the static friction; a sliding shaft whose speed crosses zero
  // sticks if the torque at that instant cannot keep it moving. Within a step the friction
  // keeps the sign of the direction the step started in (breakaway: the torque's sign).
  if (stuck_) {
    const double torque = pressureTorque(x_);
    if (!staysStuck(friction_, torque)) {
      stuck_ = false;
      direction_ = torque > 0.0 ? 1.0 : -1.0;
    }
  } else if (x_.w != 0.0) {
    direction_ = x_.w > 0.0 ? 1.0 : -1.0;
  }
  const double h = h_;
  auto add = [](const X& a, const X& b, double s) {
    return X{a.pA + s * b.pA, a.pB + s * b.pB, a.w + s * b.w, a.pPcv + s * b.pPcv,
             a.vF2v + s * b.vF2v};
  };
  const X k1 = derivative(x_, stuck_);
  const X k2 = derivative(add(x_, k1, 0.5 * h), stuck_);
  const X k3 = derivative(add(x_, k2, 0.5 * h), stuck_);
  const X k4 = derivative(add(x_, k3, h), stuck_);
  X next = x_;
  const double s = h / 6.0;
  next.pA += s * (k1.pA + 2.0 * k2.pA + 2.0 * k3.pA + k4.pA);
  next.pB += s * (k1.pB + 2.0 * k2.pB + 2.0 * k3.pB + k4.pB);
  next.w += s * (k1.w + 2.0 * k2.w + 2.0 * k3.w + k4.w);
  next.pPcv += s * (k1.pPcv + 2.0 * k2.pPcv + 2.0 * k3.pPcv + k4.pPcv);
  next.vF2v += s * (k1.vF2v + 2.0 * k2.vF2v + 2.0 * k3.vF2v + k4.vF2v);
  if (!stuck_ && next.w * direction_ <= 0.0) {
    X rest = next;
    rest.w = 0.0;
    if (staysStuck(friction_, pressureTorque(rest))) {
      next.w = 0.0;
      stuck_ = true;
    }
  }
  x_ = next;
}

double AirMotor::step(double u) {
  const SignalInfo in = input();
  // The D/A takes whole counts; NaN is treated as the safe input.
  const double counts = std::isnan(u) ? 0.0 : std::round(std::clamp(u, in.min, in.max));
  const double volts = counts * p_.dac.fullScaleVolts / std::ldexp(1.0, p_.dac.bits - 1);
  if (override_)
    bridge_ = *override_;
  else
    bridge_ = counts > 0 ? BridgeState::Forward
                         : (counts < 0 ? BridgeState::Reverse : BridgeState::Coast);
  play_ = playOperator(std::abs(volts), play_, p_.pcv.hysteresisVolts);

  // Supply fluctuation: an Ornstein-Uhlenbeck process, exact for a piecewise-constant sample.
  const double a = std::exp(-ts_ / p_.supply.fluctuationTime);
  supplyDeviation_ =
      a * supplyDeviation_ + p_.supply.fluctuation * std::sqrt(1.0 - a * a) * gaussian();
  pcvTarget_ = pcvSetpoint(p_.pcv, play_, p_.supply.pressure + supplyDeviation_, p_.supply.pressure,
                           p_.supply.atmosphericPressure);

  for (int i = 0; i < substeps_; ++i)
    integrateStep();
  time_ += ts_;
  sampleOutput();
  publishState();
  return measured_;
}

void AirMotor::sampleOutput() {
  const auto& s = p_.sensor;
  const double noise = s.noiseVolts > 0.0 ? s.noiseVolts * gaussian() : 0.0;
  const double volts = std::clamp(x_.vF2v + noise, 0.0, s.fullScaleVolts);
  const double levels = std::ldexp(1.0, s.adcBits);
  const double code = std::min(std::round(volts / s.fullScaleVolts * levels), levels - 1.0);
  measured_ = code * speedLsb();
}

void AirMotor::publishState() {
  state_.time = time_;
  state_.speed = x_.w;
  state_.speedRevPerMin = x_.w * kRadPerSecToRevPerMin;
  state_.pressureA = x_.pA;
  state_.pressureB = x_.pB;
  state_.pcvPressure = x_.pPcv;
  state_.supplyPressure = p_.supply.pressure + supplyDeviation_;
  state_.commandVolts = play_;
  state_.f2vVolts = x_.vF2v;
  state_.motorTorque = pressureTorque(x_);
  state_.stuck = stuck_;
  state_.bridge = bridge_;
}

}  // namespace airmotor
