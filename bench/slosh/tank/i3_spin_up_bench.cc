// Speed of the seed's I3 run (issue 6, "Speed"): 60 rpm orbital spin-up of a half-full 7.41 cm glycerin
// sphere on a 25 cm arm, half-cosine ramp from t = 1 s over 1.5 s (spec 7.4), 3 s of physical time, at
// `cells_per_radius` (32 for the target, 16 for the demo). Prints the wall time, the seed's
// figures (spec 5.7: ~23 CPU h on a DECstation 5000/200 for 3000 steps; ~200 CPU min on a Cray Y-MP for
// 3000 steps of 1 ms) and the ratio to the target (10 min at >= 32 cells per radius, 1 min at 16), plus the
// final wall heights against the analytic steady values (spec 6.1: -0.6990 / +0.7174).
#include <cstdio>
#include <cstdlib>
#include <numbers>

#include "solvers/common/memory_context.h"
#include "solvers/slosh/tank/tank_run.h"

int main(int argc, char** argv) {
  using namespace fsdyn::slosh;
  const int cells = argc > 1 ? std::atoi(argv[1]) : 32;
  const double end = argc > 2 ? std::atof(argv[2]) : 3.0;
  TankRunSpec s;
  s.shape = TankShape::sphere(0.0741);
  s.spin_up.kind = SpinUpSpec::Kind::kRamp;
  s.spin_up.final_rpm = 60;
  s.spin_up.arm = 0.25;
  s.spin_up.ramp_start = 1.0;
  s.spin_up.ramp_duration = 1.5;
  s.cells_per_radius = cells;
  s.end_time = end;
  s.sample_interval = 0.05;
  s.threads = argc > 3 ? std::atoi(argv[3]) : 0;
  s.sensors = {{"inboard", 0.0}, {"outboard", std::numbers::pi}};
  fsdyn::MemoryContext ctx;
  const fsdyn::SolverOutcome out = run_tank(s, ctx);
  const double wall = ctx.summary("wall_time").number;
  const double target = cells >= 32 ? 600.0 : 60.0;
  const double steps = ctx.summary("steps").number;
  std::printf("I3 60 rpm orbital spin-up, %d cells per radius (%.0f cells), %.2f s physical, %s\n", cells,
              ctx.summary("cells").number, end, out.reason.empty() ? "completed" : out.reason.c_str());
  std::printf("wall time %.1f s (%.0f steps, %.3f s/step); target %.0f s: ratio %.2f\n", wall, steps,
              steps > 0 ? wall / steps : 0.0, target, wall / target);
  std::printf("seed: DECstation 5000/200 ~23 CPU h = %.0f s (ratio %.0fx); Cray Y-MP ~200 CPU min = %.0f s (ratio %.0fx)\n",
              23 * 3600.0, 23 * 3600.0 / wall, 200 * 60.0, 200 * 60.0 / wall);
  const std::size_t last = ctx.sample_count() - 1;
  std::printf("t = %.2f s: h_inside inboard %.4f (steady %.4f), outboard %.4f (steady %.4f); max volume error %.2e\n",
              ctx.times()[last], ctx.value("h_inside.inboard", last), ctx.summary("steady_h_inside.inboard").number,
              ctx.value("h_inside.outboard", last), ctx.summary("steady_h_inside.outboard").number,
              ctx.summary("max_volume_error").number);
  return out.status == fsdyn::SolverStatus::kCompleted ? 0 : 1;
}
