#pragma once

// Friction of the motor shaft (docs/plant-model.md, section 4): static friction with Karnopp's
// stick logic, Coulomb friction, the Stribeck effect, viscous and speed-squared friction. Torques in N m,
// speeds in rad/s.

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

/// Karnopp's friction for a shaft at rest (|w| below the stick band): it balances the
/// applied (driving minus load) torque up to T_s, so the shaft stays at rest; beyond T_s it is
/// T_s against the applied torque, so the shaft breaks away.
double stictionFriction(const FrictionParameters& f, double appliedTorque);

/// True when a shaft at rest with this applied torque stays stuck (|applied| <= T_s).
bool staysStuck(const FrictionParameters& f, double appliedTorque);

}  // namespace airmotor
