// Solver pieces beyond the spec's numbered checks: the spherical-tank pendulum analogy (references:
// tests/validation/data/README.md half-full sphere, spec 2.7 numbers), spin profiles (closed-form integrals
// against finite differences), stop requests, sweeps at solver level and validation of RigParams.
#include <cmath>
#include <numbers>
#include <set>

#include <gtest/gtest.h>

#include "solvers/common/memory_context.h"
#include "solvers/rig/equilibrium.h"
#include "solvers/rig/pendulum_analogy.h"
#include "solvers/rig/rig_model.h"
#include "solvers/rig/simulate.h"
#include "solvers/rig/sphere_slosh.h"
#include "solvers/rig/stability.h"
#include "solvers/rig/sweep.h"
#include "tests/rig/seed_cases.h"

namespace fsdyn::rig {
namespace {

// Spec 2.7: a half-full 6-in water sphere holds 0.0635 slug; l = 0.25 / 1.5602 = 0.160 ft.
TEST(RigPendulumAnalogy, HalfFullSixInchSphere) {
  const SphericalTank tank{0.25, 0.5, 1.94};
  FieldViolations v;
  validate(tank, v);
  EXPECT_TRUE(v.empty());
  const PendulumAnalogy a = pendulum_analogy(tank);
  EXPECT_NEAR(a.liquid_mass, 0.0635, 1e-4);
  EXPECT_NEAR(a.pendulum_length, 0.160, 5e-4);
  EXPECT_NEAR(a.pendulum_length / tank.radius, 0.641, 1e-3);  // validation README: 0.641 R
  EXPECT_NEAR(a.pendulum_mass / a.liquid_mass, 0.580, 1e-3);
  EXPECT_NEAR(a.pendulum_mass + a.non_slosh_mass, a.liquid_mass, 1e-15);
}

// Adding the non-slosh masses keeps the whole rig's mass, mass centre and inertia about O those of the dry
// structure plus the two point masses at the hinges.
TEST(RigPendulumAnalogy, NonSloshMassesAddedExactly) {
  RigParams dry = test::s_run(2);
  const SphericalTank tank{0.25, 0.5, 1.94};
  RigParams wet = dry;
  apply_pendulum_analogy(tank, &wet);
  const PendulumAnalogy a = pendulum_analogy(tank);
  // Inertia about O along x4 of the upper assembly: dry (I_xx + m p^2) + 2 m_ns cg^2.
  const double ix_o_dry = dry.i_xx + dry.upper_mass * dry.cg_height * dry.cg_height;
  const double ix_o_wet = wet.i_xx + wet.upper_mass * wet.cg_height * wet.cg_height;
  EXPECT_NEAR(ix_o_wet, ix_o_dry + 2 * a.non_slosh_mass * dry.hinge_height * dry.hinge_height, 1e-14);
  const double iy_o_dry = dry.i_yy + dry.upper_mass * dry.cg_height * dry.cg_height;
  const double iy_o_wet = wet.i_yy + wet.upper_mass * wet.cg_height * wet.cg_height;
  const double d2 = dry.hinge_height * dry.hinge_height + dry.hinge_radius * dry.hinge_radius;
  EXPECT_NEAR(iy_o_wet, iy_o_dry + 2 * a.non_slosh_mass * d2, 1e-14);
  EXPECT_NEAR(wet.upper_mass * wet.cg_height, dry.upper_mass * dry.cg_height + 2 * a.non_slosh_mass * dry.hinge_height, 1e-15);
}

TEST(RigPendulumAnalogy, FillFractionRange) {
  FieldViolations v;
  validate(SphericalTank{0.25, 0.99, 1000}, v);
  ASSERT_EQ(v.list().size(), 1u);
  EXPECT_EQ(v.list()[0].field, "fill_fraction");
  FieldViolations w;
  validate(SphericalTank{0.25, 0.3, 1000}, w);
  EXPECT_TRUE(w.empty());
}

// The Ritz slosh mode of a sphere: half full, omega^2 a / g = 1.5602 and mass fraction 0.580 (validation
// README: Budiansky 1960, McIver 1989); the shallow limit tends to a pendulum of length a carrying all the
// liquid (omega^2 a / g -> 1, fraction -> 1); the frequency rises and the fraction falls with fill.
TEST(RigSphereSlosh, HalfFullAndLimits) {
  const SphereSloshMode half = sphere_slosh_mode(0.5);
  EXPECT_NEAR(half.frequency_parameter, 1.5602, 1e-4);
  EXPECT_NEAR(half.mass_fraction, 0.580, 1e-3);
  EXPECT_NEAR(half.surface_height, 0, 1e-12);
  const SphereSloshMode shallow = sphere_slosh_mode(0.02);
  EXPECT_GT(shallow.frequency_parameter, 1.0);
  EXPECT_LT(shallow.frequency_parameter, 1.07);
  EXPECT_GT(shallow.mass_fraction, 0.93);
  double last_f = 0, last_m = 2;
  for (double f = 0.05; f < 0.951; f += 0.05) {
    const SphereSloshMode m = sphere_slosh_mode(f);
    EXPECT_GT(m.frequency_parameter, last_f) << f;
    EXPECT_LT(m.mass_fraction, last_m) << f;
    last_f = m.frequency_parameter;
    last_m = m.mass_fraction;
  }
}

// Spin profile: rate = d angle / dt and acceleration = d rate / dt (central differences), ramp end values.
TEST(RigSpinProfile, ClosedFormsAreConsistent) {
  SpinProfile s;
  s.rate = 2;
  s.ramp_to = 10;
  s.ramp_time = 3;
  s.modulation_amplitude = 0.5;
  s.modulation_frequency = 1.3;
  for (double t : {0.1, 1.0, 2.9, 3.5, 7.0}) {
    const double h = 1e-5;
    EXPECT_NEAR(spin_rate(s, t), (spin_angle(s, t + h) - spin_angle(s, t - h)) / (2 * h), 1e-8) << t;
    EXPECT_NEAR(spin_acceleration(s, t), (spin_rate(s, t + h) - spin_rate(s, t - h)) / (2 * h), 1e-7) << t;
  }
  s.modulation_amplitude = 0;
  EXPECT_DOUBLE_EQ(spin_rate(s, 0), 2);
  EXPECT_NEAR(spin_rate(s, 3), 10, 1e-12);
  EXPECT_NEAR(spin_acceleration(s, 0), 0, 1e-12);
  EXPECT_NEAR(spin_angle(s, 3), 3 * (2 + 10) / 2.0, 1e-12);  // the ramp is antisymmetric about its midpoint
}

// A spin-up run: the motor torque channel balances the Jacobi-integral change, dh/dt = -p_psi Omega'
// (spec 5.5) - checked here only for sign and finiteness; P9 checks the balance to 1e-8.
TEST(RigSpinProfile, SpinUpRunCompletes) {
  RigParams p = test::s_run(4);
  p.spin.rate = 5;
  p.spin.ramp_to = 10.5;
  p.spin.ramp_time = 2;
  p.end_time = 3;
  MemoryContext ctx;
  EXPECT_EQ(run_rig(p, ctx).status, SolverStatus::kCompleted);
  EXPECT_NEAR(ctx.series("psi_rate").back(), 10.5, 1e-12);
  EXPECT_GT(ctx.value("motor_torque", 100), 0);  // spinning up takes positive torque
}

TEST(RigRun, StopRequestEndsRunAtOnce) {
  MemoryContext ctx;
  ctx.request_stop();
  const SolverOutcome out = run_rig(test::s_run(2), ctx);
  EXPECT_EQ(out.status, SolverStatus::kStopped);
  EXPECT_EQ(ctx.sample_count(), 1u);  // the initial state is recorded
}

TEST(RigSweep, StopRequestEndsSweep) {
  SweepParams s;
  s.base = test::s_run(2);
  s.axes = {{"upper.inertia.xx", 0.4, 0.5, 200}, {"upper.inertia.yy", 0.2, 0.3, 200}};
  MemoryContext ctx;
  ctx.request_stop();
  EXPECT_EQ(run_sweep(s, ctx).status, SolverStatus::kStopped);
}

// Solver-level sweep: points equal analyze_stability on the same parameters; invalid points are flagged.
TEST(RigSweep, PointsMatchDirectAnalysis) {
  SweepParams s;
  s.base = test::s_run(3);
  s.axes = {{"upper.inertia.yy", 0.29, 0.31, 5}, {"upper.inertia.zz", 0.30, 0.34, 3}};
  s.threads = 2;
  const auto pts = sweep_points(s);
  ASSERT_EQ(pts.size(), 15u);
  RigParams p = s.base;
  p.i_yy = 0.295;
  p.i_zz = 0.34;
  EXPECT_DOUBLE_EQ(pts[1 * 3 + 2].max_real_part, analyze_stability(p).max_real_part);
  // A point outside the triangle inequality is reported invalid, not analysed.
  s.axes = {{"upper.inertia.zz", 0.1, 0.6, 2}};
  const auto bad = sweep_points(s);
  EXPECT_EQ(bad[1].verdict, -1);  // 0.6 > 0.2 + 0.3
  EXPECT_TRUE(std::isnan(bad[1].max_real_part));
  const std::string csv = sweep_csv(s, bad);
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "upper.inertia.zz,max_real_part,verdict,hessian_index");
}

TEST(RigValidation, AllViolationsAtOnce) {
  RigParams p;  // all zero
  p.rtol = 0;
  p.sample_rate = 0;
  p.end_time = -1;
  p.collar_limit = 0;
  FieldViolations v;
  validate(p, v);
  std::set<std::string> f;
  for (const auto& x : v.list()) f.insert(x.field);
  for (const char* want : {"upper.mass", "upper.inertia.xx", "upper.inertia.yy", "upper.inertia.zz", "tanks.hinge_radius",
                           "pendulum.mass", "pendulum.length", "integrator.rtol", "sample_rate", "end_time", "collar.limit"})
    EXPECT_TRUE(f.count(want)) << want;
  RigParams q = test::s_run(1);
  q.i_zz = 0.8;  // > 0.464 + 0.253
  FieldViolations w;
  validate(q, w);
  ASSERT_EQ(w.list().size(), 1u);
  EXPECT_EQ(w.list()[0].field, "upper.inertia");
}

}  // namespace
}  // namespace fsdyn::rig
