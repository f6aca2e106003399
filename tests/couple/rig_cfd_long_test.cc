// The rigid SATELL rig with CFD tanks (docs/rig_cfd.md), grid-converged checks (label long, make validate):
// the slosh frequencies and the nutation frequency against the pendulum-analogy rig at 8, 12 and 16 cells
// per radius, the liquid's energy balance over a run, and the seed's outcomes: S2 (maximum axis) bounded,
// 3S (minimum axis) growing. Minutes to hours of CPU each; figures in docs/rig_cfd.md.
#include <cmath>
#include <cstdio>
#include <vector>

#include <gtest/gtest.h>

#include "solvers/common/memory_context.h"
#include "solvers/couple/rig_cfd.h"
#include "solvers/couple/rig_cfd_cases.h"
#include "solvers/couple/rig_cfd_equivalents.h"
#include "tests/couple/rig_cfd_reference.h"
#include "tests/couple/rig_cfd_signals.h"

namespace fsdyn::couple {
namespace {

class RigCfdGrid : public ::testing::TestWithParam<int> {};

TEST_P(RigCfdGrid, SloshFrequenciesAgainstThePendulumAnalogy) {
  // Held rig, as in the validation test; tolerance: 11 % (radial) and 6 % (tangential) at every grid.
  // Measured (rad/s), CFD radial / tangential: 8: 25.87 / 21.17, 12: 26.13 / 21.28, 16: 26.14 / 21.33 (grid
  // converged to 0.3 %); the analogy 28.91 / 22.36, so the analogy's radial mode is 9.6 % high
  // (docs/rig_cfd.md "Checks").
  RigCfdParams p = s2_cfd_rig(GetParam());
  p.settle_time = 1.5;
  RigCfdSolver solver(p);
  std::vector<double> t, cx, cy;
  ASSERT_TRUE(solver.settle([&](double tf) {
    const slosh::Diagnostics d = solver.tanks()[0].solver().diagnostics();
    t.push_back(tf);
    cx.push_back(d.mass_centre[0]);
    cy.push_back(d.mass_centre[1]);
  }));
  const testing::SymmetricModes ref = testing::pendulum_symmetric_modes(p);
  const double wr = testing::crossing_frequency(t, cx), wt = testing::crossing_frequency(t, cy);
  std::printf("%d cells/R: radial %.3f (pendulum %.3f), tangential %.3f (pendulum %.3f) rad/s\n", GetParam(), wr,
              ref.radial, wt, ref.tangential);
  EXPECT_NEAR(wr / ref.radial, 1.0, 0.11);
  EXPECT_NEAR(wt / ref.tangential, 1.0, 0.06);
}

TEST_P(RigCfdGrid, NutationFrequencyAndEnergyOfS2) {
  // S2 over 8 s after the release: the nutation frequency of lambda1 against the pendulum rig's (rig::run_rig
  // with the analogy), tolerance 5 % (measured at 8 cells/R: 1.6128 vs 1.6197 rad/s, -0.4 %); bounded
  // (|lambda| < 0.2 rad, the collar); the liquid's energy balance W_on_rig + dE_liquid + D. WEAK: it drifts
  // linearly (8 cells/R: -0.46 J over 8 s, as large as max |W| = 0.47 J), which is what a steady error dM_z of
  // the wall load's spin-axis moment gives (power Omega dM_z). Asserted: that equivalent error,
  // |imbalance| / (Omega T), below 5e-3 of the liquid's moment scale m g_eff a (measured 1.3e-3;
  // docs/rig_cfd.md "Energy").
  RigCfdParams p = s2_cfd_rig(GetParam());
  p.settle_time = 1.0;
  p.end_time = 8;
  RigCfdSolver solver(p);
  ASSERT_TRUE(solver.settle());
  std::vector<double> t, l1;
  double max_lambda = 0, max_work = 0;
  while (solver.state().t < p.end_time - 1e-9) {
    ASSERT_TRUE(solver.step()) << solver.failure();
    t.push_back(solver.state().t);
    l1.push_back(solver.state().q[1]);
    max_lambda = std::max({max_lambda, std::abs(solver.state().q[1]), std::abs(solver.state().q[2])});
    max_work = std::max(max_work, std::abs(solver.ledger().work_on_rig));
  }
  rig::RigParams rp = pendulum_rig(p);
  const testing::RigSeries ref = testing::run_rig_series(rp);
  const double w_cfd = testing::crossing_frequency(t, l1), w_pend = testing::crossing_frequency(ref.t, ref.series.at("lambda1"));
  std::printf("%d cells/R: nutation %.4f rad/s (pendulum rig %.4f), max |lambda| %.4f, energy imbalance %.4e J "
              "(max |W| %.4e J), cpu liquid %.1f s rig %.2f s\n",
              GetParam(), w_cfd, w_pend, max_lambda, solver.ledger().imbalance(), max_work,
              solver.cpu_liquid_seconds(), solver.cpu_rig_seconds());
  EXPECT_NEAR(w_cfd / w_pend, 1.0, 0.05);
  EXPECT_LT(max_lambda, 0.2);
  double liquid_mass = 0;
  for (const TankLiquid& tank : solver.tanks()) liquid_mass += tank.liquid_mass();
  const double scale = liquid_mass * std::hypot(p.gravity, p.spin.rate * p.spin.rate * p.tank_arm) * p.tank.shape.radius();
  const double equivalent_moment_error = std::abs(solver.ledger().imbalance()) / (p.spin.rate * p.end_time);
  std::printf("equivalent spin-axis moment error %.3e N m = %.2e of m g_eff a\n", equivalent_moment_error,
              equivalent_moment_error / scale);
  EXPECT_LT(equivalent_moment_error, 5e-3 * scale);
}

INSTANTIATE_TEST_SUITE_P(CellsPerRadius, RigCfdGrid, ::testing::Values(8, 12, 16));

TEST(RigCfdOutcome, MinimumAxisSpinGrows) {
  // 3S (docs/reference/rigid-pendulum.md 6.5: the pendulum model grows past 1.5 x its first 5-s envelope within
  // 40 s): with the CFD liquid the half-cone angle's 5-s envelope must grow too; the growth rate (the
  // energy-sink time constant) is printed for docs/rig_cfd.md.
  RigCfdParams p = s3_cfd_rig(8);
  p.settle_time = 1.0;
  p.end_time = 30;
  MemoryContext ctx;
  const SolverOutcome out = run_rig_cfd(p, ctx);
  ASSERT_EQ(out.status, SolverStatus::kCompleted) << out.message;
  const std::vector<double> t = ctx.times(), beta = ctx.series("beta");
  auto envelope = [&](double a, double b) {
    double m = 0;
    for (std::size_t i = 0; i < t.size(); ++i)
      if (t[i] >= a && t[i] < b) m = std::max(m, beta[i]);
    return m;
  };
  const double first = envelope(0, 5), last = envelope(25, 30);
  std::printf("3S with CFD liquid: beta envelope %.4f -> %.4f rad, growth rate %.4f 1/s\n", first, last,
              std::log(last / first) / 25);
  EXPECT_GT(last, 1.5 * first);
}

TEST(RigCfdOutcome, MaximumAxisSpinStaysBounded) {
  // S2 over 20 s: bounded below the collar, envelope not growing (last 5 s <= 1.2 x first 5 s).
  RigCfdParams p = s2_cfd_rig(8);
  p.settle_time = 1.0;
  p.end_time = 20;
  MemoryContext ctx;
  const SolverOutcome out = run_rig_cfd(p, ctx);
  ASSERT_EQ(out.status, SolverStatus::kCompleted) << out.message;
  const std::vector<double> t = ctx.times(), beta = ctx.series("beta");
  double first = 0, last = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] < 5) first = std::max(first, beta[i]);
    if (t[i] >= 15) last = std::max(last, beta[i]);
  }
  std::printf("S2 with CFD liquid: beta envelope %.4f -> %.4f rad\n", first, last);
  EXPECT_LT(ctx.summary("max_beta").number, 0.2);
  EXPECT_LE(last, 1.2 * first);
}

}  // namespace
}  // namespace fsdyn::couple
