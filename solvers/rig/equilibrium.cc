#include "solvers/rig/equilibrium.h"

#include <cmath>
#include <numbers>

namespace fsdyn::rig {

double droop_angle(double r, double l, double omega, double g) {
  const double w2 = omega * omega;
  if (g <= 0) return w2 > 0 ? std::numbers::pi / 2 : 0.0;  // zero g: rods radial; no spin, no g: undefined
  if (w2 == 0) return 0.0;
  // f(d) = g sin d - w2 (r + l sin d) cos d: f(0) = -w2 r < 0, f(pi/2) = g > 0, a single root in between
  // (f' = g cos d + w2 (r sin d - l cos 2d) > 0 wherever f = 0 for r > 0).
  auto f = [&](double d) { return g * std::sin(d) - w2 * (r + l * std::sin(d)) * std::cos(d); };
  auto df = [&](double d) {
    return g * std::cos(d) - w2 * (l * std::cos(d) * std::cos(d) - (r + l * std::sin(d)) * std::sin(d));
  };
  double lo = 0, hi = std::numbers::pi / 2, d = std::atan(w2 * (r + l) / g);
  for (int it = 0; it < 100; ++it) {
    const double fd = f(d);
    if (fd < 0) lo = d; else hi = d;
    double next = d - fd / df(d);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);  // bracket safeguard
    if (std::abs(next - d) < 1e-16) { d = next; break; }
    d = next;
  }
  return d;
}

Vec7 equilibrium_coordinates(const RigParams& p, double omega, double psi) {
  const double d = droop_angle(p.hinge_radius, p.pendulum_length, omega, p.gravity);
  Vec7 q = Vec7::Zero();
  q[kPsi] = psi;
  q[kTheta1] = -d;
  q[kTheta2] = d;
  return q;
}

double balanced_cg_height(const RigParams& p, double omega, double g_balance) {
  const double d = droop_angle(p.hinge_radius, p.pendulum_length, omega, g_balance);
  const double zp = p.hinge_height - p.pendulum_length * std::cos(d);
  return -2 * p.pendulum_mass * zp / p.upper_mass;
}

Vec3 steady_composite_inertia(const RigParams& p, double omega, double g) {
  const double d = droop_angle(p.hinge_radius, p.pendulum_length, omega, g);
  const double xp = p.hinge_radius + p.pendulum_length * std::sin(d);
  const double zp = p.hinge_height - p.pendulum_length * std::cos(d);
  const double mp = p.pendulum_mass, mu = p.upper_mass, pp = p.cg_height;
  return Vec3(p.i_xx + mu * pp * pp + 2 * mp * zp * zp, p.i_yy + mu * pp * pp + 2 * mp * (zp * zp + xp * xp),
              p.i_zz + 2 * mp * xp * xp);
}

}  // namespace fsdyn::rig
