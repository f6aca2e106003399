// Lid-driven cavity, Re 100 (spec 7.3 B1), single phase, against Ghia, Ghia & Shin (1982)
// (tests/validation/data/ghia_1982_*.csv). Fast version on 32^2 run to a steady state; the validation README
// holds a second-order solver on 128^2 to 0.01, which the `long` test checks. On 32^2 the discretisation
// error of a second-order scheme is ~16x larger in h^2 terms; the bound here is 0.03.
#include <gtest/gtest.h>

#include <cstdio>

#include "solvers/common/memory_context.h"
#include "tests/validation/ghia.h"
#include "tests/slosh/test_cases.h"

namespace fsdyn::slosh {
namespace {

TEST(Cavity, Re100MatchesGhia) {
  SloshParams p = testing::cavity(32, 100);
  p.end_time = 40;
  p.sample_interval = 1;
  p.steady_tolerance = 1e-5;
  SloshSolver s(p);
  MemoryContext ctx;
  const auto out = s.run(ctx);
  ASSERT_EQ(out.status, SolverStatus::kCompleted) << out.message;
  const auto u = testing::read_csv_columns(FSDYN_VALIDATION_DATA_DIR "/ghia_1982_u_vertical_centerline.csv", 1);
  const auto v = testing::read_csv_columns(FSDYN_VALIDATION_DATA_DIR "/ghia_1982_v_horizontal_centerline_re100.csv", 1);
  ASSERT_GE(u.size(), 15u);
  ASSERT_GE(v.size(), 15u);
  double eu = 0, ev = 0;
  for (auto [y, ref] : u) eu = std::max(eu, std::abs(testing::cavity_u_centreline(s, y) - ref));
  for (auto [x, ref] : v) ev = std::max(ev, std::abs(testing::cavity_v_centreline(s, x) - ref));
  EXPECT_LT(eu, 0.03);
  EXPECT_LT(ev, 0.03);
  std::printf("B1 Re 100 on 32^2: max |u - u_Ghia| = %.4f, max |v - v_Ghia| = %.4f\n", eu, ev);
  RecordProperty("max_u_error", std::to_string(eu));
  RecordProperty("max_v_error", std::to_string(ev));
}

}  // namespace
}  // namespace fsdyn::slosh
