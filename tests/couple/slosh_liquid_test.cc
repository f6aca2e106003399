// Unit checks of the flex-slosh coupling (docs/reference/flexible-rig.md 5.1-5.2): the container-frame
// kinematics, the external-motion stepping of the flow solver, the validation of the SLOSH liquid.
#include <gtest/gtest.h>

#include <cmath>

#include "solvers/couple/slosh_liquid.h"
#include "solvers/flex/seed_rig.h"

namespace fsdyn::couple {
namespace {

flex::Vec3 to_flex(const slosh::Vec3& v) { return {v[0], v[1], v[2]}; }

// docs/reference/sloshing-cfd.md 1.2: the fluid's body acceleration in the tank frame is g minus the inertial
// acceleration of a point fixed in that frame (minus Coriolis for a moving one). Build that inertial
// acceleration directly in o from the tank's o-relative motion: P = r_T + x, V = v_T + v, A = a_T,rel,
//   a_in = A + w' x P + w x (w x P) + 2 w x V,
// and check b + a_in = g to round-off for arbitrary numbers (tolerance 1e-12 relative).
TEST(ContainerMotion, BodyAccelerationIsGravityMinusInertialAcceleration) {
  flex::TankKinematics k;
  k.position = {0.254, 0.01, -0.2295};
  k.velocity = {0.03, -0.2, 0.01};
  k.acceleration = {1.5, -0.7, 0.2};
  k.omega = {0.05, -0.1, 6.28};
  k.omega_dot = {0.3, 0.2, 3.1};
  k.gravity = {0.1, -0.2, -9.8};
  k.absolute_acceleration = k.acceleration + k.omega_dot.cross(k.position) +
                            k.omega.cross(k.omega.cross(k.position)) + 2.0 * k.omega.cross(k.velocity);
  const slosh::MotionState ms = container_motion(k);
  const flex::Vec3 x(0.03, -0.02, -0.05), v(0.1, 0.05, -0.02);
  const flex::Vec3 b = to_flex(slosh::body_acceleration(ms, {x.x(), x.y(), x.z()}, {v.x(), v.y(), v.z()}));
  const flex::Vec3 p = k.position + x, vel = k.velocity + v;
  const flex::Vec3 a_in = k.acceleration + k.omega_dot.cross(p) + k.omega.cross(k.omega.cross(p)) + 2.0 * k.omega.cross(vel);
  EXPECT_LT((b + a_in - k.gravity).norm(), 1e-12 * a_in.norm());
}

flex::SloshLiquidSpec coarse_spec() {
  flex::SloshLiquidSpec s;
  s.cells_per_radius = 4;
  return s;
}

// SloshSolver::advance: the motion of a segment runs linearly from the previous call's state to the new
// one, and the solver ends exactly at t_end (tolerance 1e-12).
TEST(ExternalMotion, InterpolatesBetweenCallsAndEndsAtTEnd) {
  SloshLiquid liquid(coarse_spec(), {0, 0, -9.81});
  auto& solver = const_cast<slosh::SloshSolver&>(liquid.solver());
  slosh::MotionState a, b;
  a.gravity = {0, 0, -9.81};
  b.gravity = {0, 0, -9.81};
  b.accel = {2.0, 0, 0};
  b.omega = {0, 0, 1.0};
  ASSERT_TRUE(solver.advance(1e-3, a));
  EXPECT_NEAR(solver.time(), 1e-3, 1e-12);
  ASSERT_TRUE(solver.advance(3e-3, b));
  EXPECT_NEAR(solver.time(), 3e-3, 1e-12);
  const slosh::MotionState mid = solver.motion_at(2e-3);
  EXPECT_NEAR(mid.accel[0], 1.0, 1e-12);
  EXPECT_NEAR(mid.omega[2], 0.5, 1e-12);
  EXPECT_NEAR(solver.motion_at(3e-3).accel[0], 2.0, 1e-12);
}

// The structure's step (1 ms) is longer than the flow's stable step when the tank spins fast: advance()
// sub-steps (Omega dt <= 0.2 gives >= 2 sub-steps at 400 rad/s).
TEST(SloshLiquid, SubStepsWhenTheFlowStepIsShorter) {
  SloshLiquid liquid(coarse_spec(), {0, 0, -9.81});
  flex::TankKinematics k;
  k.gravity = {0, 0, -9.81};
  k.omega = {0, 0, 400};
  liquid.advance(k, 1e-3);
  ASSERT_TRUE(liquid.failure().empty()) << liquid.failure();
  double substeps = 0;
  for (const auto& [n, v] : liquid.outputs())
    if (n == "flow_substeps") substeps = v;
  EXPECT_GE(substeps, 2);
}

// Before the first step the traction is the liquid's weight (spec 5.3); both modes carry the mass, and the
// traction mode's load beyond the rigid-equivalent part is then zero (1e-12).
TEST(SloshLiquid, CouplingModesReportMassOrLoad) {
  flex::SloshLiquidSpec s = coarse_spec();
  SloshLiquid mass_mode(s, {0, 0, -9.81});
  s.coupling = flex::SloshLiquidSpec::Coupling::kTraction;
  SloshLiquid traction(s, {0, 0, -9.81});
  const double m = mass_mode.state().mass;
  EXPECT_GT(m, 0);
  EXPECT_EQ(mass_mode.state().wall_force.norm(), 0);
  EXPECT_NEAR(traction.state().mass, m, 1e-12 * m);
  EXPECT_NEAR(traction.wall_traction().first.z(), -9.81 * m, 1e-12 * m);
  EXPECT_LT(traction.state().wall_force.norm(), 1e-12 * m);
  EXPECT_LT(traction.state().wall_moment.norm(), 1e-12 * m);
}

flex::FlexParams slosh_params() {
  flex::FlexParams p;
  p.model = flex::seed_rig({.rigid_arm = true, .tank_mass = 0.792});
  for (const char* t : {"tank1", "tank2"}) {
    flex::TankSpec ts;
    ts.body = t;
    ts.liquid = flex::LiquidKind::kSlosh;
    p.tanks.push_back(ts);
  }
  p.collar = true;
  p.liquid_factory = slosh_liquid_factory();
  return p;
}

bool names(const FieldViolations& v, const std::string& field) {
  for (const auto& f : v.list())
    if (f.field == field) return true;
  return false;
}

TEST(SloshLiquidValidation, AcceptsTheDefaults) {
  FieldViolations v;
  flex::validate(slosh_params(), v);
  EXPECT_TRUE(v.list().empty()) << (v.list().empty() ? "" : v.list()[0].field);
}

// Every bad value is reported with its field path (the proto's FlexLiquid.slosh) and its rule.
TEST(SloshLiquidValidation, NamesEachBadField) {
  flex::FlexParams p = slosh_params();
  auto& s = p.tanks[0].slosh;
  s.tank_radius = 0;
  s.fill_fraction = 1;
  s.density = -1;
  s.viscosity = NAN;
  s.cells_per_radius = 2;
  s.cfl = 0.7;
  FieldViolations v;
  flex::validate(p, v);
  for (const char* f : {"tank_radius", "fill_fraction", "density", "viscosity", "cells_per_radius", "cfl"})
    EXPECT_TRUE(names(v, std::string("tanks[0].liquid.slosh.") + f)) << f;
  EXPECT_FALSE(names(v, "tanks[1].liquid.slosh.cfl"));
}

TEST(SloshLiquidValidation, NeedsTheFactory) {
  flex::FlexParams p = slosh_params();
  p.liquid_factory = nullptr;
  FieldViolations v;
  flex::validate(p, v);
  EXPECT_TRUE(names(v, "tanks[0].liquid.model"));
}

}  // namespace
}  // namespace fsdyn::couple
