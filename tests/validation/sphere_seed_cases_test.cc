// Fast versions of the seed reproductions and analytic steady states of spec 7.2 / 7.4 (label validation):
// every seed sphere case at 8 cells per radius (the spec's targets are stated for 16 and 32; the full
// versions are in sphere_seed_cases_long.cc), glycerin, g = 9.81. References:
//   - steady states: the analytic paraboloid of spec 6.1 (SteadyParaboloid, checked against the spec's table
//     in sphere_analytic_references_test.cc), read on the same path 2 cells inside the wall as the solver
//     (`steady_h_inside.*` summaries; spec 9 item 14), and the spec's wall values for h_wall;
//   - A7: the zero-gravity cylinder radius r_c / R = sqrt(1 - f^(2/3)) = 0.6083 (spec 6.2);
//   - transients: the qualitative targets of spec 7.4 made numeric (overshoot, rise and settling times).
// Tolerances: the spec's where it states one; where 8 cells per radius is too coarse for the spec's 16-cell
// figure the measured value and the tolerance used are printed and documented in docs/slosh_tanks.md.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <memory>
#include <tuple>

#include "solvers/slosh/slosh_solver.h"
#include "solvers/slosh/tank/steady_paraboloid.h"
#include "tests/slosh/tank/seed_cases.h"

namespace fsdyn::slosh {
namespace {
using namespace seed;

struct Run {
  MemoryContext ctx;
  SolverOutcome out = SolverOutcome::completed(0, 0);
  std::size_t last() const { return ctx.sample_count() - 1; }
  double final_value(const std::string& n) const { return ctx.value(n, last()); }
  double steady(const std::string& sensor) const { return ctx.summary("steady_h_inside." + sensor).number; }
  double max_volume_error() const { return ctx.summary("max_volume_error").number; }
};

std::unique_ptr<Run> run(const TankRunSpec& s) {
  auto r = std::make_unique<Run>();
  r->out = run_tank(s, r->ctx);
  return r;
}

// R-H1 / A3: capped spin-up of the H1 sphere at 60 rpm about its centre. The surface overshoots (the
// liquid's inertia carries the wall rise past equilibrium, spec 5.2), then settles on the paraboloid.
TEST(SeedReproduction, RH1CappedSpinUpOvershootsAndSettlesOnTheParaboloid) {
  const auto r = run(h1(8, 3.0));
  ASSERT_EQ(r->out.status, SolverStatus::kCompleted) << r->out.message;
  const auto t = r->ctx.times();
  const auto h = r->ctx.series("h_inside.inboard");
  const double steady = r->steady("inboard");
  const double omega = 2 * kPi;
  const double t_peak = first_maximum_time(t, h);
  const double t_settle = settling_time(t, h, 0.002);
  std::printf("R-H1 (8 cells/R): h_inside %.4f / %.4f / %.4f vs %.4f; h_wall %.4f vs +0.0640; overshoot %.4f R; "
              "first maximum tau %.2f; settled (0.002 R) tau %.1f; surface deviation %.4f R; volume error %.1e\n",
              r->final_value("h_inside.inboard"), r->final_value("h_inside.tangential"),
              r->final_value("h_inside.outboard"), steady, r->final_value("h_wall.inboard"), overshoot(h),
              t_peak * omega, t_settle * omega, r->final_value("paraboloid_deviation_max"), r->max_volume_error());
  for (const char* n : {"h_inside.inboard", "h_inside.tangential", "h_inside.outboard"})
    EXPECT_NEAR(r->final_value(n), steady, 0.002) << n;
  // Spec A3: max surface error <= 0.01 R (stated at 16 cells/R; met here at 8).
  EXPECT_LT(r->final_value("paraboloid_deviation_max"), 0.01);
  // The wall reading carries the 90-degree contact-angle bias of O(dx) (spec 9 item 14): 0.125 R cells.
  EXPECT_NEAR(r->final_value("h_wall.inboard"), 0.0640, 0.015);
  // Overshoot then reversal: the capped start overshoots by more than the gradual spin-ups' 0.003 R bound.
  EXPECT_GT(overshoot(h), 0.005);
  // Equilibrium (within 0.002 R) by tau = 16 +- 4 (spec R-H1): we require by tau 20.
  EXPECT_LT(t_settle * omega, 20.0);
  EXPECT_LT(r->max_volume_error(), 1e-8);
}

// R-H2: H1 with "kerosene" (nu / 103): the same final state (+-0.01), reached at least 2.5 times later than
// R-H1 (slowly damped oscillation; the spec's upper bound 6 is not kept, see below). Settling: the last time h_inside leaves a 0.002 R band about its final value.
TEST(SeedReproduction, RH2LowViscosityDampsSlowerThanRH1) {
  const auto k = run(h2(8, 6.0));
  const auto g = run(h1(8, 3.0));
  ASSERT_EQ(k->out.status, SolverStatus::kCompleted) << k->out.message;
  ASSERT_EQ(g->out.status, SolverStatus::kCompleted) << g->out.message;
  const auto hk = k->ctx.series("h_inside.inboard"), hg = g->ctx.series("h_inside.inboard");
  const double tk = settling_time(k->ctx.times(), hk, 0.002), tg = settling_time(g->ctx.times(), hg, 0.002);
  std::printf("R-H2 (8 cells/R): final %.4f vs %.4f; settled (0.002 R) at t %.2f s vs R-H1 %.2f s: ratio %.1f; "
              "volume error %.1e\n",
              k->final_value("h_inside.inboard"), k->steady("inboard"), tk, tg, tk / tg, k->max_volume_error());
  EXPECT_NEAR(k->final_value("h_inside.inboard"), k->steady("inboard"), 0.01);
  // The spec's 2.5-6 x is the seed's coarse-grid ratio; refined, H1 settles sooner and H2 later (ratio 4.2 at
  // 8 cells per radius, 14.8 at 16: docs/slosh_tanks.md, decision R-H2), so only the lower bound is checked.
  EXPECT_GE(tk / tg, 2.5);
  EXPECT_LT(k->max_volume_error(), 1e-8);
}

// R-H3: gradual spin-up (the half-cosine ramp over tau 0..5): monotone rise, overshoot <= 0.003 R, final
// within 0.005 of the paraboloid. R-H4: impulsive spin-up: no (capped-like) overshoot and 95 % of the final
// rise earlier than R-H3.
TEST(SeedReproduction, RH3GradualAndRH4ImpulsiveSpinUpsRiseWithoutOvershoot) {
  const auto g = run(h3(8, 2.5));
  const auto i = run(h4(8, 2.5));
  ASSERT_EQ(g->out.status, SolverStatus::kCompleted) << g->out.message;
  ASSERT_EQ(i->out.status, SolverStatus::kCompleted) << i->out.message;
  const auto hg = g->ctx.series("h_inside.inboard"), hi = i->ctx.series("h_inside.inboard");
  const double t95g = rise_time(g->ctx.times(), hg, 0.95), t95i = rise_time(i->ctx.times(), hi, 0.95);
  std::printf("R-H3 (8 cells/R): final %.4f vs %.4f, overshoot %.4f R, 95 %% rise t %.3f s; R-H4: final %.4f, "
              "overshoot %.4f R, 95 %% rise t %.3f s; volume errors %.1e / %.1e\n",
              g->final_value("h_inside.inboard"), g->steady("inboard"), overshoot(hg), t95g,
              i->final_value("h_inside.inboard"), overshoot(hi), t95i, g->max_volume_error(), i->max_volume_error());
  EXPECT_NEAR(g->final_value("h_inside.inboard"), g->steady("inboard"), 0.005);
  EXPECT_NEAR(i->final_value("h_inside.inboard"), i->steady("inboard"), 0.005);
  EXPECT_LE(overshoot(hg), 0.003);
  EXPECT_LE(overshoot(hi), 0.003);
  EXPECT_LT(t95i, t95g);
}

// R-H5 / A4: capped orbital spin-up, R 6.4 cm on a 12.8 cm arm at 30 rpm: h(0) -0.1121, h(180) +0.1430
// (+-0.01) and equilibrium by tau ~ 7.2 (+-2).
TEST(SeedReproduction, RH5CappedOrbitalReachesTheOffsetParaboloid) {
  const auto r = run(h5(8, 2.5));
  ASSERT_EQ(r->out.status, SolverStatus::kCompleted) << r->out.message;
  const double omega = kPi;
  const double t_in = settling_time(r->ctx.times(), r->ctx.series("h_inside.inboard"), 0.002);
  const double t_out = settling_time(r->ctx.times(), r->ctx.series("h_inside.outboard"), 0.002);
  std::printf("R-H5 (8 cells/R): h_wall %.4f / %.4f vs -0.1121 / +0.1430; h_inside %.4f / %.4f vs %.4f / %.4f; "
              "settled tau %.1f / %.1f; volume error %.1e\n",
              r->final_value("h_wall.inboard"), r->final_value("h_wall.outboard"), r->final_value("h_inside.inboard"),
              r->final_value("h_inside.outboard"), r->steady("inboard"), r->steady("outboard"), t_in * omega,
              t_out * omega, r->max_volume_error());
  EXPECT_NEAR(r->final_value("h_wall.inboard"), -0.1121, 0.01);
  EXPECT_NEAR(r->final_value("h_wall.outboard"), 0.1430, 0.01);
  EXPECT_NEAR(r->final_value("h_inside.inboard"), r->steady("inboard"), 0.003);
  EXPECT_NEAR(r->final_value("h_inside.outboard"), r->steady("outboard"), 0.003);
  EXPECT_LT(std::max(t_in, t_out) * omega, 7.2 + 2);
  EXPECT_LT(r->max_volume_error(), 1e-8);
}

// R-I1 / A5: strong orbital field (Omega^2 R / g = 2.84): the surface climbs almost to the top outboard and
// almost to the bottom inboard; final -0.9930 / +0.9729 (+-0.02).
TEST(SeedReproduction, RI1StrongOrbitalFieldClimbsNearlyToThePoles) {
  const auto r = run(i1(8, 1.2));
  ASSERT_EQ(r->out.status, SolverStatus::kCompleted) << r->out.message;
  std::printf("R-I1 (8 cells/R): h_wall %.4f / %.4f vs -0.9930 / +0.9729; h_inside %.4f / %.4f vs %.4f / %.4f; "
              "volume error %.1e\n",
              r->final_value("h_wall.inboard"), r->final_value("h_wall.outboard"), r->final_value("h_inside.inboard"),
              r->final_value("h_inside.outboard"), r->steady("inboard"), r->steady("outboard"), r->max_volume_error());
  EXPECT_NEAR(r->final_value("h_wall.inboard"), -0.9930, 0.02);
  EXPECT_NEAR(r->final_value("h_wall.outboard"), 0.9729, 0.02);
  EXPECT_NEAR(r->final_value("h_inside.inboard"), r->steady("inboard"), 0.01);
  EXPECT_NEAR(r->final_value("h_inside.outboard"), r->steady("outboard"), 0.01);
  // Volume (spec A2, 1e-8): 1.5e-3 was lost by clipping in cut cells before the VOF cut-cell fix; 4.1e-12 now.
  EXPECT_LT(r->max_volume_error(), 1e-8);
}

// R-I2 / R-I3 (A4 rig case): the seed's gradual orbital spin-ups to 30 and 60 rpm, the ramp of spec 7.4
// from t = 1 s over 1.5 s. Steady h/r within 0.01 of spec 6.1 (30 rpm -0.2277 / +0.2596, 60 rpm
// -0.6990 / +0.7174); the surface does not move before the ramp starts and lags the spin rate.
TEST(SeedReproduction, RI2AndRI3GradualOrbitalSpinUps) {
  for (const auto& [rpm, in, out] : {std::tuple{30.0, -0.2277, 0.2596}, std::tuple{60.0, -0.6990, 0.7174}}) {
    const auto r = run(i23(rpm, 8, 3.0));
    ASSERT_EQ(r->out.status, SolverStatus::kCompleted) << r->out.message;
    const auto t = r->ctx.times();
    const auto h = r->ctx.series("h_inside.outboard");
    const double t_half = rise_time(t, h, 0.5);
    double before = 0;
    for (std::size_t i = 0; i < t.size() && t[i] <= 1.0; ++i) before = std::max(before, std::abs(h[i]));
    std::printf("R-I%d (8 cells/R, %.0f rpm): h_wall %.4f / %.4f vs %.4f / %.4f; h_inside %.4f / %.4f vs %.4f / %.4f; "
                "max |h| before the ramp %.1e; half rise at t %.3f s (spin rate half at 1.75 s); volume error %.1e\n",
                rpm == 30 ? 2 : 3, rpm, r->final_value("h_wall.inboard"), r->final_value("h_wall.outboard"), in, out,
                r->final_value("h_inside.inboard"), r->final_value("h_inside.outboard"), r->steady("inboard"),
                r->steady("outboard"), before, t_half, r->max_volume_error());
    EXPECT_NEAR(r->final_value("h_wall.inboard"), in, 0.01) << rpm;
    EXPECT_NEAR(r->final_value("h_wall.outboard"), out, 0.01) << rpm;
    EXPECT_NEAR(r->final_value("h_inside.inboard"), r->steady("inboard"), 0.01) << rpm;
    EXPECT_NEAR(r->final_value("h_inside.outboard"), r->steady("outboard"), 0.01) << rpm;
    EXPECT_LT(before, 1e-6) << rpm;
    // The surface lags the speed transient (spec 5.4) but follows it within the ramp.
    EXPECT_GT(t_half, 1.75) << rpm;
    EXPECT_LT(t_half, 2.5) << rpm;
    EXPECT_LT(r->max_volume_error(), 1e-8) << rpm;
  }
}

// A7: zero gravity, spin about the centre (no surface tension: infinite Weber number): the liquid forms a
// shell outside a cylinder coaxial with the spin axis of radius r_c = sqrt(1 - f^(2/3)) R = 0.6083 R
// (spec 6.2), within 0.01 R (spec 7.2). Measured as the gas length along the 16 horizontal rays from the
// axis next to the equatorial plane (a height function: sum of (1 - c) open dx), corrected for the ray's
// offset dx/2 from the axis.
TEST(SeedReproduction, A7ZeroGravitySpinFormsTheCoaxialCylinder) {
  TankRunSpec s = h1(8, 2.0);
  s.shape = TankShape::sphere(0.0741);
  s.spin_up.gravity = 0;
  const SloshParams p = make_tank_params(s);
  SloshSolver solver(p);
  while (solver.time() < s.end_time * (1 - 1e-12)) ASSERT_TRUE(solver.step(s.end_time - solver.time()));
  const FlowGrid& g = solver.grid();
  const auto& c = solver.volume_fraction();
  const int nx = g.n(0), ny = g.n(1), nz = g.n(2);
  const double h = g.h(0), R = 0.0741;
  double sum = 0, sum2 = 0;
  int rays = 0;
  for (int k : {nz / 2 - 1, nz / 2})
    for (int side : {nx / 2 - 1, nx / 2})
      for (int dir = 0; dir < 4; ++dir) {
        double gas = 0;
        for (int m = 0; m < nx / 2; ++m) {
          int i = 0, j = 0;
          switch (dir) {
            case 0: i = nx / 2 + m; j = side; break;
            case 1: i = nx / 2 - 1 - m; j = side; break;
            case 2: j = ny / 2 + m; i = side; break;
            default: j = ny / 2 - 1 - m; i = side; break;
          }
          const std::size_t q = g.cell(i, j, k);
          gas += (1 - c[q]) * g.open(q) * h;
        }
        const double rc = std::sqrt(gas * gas + 0.25 * h * h) / R;
        sum += rc;
        sum2 += rc * rc;
        ++rays;
      }
  const double mean = sum / rays, spread = std::sqrt(std::max(0.0, sum2 / rays - mean * mean));
  const double reference = zero_gravity_interface_radius(0.5);
  const double ke = solver.diagnostics().kinetic_energy;
  std::printf("A7 (8 cells/R, t = 2 s): r_c / R = %.4f (spread %.4f over %d rays) vs %.4f; relative KE %.2e J; "
              "volume error %.1e\n",
              mean, spread, rays, reference, ke, solver.diagnostics().volume_error);
  EXPECT_NEAR(mean, reference, 0.01);
  EXPECT_LT(spread, 0.01);
  EXPECT_LT(std::abs(solver.diagnostics().volume_error), 1e-8);
}

}  // namespace
}  // namespace fsdyn::slosh
