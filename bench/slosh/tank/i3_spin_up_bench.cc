// Speed of the seed's I3 run (issue 6, "Speed"): 60 rpm orbital spin-up of a half-full 7.41 cm glycerin
// sphere on a 25 cm arm, half-cosine ramp from t = 1 s over 1.5 s (spec 7.4), 3 s of physical time.
// For each grid (16 cells per radius, the demo, and 32, the resolution) prints the wall and CPU
// time of the run, steps, mean dt and CPU microseconds per cell and step; the seed's figures (spec 5.7:
// ~23 CPU h on a DECstation 5000/200 and ~200 CPU min on a Cray Y-MP, each for 3000 steps) with the ratio
// to them; the ratio to the target (1 min at 16 cells per radius, 10 min at 32); and the final
// heights 2 cells inside the wall against the analytic steady values on the same path (spec 6.1).
//
// Run: fsdyn_bench_slosh_i3 [cells_per_radius (0: both 16 and 32)=0] [end_time_s=3] [threads=1]
// The machine is shared: wall time is noisy, CPU time (user + sys of the process) is the steadier figure.
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <numbers>
#include <vector>

#include "solvers/common/memory_context.h"
#include "solvers/slosh/stage_profile.h"
#include "solvers/slosh/tank/tank_run.h"

namespace {

bool run_one(int cells, double end, int threads) {
  using namespace fsdyn::slosh;
  TankRunSpec s;
  s.shape = TankShape::sphere(0.0741);
  s.spin_up.kind = SpinUpSpec::Kind::kRamp;
  s.spin_up.final_rpm = 60;
  s.spin_up.arm = 0.25;
  s.spin_up.ramp_start = 1.0;
  s.spin_up.ramp_duration = 1.5;
  s.spin_up.gravity = 9.81;  // spec 6.1's table
  s.cells_per_radius = cells;
  s.end_time = end;
  s.sample_interval = 0.05;
  s.threads = threads;
  s.sensors = {{"inboard", 0.0}, {"outboard", std::numbers::pi}};
  fsdyn::MemoryContext ctx;
  const std::clock_t cpu0 = std::clock();
  const fsdyn::SolverOutcome out = run_tank(s, ctx);
  const double cpu = double(std::clock() - cpu0) / CLOCKS_PER_SEC;
  const double wall = ctx.summary("wall_time").number;
  const double target = cells >= 32 ? 600.0 : 60.0;
  const double steps = ctx.summary("steps").number, n = ctx.summary("cells").number;
  std::printf("I3 60 rpm orbital spin-up, %d cells per radius (%.0f cells), %.2f s physical, %d thread(s): %s\n",
              cells, n, end, threads, out.reason.empty() ? "completed" : out.reason.c_str());
  const double open = ctx.summary("open_cells").number;
  std::printf("  wall %.1f s, CPU %.1f s; %.0f steps, mean dt %.2f ms, %.0f open cells (%.0f %%)\n", wall, cpu, steps,
              1e3 * end / steps, open, 100 * open / n);
  // Issue 17 item 3: <= 1 us CPU per cell-step on one core, counting only the open cells.
  std::printf("  us CPU per cell-step: %.3f counting all cells, %.3f counting open cells (goal <= 1: ratio %.2f)\n",
              1e6 * cpu / (steps * n), 1e6 * cpu / (steps * open), 1e6 * cpu / (steps * open) / 1.0);
  std::printf("  CPU per stage:");
  double staged = 0;
  for (int i = 0; i < fsdyn::slosh::kStageCount; ++i)
    staged += ctx.summary(std::string("stage_cpu.") + fsdyn::slosh::stage_key(fsdyn::slosh::Stage(i))).number;
  for (int i = 0; i < fsdyn::slosh::kStageCount; ++i) {
    const auto st = fsdyn::slosh::Stage(i);
    const double v = ctx.summary(std::string("stage_cpu.") + fsdyn::slosh::stage_key(st)).number;
    if (v > 0.0005 * staged) std::printf(" %s %.2f s (%.0f %%);", fsdyn::slosh::stage_name(st), v, 100 * v / staged);
  }
  std::printf(" set-up, sensors and samples %.2f s\n", cpu - staged);
  std::printf("  target %.0f s: wall/target %.2f, CPU/target %.2f\n", target, wall / target, cpu / target);
  std::printf("  seed: DECstation 5000/200 ~23 CPU h = %.0f s (%.0fx our CPU); Cray Y-MP ~200 CPU min = %.0f s (%.0fx)\n",
              23 * 3600.0, 23 * 3600.0 / cpu, 200 * 60.0, 200 * 60.0 / cpu);
  const std::size_t last = ctx.sample_count() - 1;
  std::printf("  t = %.2f s: h_inside inboard %.4f (steady %.4f), outboard %.4f (steady %.4f); max volume error %.2e\n",
              ctx.times()[last], ctx.value("h_inside.inboard", last), ctx.summary("steady_h_inside.inboard").number,
              ctx.value("h_inside.outboard", last), ctx.summary("steady_h_inside.outboard").number,
              ctx.summary("max_volume_error").number);
  std::fflush(stdout);
  return out.status == fsdyn::SolverStatus::kCompleted;
}

}  // namespace

int main(int argc, char** argv) {
  const int cells = argc > 1 ? std::atoi(argv[1]) : 0;
  const double end = argc > 2 ? std::atof(argv[2]) : 3.0;
  const int threads = argc > 3 ? std::atoi(argv[3]) : 1;
  const std::vector<int> grids = cells > 0 ? std::vector<int>{cells} : std::vector<int>{16, 32};
  bool ok = true;
  for (int c : grids) ok = run_one(c, end, threads) && ok;
  return ok ? 0 : 1;
}
