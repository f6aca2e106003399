#include "solvers/couple/rig_cfd_equivalents.h"

#include <cassert>
#include <cmath>

namespace fsdyn::couple {

namespace {

// The fields that the CFD rig and a rig::RigParams share.
rig::RigParams common_fields(const RigCfdParams& p) {
  rig::RigParams r;
  r.shaft_inertia = p.shaft_inertia;
  r.hinge_radius = p.tank_arm;
  r.hinge_height = p.tank_height;
  r.spin = p.spin;
  r.gravity = p.gravity;
  r.damping.c[rig::kPsi] = p.c_psi;
  r.damping.c[rig::kLambda1] = p.c_lambda1;
  r.damping.c[rig::kLambda2] = p.c_lambda2;
  r.lambda1 = p.lambda1;
  r.lambda2 = p.lambda2;
  r.rates[rig::kLambda1] = p.lambda1_rate;
  r.rates[rig::kLambda2] = p.lambda2_rate;
  r.end_time = p.end_time;
  r.sample_rate = p.sample_rate;
  r.collar_limit = 1.5;
  return r;
}

}  // namespace

rig::SphericalTank analogy_tank(const RigCfdParams& p) {
  assert(p.tank.shape.kind() == slosh::TankKind::kSphere);
  return {p.tank.shape.radius(), p.tank.fill_fraction, p.tank.liquid.density};
}

rig::RigParams pendulum_rig(const RigCfdParams& p) {
  rig::RigParams r = common_fields(p);
  r.upper_mass = p.upper_mass;
  r.cg_height = p.cg_height;
  r.i_xx = p.i_xx;
  r.i_yy = p.i_yy;
  r.i_zz = p.i_zz;
  rig::apply_pendulum_analogy(analogy_tank(p), &r);
  return r;
}

bool frozen_rig(const RigCfdParams& p, const RigidMass& liquid, rig::RigParams* out, double tolerance) {
  RigidMass body = RigidMass::from_centre(p.upper_mass, Vec3(0, 0, p.cg_height),
                                          Vec3(p.i_xx, p.i_yy, p.i_zz).asDiagonal());
  body += liquid;
  const Vec3 s = body.first_moment / body.mass;
  const double len = std::abs(p.tank_arm) + std::abs(p.tank_height);
  const Mat3& io = body.inertia_o;
  const double off = std::max({std::abs(io(0, 1)), std::abs(io(0, 2)), std::abs(io(1, 2))});
  if (std::hypot(s.x(), s.y()) > tolerance * len || off > tolerance * io.diagonal().maxCoeff()) return false;
  rig::RigParams r = common_fields(p);
  r.upper_mass = body.mass;
  r.cg_height = s.z();
  // RigParams takes inertias about the assembly's own CG: I_G = I_O - m p^2 for the transverse axes.
  r.i_xx = io(0, 0) - body.mass * s.z() * s.z();
  r.i_yy = io(1, 1) - body.mass * s.z() * s.z();
  r.i_zz = io(2, 2);
  r.pendulum_mass = 1e-9 * body.mass;
  r.pendulum_length = 0.5 * p.tank.shape.radius();
  *out = r;
  return true;
}

RigCfdParams dry_rig_from_seed(const rig::RigParams& wet, const TankLiquidSpec& tank) {
  RigCfdParams p;
  p.tank = tank;
  p.tank_arm = wet.hinge_radius;
  p.tank_height = wet.hinge_height;
  p.shaft_inertia = wet.shaft_inertia;
  p.spin = wet.spin;
  p.gravity = wet.gravity;
  p.c_psi = wet.damping.c[rig::kPsi];
  p.c_lambda1 = wet.damping.c[rig::kLambda1];
  p.c_lambda2 = wet.damping.c[rig::kLambda2];
  p.lambda1 = wet.lambda1;
  p.lambda2 = wet.lambda2;
  p.lambda1_rate = wet.rates[rig::kLambda1];
  p.lambda2_rate = wet.rates[rig::kLambda2];
  p.end_time = wet.end_time;
  const rig::PendulumAnalogy a = rig::pendulum_analogy(analogy_tank(p));
  // Remove 2 m_ns at (+-r, 0, cg): the inverse of rig::apply_pendulum_analogy.
  const double m1 = wet.upper_mass, p1 = wet.cg_height, mn = a.non_slosh_mass, r = wet.hinge_radius,
               cg = wet.hinge_height;
  const double m0 = m1 - 2 * mn;
  const double p0 = (m1 * p1 - 2 * mn * cg) / m0;
  const double dz0 = p0 - p1, dz1 = cg - p1;
  p.upper_mass = m0;
  p.cg_height = p0;
  p.i_xx = wet.i_xx - m0 * dz0 * dz0 - 2 * mn * dz1 * dz1;
  p.i_yy = wet.i_yy - m0 * dz0 * dz0 - 2 * mn * (dz1 * dz1 + r * r);
  p.i_zz = wet.i_zz - 2 * mn * r * r;
  return p;
}

}  // namespace fsdyn::couple
