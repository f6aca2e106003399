// Full-resolution validations (label `long`, `make validate`): lid-driven cavity on 128^2 at Re 100 and
// 1000 against Ghia et al. (1982) with the tolerances of tests/validation/data/README.md (0.01 and 0.02), and
// the dam break on 40, 80 and 160 cells per 4a showing grid convergence of the front (spec 7.3 B3 criterion:
// difference between the two finest grids < 3 % at T = 2) and Martin & Moyce agreement on the finest.
#include <gtest/gtest.h>

#include <algorithm>

#include "solvers/common/memory_context.h"
#include "tests/validation/dam_break.h"
#include "tests/validation/ghia.h"
#include "tests/validation/linear_tank.h"

namespace fsdyn::slosh {
namespace {

void cavity_check(double re, int column, double tol, double end_time) {
  SloshParams p = testing::cavity(128, re);
  p.end_time = end_time;
  p.sample_interval = 1;
  p.steady_tolerance = 1e-5;
  SloshSolver s(p);
  MemoryContext ctx;
  ASSERT_EQ(s.run(ctx).status, SolverStatus::kCompleted);
  double eu = 0;
  for (auto [y, ref] : testing::read_csv_columns(FSDYN_VALIDATION_DATA_DIR "/ghia_1982_u_vertical_centerline.csv", column))
    eu = std::max(eu, std::abs(testing::cavity_u_centreline(s, y) - ref));
  EXPECT_LT(eu, tol) << "Re " << re;
  std::printf("cavity Re %g: max |u - u_Ghia| = %.4f at t = %g\n", re, eu, s.time());
  if (re == 100) {
    double ev = 0;
    for (auto [x, ref] : testing::read_csv_columns(FSDYN_VALIDATION_DATA_DIR "/ghia_1982_v_horizontal_centerline_re100.csv", 1))
      ev = std::max(ev, std::abs(testing::cavity_v_centreline(s, x) - ref));
    EXPECT_LT(ev, tol);
    std::printf("cavity Re 100: max |v - v_Ghia| = %.4f\n", ev);
  }
}

TEST(Long, CavityRe100On128) { cavity_check(100, 1, 0.01, 40); }
TEST(Long, CavityRe1000On128) { cavity_check(1000, 3, 0.02, 80); }

// A9 at the spec's tolerance (spec 7.2: max error <= 5 % of the max amplitude, 0 < t <= 6 s) on 128 x 96:
// antisymmetric part of the wall elevations against the modal solution (see rectangular_tank_sloshing_test.cc).
TEST(Long, ForcedTankOn128MeetsSpecTolerance) {
  auto p = testing::water_tank(1, 0.75, 0.5, 128, 96);
  const double w = 0.5 * testing::tank_omega(1, 1, 0.5), A = 0.01;
  p.motion.acceleration[0] = ScalarProfile::sine(A * 9.81, w);
  p.max_dt = 0.0025;
  SloshSolver s(p);
  const double xl = 0.5 / 128, xr = 1 - 0.5 / 128;
  double err = 0, amp = 0;
  while (s.time() < 6.0 - 1e-9) {
    ASSERT_TRUE(s.step(6.0 - s.time()));
    const double el = s.surface_height(xl, 0) - 0.5, er = s.surface_height(xr, 0) - 0.5;
    const double al = testing::forced_tank_eta(xl - 0.5, s.time(), A, w, 1, 0.5);
    const double ar = testing::forced_tank_eta(xr - 0.5, s.time(), A, w, 1, 0.5);
    err = std::max(err, std::abs(0.5 * (el - er) - 0.5 * (al - ar)));
    amp = std::max({amp, std::abs(al), std::abs(ar)});
  }
  std::printf("A9 128x96: max error %.1f %% of the amplitude\n", 100 * err / amp);
  EXPECT_LE(err, 0.05 * amp);
  EXPECT_LT(std::abs(s.diagnostics().volume_error), 1e-8);
}

TEST(Long, DamBreakGridConvergence) {
  std::vector<std::vector<std::pair<double, double>>> runs;
  for (int n : {40, 80, 160}) {
    double verr = 0;
    runs.push_back(testing::run_dam_break(n, 3.2, 0.146, &verr));
    EXPECT_LT(verr, 1e-8) << n;
    std::printf("dam break %d^2: Z(T=1) %.3f Z(T=2) %.3f Z(T=2.5) %.3f T(Z=3.5) %.3f\n", n,
                testing::front_at_time(runs.back(), 1), testing::front_at_time(runs.back(), 2),
                testing::front_at_time(runs.back(), 2.5), testing::time_at_front(runs.back(), 3.5));
  }
  const double z80 = testing::front_at_time(runs[1], 2), z160 = testing::front_at_time(runs[2], 2),
               z40 = testing::front_at_time(runs[0], 2);
  EXPECT_LT(std::abs(z160 - z80), 0.03 * z160);
  EXPECT_LE(std::abs(z160 - z80), std::abs(z80 - z40) + 1e-3);  // converging
  for (double l : testing::martin_moyce_leads(runs[2])) {
    EXPECT_GE(l, 0.0);
    EXPECT_LE(l, 0.35);
  }
}

}  // namespace
}  // namespace fsdyn::slosh
