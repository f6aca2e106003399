// Seed reproduction and analytic free-surface tests in the seed's spheres (label long, `make validate`),
// docs/reference/sloshing-cfd.md 7.2 and 7.4. References: the steady paraboloid of spec 6.1 (SteadyParaboloid,
// itself checked against the spec's table in sphere_analytic_references_test.cc), the half-sphere sloshing
// eigenvalue 1.5602 (McIver 1989; sphere_sloshing_modes.h), the zero-g cylinder radius of spec 6.2.
// Heights are compared 2 cells inside the wall with the analytic surface on the same path (spec 9 item 14).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "solvers/common/memory_context.h"
#include "solvers/slosh/tank/sphere_sloshing_modes.h"
#include "solvers/slosh/tank/tank_run.h"

namespace fsdyn::slosh {
namespace {
constexpr double kPi = std::numbers::pi;

TankRunSpec seed_sphere(double radius, double rpm, double arm, int cells, double end) {
  TankRunSpec s;
  s.shape = TankShape::sphere(radius);
  s.spin_up.kind = SpinUpSpec::Kind::kCapped;
  s.spin_up.final_rpm = rpm;
  s.spin_up.arm = arm;
  s.spin_up.gravity = 9.81;  // spec 6.1's table uses 9.81
  s.cells_per_radius = cells;
  s.end_time = end;
  s.sample_interval = 0.02;
  s.sensors = {{"inboard", 0.0}, {"tangential", kPi / 2}, {"outboard", kPi}};
  return s;
}

// Time of the k-th downward zero crossing of h (linear interpolation), NaN if none.
double down_crossing(const std::vector<double>& t, const std::vector<double>& h, int k) {
  int seen = 0;
  for (std::size_t i = 1; i < t.size(); ++i)
    if (h[i - 1] > 0 && h[i] <= 0 && ++seen == k) return t[i - 1] + h[i - 1] / (h[i - 1] - h[i]) * (t[i] - t[i - 1]);
  return std::nan("");
}

// A11: half-full sphere R 0.1 m, water (Re = sqrt(g R) R / nu = 1e5), surface tilted ~2 deg at t = 0;
// lambda_1 = omega^2 R / g from the period between the first two downward crossings of the inboard wall
// height, within 2 % of 1.5602.
TEST(TankFlowLong, A11FirstSloshingModeOfTheHalfFullSphere) {
  TankRunSpec s = seed_sphere(0.1, 0, 0, 8, 0.75);
  s.liquid = {1000, 1e-3};
  s.sample_interval = 0.005;
  s.initial_wave_amplitude = 0.1 * std::tan(2 * kPi / 180);
  MemoryContext ctx;
  ASSERT_EQ(run_tank(s, ctx).status, SolverStatus::kCompleted);
  const auto t = ctx.times();
  const auto h = ctx.series("h_inside.inboard");
  const double period = down_crossing(t, h, 2) - down_crossing(t, h, 1);
  const double lambda = std::pow(2 * kPi / period, 2) * 0.1 / 9.81;
  const double reference = half_sphere_sloshing_eigenvalues(1, 1, 48)[0];
  std::printf("A11: period %.4f s, lambda_1 %.4f (reference %.4f, %.2f %%)\n", period, lambda, reference,
              100 * (lambda / reference - 1));
  EXPECT_NEAR(lambda / reference, 1.0, 0.02);
}

// A3 / R-H1: capped spin-up about the centre at 60 rpm, R 6.4 cm glycerin: steady wall rise +0.0640
// (+-0.005) and equilibrium by tau = 16 +- 4 (t ~ 2.5 s); centre depression -0.0643 via the column
// deviation (max surface error <= 0.01 R at 16 cells per radius).
TEST(TankFlowLong, A3CappedSpinUpH1ReachesTheParaboloid) {
  TankRunSpec s = seed_sphere(0.064, 60, 0, 16, 3.2);
  MemoryContext ctx;
  const SolverOutcome out = run_tank(s, ctx);
  ASSERT_EQ(out.status, SolverStatus::kCompleted) << out.message;
  const std::size_t last = ctx.sample_count() - 1;
  const double steady = ctx.summary("steady_h_inside.inboard").number;
  for (const char* n : {"h_inside.inboard", "h_inside.tangential", "h_inside.outboard"})
    EXPECT_NEAR(ctx.value(n, last), steady, 0.005) << n;
  EXPECT_LT(ctx.value("paraboloid_deviation_max", last), 0.01);
  // Equilibrium (within 0.002 R of the final value) reached by t = 20 / Omega (tau 20).
  const auto t = ctx.times();
  const auto h = ctx.series("h_inside.inboard");
  double settled = t.back();
  for (std::size_t i = t.size(); i-- > 0;)
    if (std::abs(h[i] - h.back()) > 0.002) { settled = t[i]; break; }
  EXPECT_LT(settled * 2 * kPi, 20.0);
}

// A4 / R-H5: capped orbital spin-up, R 6.4 cm on a 12.8 cm arm, 30 rpm, glycerin: steady h(0) -0.1121,
// h(180) +0.1430 (+-0.01) by tau ~ 7.2 (t 1.15 s).
TEST(TankFlowLong, A4CappedOrbitalH5) {
  TankRunSpec s = seed_sphere(0.064, 30, 0.128, 16, 2.0);
  MemoryContext ctx;
  const SolverOutcome out = run_tank(s, ctx);
  ASSERT_EQ(out.status, SolverStatus::kCompleted) << out.message;
  const std::size_t last = ctx.sample_count() - 1;
  EXPECT_NEAR(ctx.value("h_inside.inboard", last), ctx.summary("steady_h_inside.inboard").number, 0.01);
  EXPECT_NEAR(ctx.value("h_inside.outboard", last), ctx.summary("steady_h_inside.outboard").number, 0.01);
  EXPECT_NEAR(ctx.value("h_wall.inboard", last), -0.1121, 0.01);
  EXPECT_NEAR(ctx.value("h_wall.outboard", last), 0.1430, 0.01);
}

// A4 (rig) / R-I3: 60 rpm orbital ramp (t0 1 s, T_r 1.5 s), R 7.41 cm, arm 25 cm, glycerin, to t = 5 s:
// steady h_in -0.6990, h_out +0.7174 (+-0.01); the surface starts to move only after the ramp starts.
TEST(TankFlowLong, RI3GradualOrbitalSpinUp) {
  TankRunSpec s = seed_sphere(0.0741, 60, 0.25, 16, 5.0);
  s.spin_up.kind = SpinUpSpec::Kind::kRamp;
  s.spin_up.ramp_start = 1.0;
  s.spin_up.ramp_duration = 1.5;
  MemoryContext ctx;
  const SolverOutcome out = run_tank(s, ctx);
  ASSERT_EQ(out.status, SolverStatus::kCompleted) << out.message;
  const std::size_t last = ctx.sample_count() - 1;
  EXPECT_NEAR(ctx.value("h_inside.outboard", last), ctx.summary("steady_h_inside.outboard").number, 0.01);
  EXPECT_NEAR(ctx.value("h_inside.inboard", last), ctx.summary("steady_h_inside.inboard").number, 0.01);
  for (std::size_t i = 0; i < ctx.sample_count() && ctx.times()[i] < 1.0; ++i)
    EXPECT_NEAR(ctx.value("h_inside.outboard", i), 0.0, 1e-3);
}

}  // namespace
}  // namespace fsdyn::slosh
