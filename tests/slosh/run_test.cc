// SloshSolver::run against the SolverContext contract (solvers/common/solver_context.h; issue 5 items 3-4):
// samples at the requested interval with the probe channels, VTK fields with a .pvd collection, stop
// requests, and a diverging state ending as SOLVER_DIVERGED with its step and time, the last state recorded
// and its fields kept.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "solvers/common/memory_context.h"
#include "solvers/slosh/slosh_solver.h"
#include "tests/slosh/test_cases.h"

namespace fsdyn::slosh {
namespace {

std::string read(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(SloshRun, SamplesProbesAndFields) {
  auto p = testing::water_tank(1, 0.75, 0.5, 16, 12);
  p.fill.wave_amplitude = 0.01;
  p.end_time = 0.2;
  p.sample_interval = 0.05;
  p.field_interval = 0.1;
  p.probes = {{"left", 0.0, 0}};
  const auto dir = std::filesystem::temp_directory_path() / "fsdyn_slosh_run_test";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  MemoryContext ctx;
  ctx.set_artifact_dir(dir.string());
  SloshSolver s(p);
  const auto out = s.run(ctx);
  ASSERT_EQ(out.status, SolverStatus::kCompleted);
  ASSERT_EQ(ctx.sample_count(), 5u);  // t = 0, 0.05, ..., 0.2: samples land exactly on the interval
  for (std::size_t i = 0; i < 5; ++i) EXPECT_NEAR(ctx.times()[i], 0.05 * i, 1e-12);
  // Probe at the wall column: the initial surface 0.5 + 0.01 cos(pi x) averaged over the first column.
  EXPECT_NEAR(ctx.value("probe.left", 0), 0.5 + 0.01 * std::sin(M_PI / 16) / (M_PI / 16), 1e-6);
  EXPECT_NEAR(ctx.value("volume", 4), ctx.value("volume", 0), 1e-10 * ctx.value("volume", 0));
  const std::string pvd = read(dir / "slosh.pvd");
  EXPECT_NE(pvd.find("slosh_00002.vti"), std::string::npos);
  const std::string vti = read(dir / "slosh_00001.vti");
  EXPECT_NE(vti.find("<ImageData WholeExtent=\"0 16 0 12 0 0\""), std::string::npos);
  EXPECT_NE(vti.find("Name=\"volume_fraction\""), std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST(SloshRun, StopsWhenAsked) {
  auto p = testing::water_tank(1, 0.75, 0.5, 16, 12);
  MemoryContext ctx;
  ctx.request_stop();
  SloshSolver s(p);
  const auto out = s.run(ctx);
  EXPECT_EQ(out.status, SolverStatus::kStopped);
  EXPECT_EQ(out.step, 0);
}

TEST(SloshRun, DivergenceEndsWithStepTimeAndLastState) {
  auto p = testing::water_tank(1, 0.75, 0.5, 16, 12);
  p.field_interval = 1;
  const auto dir = std::filesystem::temp_directory_path() / "fsdyn_slosh_diverge_test";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  MemoryContext ctx;
  ctx.set_artifact_dir(dir.string());
  SloshSolver s(p);
  s.mutable_velocity(0)[s.grid().face(0, 8, 3, 0)] = NAN;  // a corrupted state: the first step cannot finish
  const auto out = s.run(ctx);
  EXPECT_EQ(out.status, SolverStatus::kDiverged);
  EXPECT_EQ(out.reason, "SOLVER_DIVERGED");
  EXPECT_EQ(out.step, 1);
  EXPECT_GT(out.time, 0);
  EXPECT_NE(out.message.find("step 1"), std::string::npos) << out.message;
  EXPECT_EQ(ctx.sample_count(), 2u);  // the initial state and the state it diverged in
  EXPECT_TRUE(std::filesystem::exists(dir / "slosh_00001.vti"));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace fsdyn::slosh
