// RunDriver (solvers/common/run_driver.h): a toy solver of fixed step 0.03 s driven to 1 s with samples every
// 0.1 s lands a step on every sample time (exactly k * 0.1 within 1e-12) and on the end, samples there and
// only there, reports progress t / T, ends completed, and stops before the next step once a stop is requested.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "solvers/common/memory_context.h"
#include "solvers/common/run_driver.h"

namespace fsdyn {
namespace {

struct ToyRun {
  std::vector<double> samples;
  SolverOutcome outcome;
  int64_t steps = 0;
};

ToyRun run_toy(MemoryContext& ctx, double end, double interval, int64_t stop_after = -1) {
  ToyRun r;
  RunDriver driver(ctx, end, interval);
  double t = 0;
  r.samples.push_back(t);
  while (const std::optional<double> next = driver.next_step(t, r.steps)) {
    t += std::min(0.03, *next);
    ++r.steps;
    if (driver.sample_due(t)) r.samples.push_back(t);
    driver.progress(t, r.steps);
    if (r.steps == stop_after) ctx.request_stop();
  }
  r.outcome = driver.finish(driver.outcome());
  return r;
}

TEST(RunDriver, LandsOnEverySampleTimeAndTheEnd) {
  MemoryContext ctx;
  const ToyRun r = run_toy(ctx, 1.0, 0.1);
  ASSERT_EQ(r.samples.size(), 11u);
  for (std::size_t k = 0; k < r.samples.size(); ++k) EXPECT_NEAR(r.samples[k], 0.1 * k, 1e-12) << k;
  EXPECT_EQ(r.outcome.status, SolverStatus::kCompleted);
  EXPECT_NEAR(r.outcome.time, 1.0, 1e-12);
  EXPECT_EQ(r.outcome.step, r.steps);
  // 0.1 s intervals of 0.03 s steps: 4 steps each (3 full and one landing step)
  EXPECT_EQ(r.steps, 40);
  EXPECT_GE(ctx.summary("wall_time").number, 0);
}

TEST(RunDriver, ZeroIntervalSamplesEveryStep) {
  MemoryContext ctx;
  const ToyRun r = run_toy(ctx, 0.3, 0);
  EXPECT_EQ(r.steps, 10);
  EXPECT_EQ(r.samples.size(), 11u);
  EXPECT_NEAR(r.samples.back(), 0.3, 1e-12);
}

TEST(RunDriver, StopEndsTheLoopBeforeTheNextStep) {
  MemoryContext ctx;
  const ToyRun r = run_toy(ctx, 1.0, 0.1, 7);
  EXPECT_EQ(r.outcome.status, SolverStatus::kStopped);
  EXPECT_EQ(r.outcome.step, 7);
  EXPECT_EQ(r.steps, 7);
}

}  // namespace
}  // namespace fsdyn
