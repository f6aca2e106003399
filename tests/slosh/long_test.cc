// Full-resolution validations (label `long`, `make validate`): lid-driven cavity on 128^2 at Re 100 and
// 1000 against Ghia et al. (1982) with the tolerances of ../shared/validation/README.md (0.01 and 0.02), and
// the dam break on 40, 80 and 160 cells per 4a showing grid convergence of the front (spec 7.3 B3 criterion:
// difference between the two finest grids < 3 % at T = 2) and Martin & Moyce agreement on the finest.
#include <gtest/gtest.h>

#include <algorithm>

#include "solvers/common/memory_context.h"
#include "tests/slosh/dam_break.h"
#include "tests/slosh/ghia.h"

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
  for (auto [y, ref] : testing::read_csv_columns(FSDYN_SHARED_DIR "/validation/ghia_1982_u_vertical_centerline.csv", column))
    eu = std::max(eu, std::abs(testing::cavity_u_centreline(s, y) - ref));
  EXPECT_LT(eu, tol) << "Re " << re;
  std::printf("cavity Re %g: max |u - u_Ghia| = %.4f at t = %g\n", re, eu, s.time());
  if (re == 100) {
    double ev = 0;
    for (auto [x, ref] : testing::read_csv_columns(FSDYN_SHARED_DIR "/validation/ghia_1982_v_horizontal_centerline_re100.csv", 1))
      ev = std::max(ev, std::abs(testing::cavity_v_centreline(s, x) - ref));
    EXPECT_LT(ev, tol);
    std::printf("cavity Re 100: max |v - v_Ghia| = %.4f\n", ev);
  }
}

TEST(Long, CavityRe100On128) { cavity_check(100, 1, 0.01, 40); }
TEST(Long, CavityRe1000On128) { cavity_check(1000, 3, 0.02, 80); }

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
