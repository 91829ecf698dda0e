#include "plant/friction.h"

#include <algorithm>
#include <cmath>

namespace airmotor {

double slidingFriction(const FrictionParameters& f, double speed, double direction) {
  const double w = std::abs(speed) / f.stribeckVelocity;
  // Gaussian Stribeck curve (delta = 2) without pow(): it runs in the integrator's inner loop.
  const double shape =
      f.stribeckExponent == 2.0 ? std::exp(-w * w) : std::exp(-std::pow(w, f.stribeckExponent));
  const double magnitude = f.coulombTorque + (f.staticTorque - f.coulombTorque) * shape;
  return std::copysign(magnitude, direction) + (f.viscous + f.quadratic * std::abs(speed)) * speed;
}

double slidingFriction(const FrictionParameters& f, double speed) {
  if (speed == 0.0) return 0.0;
  return slidingFriction(f, speed, speed);
}

bool staysStuck(const FrictionParameters& f, double appliedTorque) {
  return std::abs(appliedTorque) <= f.staticTorque;
}

}  // namespace airmotor
