// Fast flow-solver checks in curved tanks (label validation), spec 7.2.
// A1 hydrostatic rest: a half-full sphere (R 0.1 m, water/air, 8 cells per radius) at rest must stay at
// rest: max relative speed / sqrt(g R) < 1e-6 (spec tolerance for the balanced-force solver P) and the wall
// heights stay at the flat level (0) within 1e-6 R; the liquid volume within 1e-8 (A2).
// Reference: the exact hydrostatic state (spec 6.2), a discrete fixed point of a balanced-force scheme.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "solvers/common/memory_context.h"
#include "solvers/slosh/tank/tank_run.h"

namespace fsdyn::slosh {
namespace {

TEST(TankFlow, A1HydrostaticHalfFullSphereStaysAtRest) {
  TankRunSpec s;
  s.shape = TankShape::sphere(0.1);
  s.spin_up.final_rpm = 0;
  s.liquid = {1000, 1e-3};
  s.cells_per_radius = 8;
  s.end_time = 0.1;
  s.sample_interval = 0.01;
  s.sensors = {{"inboard", 0.0}, {"outboard", std::numbers::pi}};
  MemoryContext ctx;
  const SolverOutcome out = run_tank(s, ctx);
  ASSERT_EQ(out.status, SolverStatus::kCompleted) << out.message;
  const double ke_bound = 0.5 * 1000 * std::pow(1e-6 * std::sqrt(9.80665 * 0.1), 2) * s.shape.volume();
  for (std::size_t i = 0; i < ctx.sample_count(); ++i) {
    EXPECT_LT(ctx.value("kinetic_energy", i), ke_bound) << "t = " << ctx.times()[i];
    EXPECT_NEAR(ctx.value("h_inside.inboard", i), 0.0, 1e-6);
    EXPECT_NEAR(ctx.value("h_wall.outboard", i), 0.0, 1e-6);
    EXPECT_LT(std::abs(ctx.value("volume_error", i)), 1e-8);
  }
  // The wall force is the liquid's weight (hydrostatics): within the cut-cell pressure sampling, 2 %.
  const std::size_t last = ctx.sample_count() - 1;
  const double weight = 1000 * 9.80665 * 0.5 * s.shape.volume();
  EXPECT_NEAR(ctx.value("force_z", last) / weight, -1.0, 0.02);
}

}  // namespace
}  // namespace fsdyn::slosh
