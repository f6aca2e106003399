#include "solvers/slosh/tank/steady_paraboloid.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <numbers>

namespace fsdyn::slosh {
namespace {
constexpr double kPi = std::numbers::pi;

// Area of the intersection of two discs with radii r1, r2 and centre distance dist.
double lens_area(double r1, double r2, double dist) {
  if (r1 <= 0 || r2 <= 0) return 0;
  if (dist >= r1 + r2) return 0;
  if (dist <= std::abs(r1 - r2)) {
    const double r = std::min(r1, r2);
    return kPi * r * r;
  }
  const double c1 = std::clamp((dist * dist + r1 * r1 - r2 * r2) / (2 * dist * r1), -1.0, 1.0);
  const double c2 = std::clamp((dist * dist + r2 * r2 - r1 * r1) / (2 * dist * r2), -1.0, 1.0);
  const double k = (-dist + r1 + r2) * (dist + r1 - r2) * (dist - r1 + r2) * (dist + r1 + r2);
  return r1 * r1 * std::acos(c1) + r2 * r2 * std::acos(c2) - 0.5 * std::sqrt(std::max(k, 0.0));
}

constexpr int kPanels = 20000;  // Simpson panels in the polar angle; error < 1e-9 (kinks at tangency)
}  // namespace

SteadyParaboloid::SteadyParaboloid(double a, double arm, double fill_fraction)
    : a_(a), arm_(arm), fill_(fill_fraction), c_(0) {
  assert(std::isfinite(a) && a >= 0 && std::isfinite(arm) && arm >= 0 && fill_fraction > 0 && fill_fraction < 1);
  const double target = fill_fraction * 4.0 / 3.0 * kPi;
  // V(c) increases with c; the surface lies entirely below the sphere for c < -1 - a (1 + arm)^2 and
  // entirely above for c > 1.
  double lo = -1.0 - a * (1 + arm) * (1 + arm) - 1e-9, hi = 1.0 + 1e-9;
  for (int it = 0; it < 200 && hi - lo > 1e-13; ++it) {
    const double mid = 0.5 * (lo + hi);
    (liquid_volume(mid) < target ? lo : hi) = mid;
  }
  c_ = 0.5 * (lo + hi);
}

SteadyParaboloid SteadyParaboloid::from_rig(double omega, double radius, double arm, double g, double fill) {
  return SteadyParaboloid(omega * omega * radius / (2 * g), arm / radius, fill);
}

double SteadyParaboloid::liquid_volume(double c) const {
  // z = -cos(theta), dz = sin(theta) dtheta, slice radius sin(theta).
  auto slice = [&](double theta) {
    const double z = -std::cos(theta), rs = std::sin(theta);
    double wet = kPi * rs * rs;
    if (a_ > 0 && z > c) wet -= lens_area(rs, std::sqrt((z - c) / a_), arm_);
    else if (a_ == 0 && z > c) wet = 0;
    return wet * std::sin(theta);
  };
  const double h = kPi / kPanels;
  double sum = slice(0) + slice(kPi);
  for (int i = 1; i < kPanels; ++i) sum += (i % 2 ? 4.0 : 2.0) * slice(i * h);
  return sum * h / 3;
}

double SteadyParaboloid::wall_height(double psi, double radius) const {
  const double ex = -std::cos(psi), ey = -std::sin(psi);
  // F(t) = height of the wall point minus the surface there: negative in the liquid.
  auto f = [&](double t) {
    const double x = radius * std::cos(t) * ex, y = radius * std::cos(t) * ey;
    return radius * std::sin(t) - height(x, y);
  };
  // Scan up the meridian from the bottom for the first liquid-to-gas crossing, then bisect.
  const int n = 4000;
  double t0 = -kPi / 2, f0 = f(t0);
  if (f0 > 0) return std::numeric_limits<double>::quiet_NaN();
  for (int i = 1; i <= n; ++i) {
    const double t1 = -kPi / 2 + kPi * i / n, f1 = f(t1);
    if (f1 > 0) {
      double lo = t0, hi = t1;
      for (int it = 0; it < 100; ++it) {
        const double mid = 0.5 * (lo + hi);
        (f(mid) <= 0 ? lo : hi) = mid;
      }
      return radius * std::sin(0.5 * (lo + hi));
    }
    t0 = t1;
  }
  return std::numeric_limits<double>::quiet_NaN();
}

double zero_gravity_interface_radius(double fill_fraction) {
  return std::sqrt(1.0 - std::pow(fill_fraction, 2.0 / 3.0));
}

}  // namespace fsdyn::slosh
