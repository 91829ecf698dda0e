// Membership functions: values, gradients, constraints (model/membership.h).
#include "model/membership.h"

#include <algorithm>
#include <cmath>

namespace airmotor {

namespace {

int countFor(MembershipKind kind) {
  switch (kind) {
    case MembershipKind::GBell:
      return 3;
    case MembershipKind::Gauss:
      return 2;
    case MembershipKind::Triangle:
      return 3;
    case MembershipKind::Trapezoid:
      return 4;
  }
  return 3;
}

}  // namespace

const char* membershipKindName(MembershipKind kind) {
  switch (kind) {
    case MembershipKind::GBell:
      return "gbellmf";
    case MembershipKind::Gauss:
      return "gaussmf";
    case MembershipKind::Triangle:
      return "trimf";
    case MembershipKind::Trapezoid:
      return "trapmf";
  }
  return "gbellmf";
}

std::optional<MembershipKind> parseMembershipKind(std::string_view name) {
  for (MembershipKind k : {MembershipKind::GBell, MembershipKind::Gauss, MembershipKind::Triangle,
                           MembershipKind::Trapezoid})
    if (name == membershipKindName(k)) return k;
  return std::nullopt;
}

int Membership::parameterCount() const {
  return countFor(kind);
}

double Membership::value(double x) const {
  switch (kind) {
    case MembershipKind::GBell: {
      const double t = std::abs((x - p[2]) / p[0]);
      return 1.0 / (1.0 + std::pow(t, 2.0 * p[1]));
    }
    case MembershipKind::Gauss: {
      const double t = (x - p[1]) / p[0];
      return std::exp(-0.5 * t * t);
    }
    case MembershipKind::Triangle: {
      const double a = p[0], b = p[1], c = p[2];
      if (x == b) return 1.0;
      if (x > a && x < b) return (x - a) / (b - a);
      if (x > b && x < c) return (c - x) / (c - b);
      return 0.0;
    }
    case MembershipKind::Trapezoid: {
      const double a = p[0], b = p[1], c = p[2], d = p[3];
      if (x >= b && x <= c) return 1.0;
      if (x > a && x < b) return (x - a) / (b - a);
      if (x > c && x < d) return (d - x) / (d - c);
      return 0.0;
    }
  }
  return 0.0;
}

void Membership::gradient(double x, double* d) const {
  std::fill(d, d + parameterCount(), 0.0);
  switch (kind) {
    case MembershipKind::GBell: {
      // f = 1 / (1 + u), u = |t|^(2b), t = (x - c) / a.
      const double a = p[0], b = p[1], c = p[2];
      const double t = (x - c) / a;
      if (t == 0.0) return;  // f = 1 at the centre, a flat maximum in every parameter
      const double u = std::pow(std::abs(t), 2.0 * b);
      const double f = 1.0 / (1.0 + u);
      const double f2 = f * f;
      d[0] = 2.0 * b * u * f2 / a;
      d[1] = -2.0 * u * std::log(std::abs(t)) * f2;
      d[2] = 2.0 * b * u * f2 / (t * a);
      return;
    }
    case MembershipKind::Gauss: {
      const double s = p[0], c = p[1];
      const double f = value(x);
      d[0] = f * (x - c) * (x - c) / (s * s * s);
      d[1] = f * (x - c) / (s * s);
      return;
    }
    case MembershipKind::Triangle: {
      const double a = p[0], b = p[1], c = p[2];
      if (x > a && x < b) {
        d[0] = (x - b) / ((b - a) * (b - a));
        d[1] = -(x - a) / ((b - a) * (b - a));
      } else if (x >= b && x < c && c > b) {
        d[1] = (c - x) / ((c - b) * (c - b));
        d[2] = (x - b) / ((c - b) * (c - b));
      }
      return;
    }
    case MembershipKind::Trapezoid: {
      const double a = p[0], b = p[1], c = p[2], e = p[3];
      if (x > a && x < b) {
        d[0] = (x - b) / ((b - a) * (b - a));
        d[1] = -(x - a) / ((b - a) * (b - a));
      } else if (x > c && x < e) {
        d[2] = (e - x) / ((e - c) * (e - c));
        d[3] = (x - c) / ((e - c) * (e - c));
      }
      return;
    }
  }
}

void Membership::constrain(double minWidth) {
  switch (kind) {
    case MembershipKind::GBell:
      p[0] = std::max(std::abs(p[0]), minWidth);
      p[1] = std::max(p[1], minWidth);
      return;
    case MembershipKind::Gauss:
      p[0] = std::max(std::abs(p[0]), minWidth);
      return;
    case MembershipKind::Triangle:
      std::sort(p.begin(), p.begin() + 3);
      return;
    case MembershipKind::Trapezoid:
      std::sort(p.begin(), p.end());
      return;
  }
}

std::string Membership::validate() const {
  for (int i = 0; i < parameterCount(); ++i)
    if (!std::isfinite(p[std::size_t(i)])) return "a parameter is not finite";
  switch (kind) {
    case MembershipKind::GBell:
      if (!(p[0] > 0.0)) return "the bell's width a must be positive";
      if (!(p[1] > 0.0)) return "the bell's slope b must be positive";
      return {};
    case MembershipKind::Gauss:
      if (!(p[0] > 0.0)) return "the Gaussian's sigma must be positive";
      return {};
    case MembershipKind::Triangle:
      if (!(p[0] <= p[1] && p[1] <= p[2] && p[0] < p[2]))
        return "the triangle needs a <= b <= c with a < c";
      return {};
    case MembershipKind::Trapezoid:
      if (!(p[0] <= p[1] && p[1] <= p[2] && p[2] <= p[3] && p[0] < p[3]))
        return "the trapezoid needs a <= b <= c <= d with a < d";
      return {};
  }
  return {};
}

}  // namespace airmotor
