// The rigid SATELL rig with CFD tanks (docs/rig_cfd.md): fast physics checks on coarse grids (8 cells per
// radius, under a second of physical time each): the very viscous liquid against the rigid rig, the
// coupling's convergence, the liquid's slosh frequencies and the early rig motion against the
// pendulum-analogy rig. The grid-converged versions are in rig_cfd_long_test.cc.
#include <cmath>
#include <cstdio>
#include <vector>

#include <gtest/gtest.h>

#include "solvers/common/memory_context.h"
#include "solvers/couple/rig_cfd.h"
#include "solvers/couple/rig_cfd_cases.h"
#include "solvers/couple/rig_cfd_equivalents.h"
#include "solvers/rig/simulate.h"
#include "tests/couple/rig_cfd_signals.h"
#include "tests/couple/rig_cfd_reference.h"

namespace fsdyn::couple {
namespace {

using testing::interpolate;

TEST(RigCfdValidation, VeryViscousLiquidMovesAsTheRigidRig) {
  // Frozen limit through the whole coupling (flow, wall loads, split, sub-iterations): a liquid of
  // 20 Pa s (20 000 x water) barely moves relative to its tank, so the rig must follow the rigid rig with the
  // liquid's mass properties at the release (rig::run_rig, an independent formulation). Tolerance 0.03 rad
  // over 0.5 s (lambda1 moves by 0.05 rad). WEAK: measured 0.022 rad, far above the 2e-6 of the frozen
  // option (rig_cfd_test.cc) and the 0.003 of water against the pendulum rig; with a viscous liquid the
  // wall load is dominated by the solver's first-order wall shear (mu u_t / d, slosh wall_sensor.h), the
  // suspected cause (docs/rig_cfd.md "Open").
  RigCfdParams p = s2_cfd_rig(8);
  p.tank.liquid.viscosity = 20;
  p.settle_time = 0.2;
  p.end_time = 0.5;
  RigCfdSolver solver(p);
  ASSERT_TRUE(solver.settle());
  RigidMass liquid;
  for (const TankLiquid& t : solver.tanks()) liquid += t.rigid_mass();
  rig::RigParams rp;
  ASSERT_TRUE(frozen_rig(p, liquid, &rp, 1e-3));
  rp.sample_rate = 100;
  const testing::RigSeries ref = testing::run_rig_series(rp);
  double worst = 0, moved = 0;
  while (solver.state().t < p.end_time - 1e-9) {
    ASSERT_TRUE(solver.step()) << solver.failure();
    const double t = solver.state().t;
    worst = std::max({worst, std::abs(solver.state().q[1] - interpolate(ref.t, ref.series.at("lambda1"), t)),
                      std::abs(solver.state().q[2] - interpolate(ref.t, ref.series.at("lambda2"), t))});
    moved = std::max(moved, std::abs(solver.state().q[1] - p.lambda1));
  }
  std::printf("viscous liquid vs rigid rig: max |d lambda| = %.3e rad (lambda1 moved %.3f rad)\n", worst, moved);
  EXPECT_LT(worst, 0.03);
  EXPECT_GT(moved, 0.04);
}

TEST(RigCfdValidation, SubIterationsConvergeEveryStep) {
  // The implicit scheme (docs/rig_cfd.md "Scheme"): every step's exchanged moment converges below the
  // tolerance 1e-4 within max_iterations, and the residual falls from the first pass to the last.
  RigCfdParams p = s2_cfd_rig(8);
  p.settle_time = 0.3;
  p.end_time = 0.3;
  RigCfdSolver solver(p);
  ASSERT_TRUE(solver.settle());
  int steps = 0, passes = 0, max_passes = 0;
  double first = 0, last = 0;
  while (solver.state().t < p.end_time - 1e-9) {
    ASSERT_TRUE(solver.step()) << solver.failure();
    const CouplingReport& r = solver.last_report();
    EXPECT_TRUE(r.converged) << "t = " << solver.state().t;
    EXPECT_LE(r.residuals.back(), p.tolerance);
    ++steps;
    passes += r.iterations;
    max_passes = std::max(max_passes, r.iterations);
    first += r.residuals.front();
    last += r.residuals.back();
  }
  std::printf("%d steps: mean passes %.2f, max %d; mean residual first pass %.2e, last %.2e\n", steps,
              double(passes) / steps, max_passes, first / steps, last / steps);
  EXPECT_LE(double(passes) / steps, 5.0);
  EXPECT_LT(last, 0.2 * first);
}

TEST(RigCfdValidation, SettlingSloshFrequenciesMatchThePendulumAnalogy) {
  // While the rig is held (lambda = 0, 10.5 rad/s), the liquid released from its plane surface sloshes in
  // both tanks alike: radially (mass centre x, the pendulums' mode 3, theta1 = -theta2) and tangentially
  // (y, mode 2, phi1 = -phi2). Reference: the same modes of the pendulum-analogy rig (lambda1 = 1.5602,
  // m_p = 0.580 m_liquid), which do not tilt the rig (docs/reference/rigid-pendulum.md 1.6). Tolerance 12 %
  // at 8 cells per radius (measured: docs/rig_cfd.md "Checks"; the long test asserts the finer grids).
  RigCfdParams p = s2_cfd_rig(8);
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
  const double w_radial = testing::crossing_frequency(t, cx), w_tangential = testing::crossing_frequency(t, cy);
  std::printf("slosh frequencies (rad/s): radial CFD %.3f pendulum %.3f; tangential CFD %.3f pendulum %.3f\n",
              w_radial, ref.radial, w_tangential, ref.tangential);
  EXPECT_NEAR(w_radial / ref.radial, 1.0, 0.12);
  EXPECT_NEAR(w_tangential / ref.tangential, 1.0, 0.12);
}

TEST(RigCfdValidation, EarlyNutationFollowsThePendulumRig) {
  // The first 0.6 s after the release (S2, lambda from 0.05 rad): the coupled rig against the rig with the
  // pendulum analogy (rig::run_rig). Tolerance 0.01 rad (lambda moves by 0.07 rad; the liquid's slosh and
  // the analogy differ by ~10 % in frequency at this grid).
  RigCfdParams p = s2_cfd_rig(8);
  p.settle_time = 0.5;
  p.end_time = 0.6;
  RigCfdSolver solver(p);
  ASSERT_TRUE(solver.settle());
  rig::RigParams rp = pendulum_rig(p);
  rp.sample_rate = 100;
  const testing::RigSeries ref = testing::run_rig_series(rp);
  double worst = 0;
  while (solver.state().t < p.end_time - 1e-9) {
    ASSERT_TRUE(solver.step()) << solver.failure();
    const double tt = solver.state().t;
    worst = std::max({worst, std::abs(solver.state().q[1] - interpolate(ref.t, ref.series.at("lambda1"), tt)),
                      std::abs(solver.state().q[2] - interpolate(ref.t, ref.series.at("lambda2"), tt))});
  }
  std::printf("CFD rig vs pendulum rig over 0.6 s: max |d lambda| = %.4f rad\n", worst);
  EXPECT_LT(worst, 0.01);
}

}  // namespace
}  // namespace fsdyn::couple
