#include "solvers/rig/pendulum_analogy.h"

#include <cmath>
#include <numbers>

#include "solvers/rig/sphere_slosh.h"

namespace fsdyn::rig {

void validate(const SphericalTank& tank, FieldViolations& out) {
  out.require_positive("radius", tank.radius);
  out.require_positive("liquid_density", tank.liquid_density);
  out.require_in_range("fill_fraction", tank.fill_fraction, kMinFillFraction, kMaxFillFraction);
}

PendulumAnalogy pendulum_analogy(const SphericalTank& tank) {
  PendulumAnalogy a;
  const double volume = tank.fill_fraction * 4.0 / 3.0 * std::numbers::pi * std::pow(tank.radius, 3);
  a.liquid_mass = tank.liquid_density * volume;
  const SphereSloshMode mode = sphere_slosh_mode(tank.fill_fraction);
  a.pendulum_mass = mode.mass_fraction * a.liquid_mass;
  a.non_slosh_mass = a.liquid_mass - a.pendulum_mass;
  // l = g / omega_1^2 = a / (omega_1^2 a / g): independent of g.
  a.pendulum_length = tank.radius / mode.frequency_parameter;
  return a;
}

void apply_pendulum_analogy(const SphericalTank& tank, RigParams* p) {
  const PendulumAnalogy a = pendulum_analogy(tank);
  p->pendulum_mass = a.pendulum_mass;
  p->pendulum_length = a.pendulum_length;
  p->tank_radius = tank.radius;
  // Upper assembly + 2 m_ns at (+-r, 0, cg): new mass, CG height and inertias about the new CG.
  const double m0 = p->upper_mass, p0 = p->cg_height, mn = a.non_slosh_mass, r = p->hinge_radius,
               cg = p->hinge_height;
  const double m1 = m0 + 2 * mn;
  const double p1 = (m0 * p0 + 2 * mn * cg) / m1;
  const double dz0 = p0 - p1, dz1 = cg - p1;
  // Parallel axis: I_about_new = I_own + m d^2 (perpendicular distances to each axis through the new CG).
  p->i_xx += m0 * dz0 * dz0 + 2 * mn * dz1 * dz1;
  p->i_yy += m0 * dz0 * dz0 + 2 * mn * (dz1 * dz1 + r * r);
  p->i_zz += 2 * mn * r * r;
  p->upper_mass = m1;
  p->cg_height = p1;
}

}  // namespace fsdyn::rig
