// Spatial convergence (spec 11 T19): case i) mean centre-of-mass speed over 20 s for N in {9, 18, 27} with
// 4 panels per element. Reference: the sequence itself (successive differences must decrease); the
// Richardson estimate of the limit is printed. Label: long.
// Tolerance: none on a value (the converged speed is unknown); the sequence must converge monotonically.
#include <gtest/gtest.h>

#include <cmath>

#include "solvers/common/memory_context.h"
#include "solvers/swim/swim.h"
#include "solvers/swim/table1.h"

namespace fsdyn::swim {
namespace {

TEST(Convergence, T19_SpatialConvergenceOfTheMeanSpeed) {
  std::vector<double> speed;
  for (int n : {9, 18, 27}) {
    SwimParams p = *table1_case("i");
    p.elements = n;
    p.end_time = 20;
    p.output_every = 100;
    MemoryContext ctx;
    ASSERT_EQ(run_swim(p, ctx).status, SolverStatus::kCompleted);
    speed.push_back(ctx.summary("mean_speed").number);
    std::printf("N = %2d, 4 p/el: mean speed over 20 s %.5e m/s\n", n, speed.back());
  }
  const double d1 = std::abs(speed[1] - speed[0]), d2 = std::abs(speed[2] - speed[1]);
  // Richardson with dl ratios 1 : 1/2 : 1/3 and an assumed order 2 (spec 4.1).
  const double rich = speed[2] + (speed[2] - speed[1]) / (std::pow(27.0 / 18.0, 2) - 1);
  std::printf("differences %.3e, %.3e; Richardson (order 2) estimate %.5e m/s\n", d1, d2, rich);
  EXPECT_LT(d2, d1);
}

}  // namespace
}  // namespace fsdyn::swim
