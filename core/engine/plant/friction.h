#pragma once

// Friction of the motor shaft (docs/plant-model.md, section 5): static friction with Karnopp's
// stick logic, Coulomb friction, the Stribeck effect, viscous and speed-squared friction. Torques
// in N m, speeds in rad/s.

namespace airmotor {

struct FrictionParameters {
  double staticTorque = 0.0;      ///< breakaway torque T_s, N m (>= coulombTorque)
  double coulombTorque = 0.0;     ///< kinetic (Coulomb) torque T_c, N m
  double stribeckVelocity = 1.0;  ///< Stribeck speed w_s, rad/s (> 0)
  double stribeckExponent = 2.0;  ///< Stribeck shape exponent delta (> 0; 2 = Gaussian)
  double viscous = 0.0;           ///< viscous coefficient b, N m s/rad
  /// Speed-squared drag c_q, N m s^2/rad^2: the vanes' tip friction grows with the centrifugal
  /// force pressing them against the stator, plus windage.
  double quadratic = 0.0;
};

/// Friction torque while sliding at speed w (opposes w):
/// sign(w) (T_c + (T_s - T_c) exp(-(|w|/w_s)^delta)) + b w + c_q w |w|. At w -> 0 its
/// magnitude tends to T_s.
double slidingFriction(const FrictionParameters& f, double speed);

/// The same with the Coulomb/Stribeck part's sign fixed to `direction` (+1 or -1), for an
/// integrator step that started sliding that way: inside the step the speed may pass zero, and
/// letting the sign flip there would make the stages of one step disagree about the friction.
double slidingFriction(const FrictionParameters& f, double speed, double direction);

/// Karnopp's stick condition: a shaft at rest stays at rest while the applied (driving minus
/// load) torque is within the static friction, |applied| <= T_s; the friction then balances it.
bool staysStuck(const FrictionParameters& f, double appliedTorque);

}  // namespace airmotor
