// CPU time of the rigid rig with two CFD tanks (docs/rig_cfd.md "Speed"): the S2 case (six-inch half-full
// water spheres) at 12 cells per radius for 30 s of physical time after a 1 s held phase; goal: under 600 s of
// CPU (issue 18). Prints the CPU time of the liquid (both flows, all sub-iteration passes) and of the rig, the
// mean coupling passes per step, and the ratio to the goal.
//   rig_cfd_bench [cells_per_radius=12] [physical_seconds=30] [tolerance=1e-4]
// With physical_seconds < 30 it also prints the time scaled to 30 s (labelled as extrapolated).
#include <cstdio>
#include <cstdlib>
#include <ctime>

#include "solvers/couple/rig_cfd.h"
#include "solvers/couple/rig_cfd_cases.h"

int main(int argc, char** argv) {
  using namespace fsdyn::couple;
  const int cpr = argc > 1 ? std::atoi(argv[1]) : 12;
  const double seconds = argc > 2 ? std::atof(argv[2]) : 30;
  RigCfdParams p = s2_cfd_rig(cpr);
  if (argc > 3) p.tolerance = std::atof(argv[3]);
  p.settle_time = 1;
  p.end_time = seconds;
  const std::clock_t c0 = std::clock();
  RigCfdSolver solver(p);
  if (!solver.settle()) return std::printf("settle failed: %s\n", solver.failure().c_str()), 1;
  const double settle_cpu = solver.cpu_liquid_seconds();
  long steps = 0, passes = 0;
  while (solver.state().t < p.end_time - 1e-9) {
    if (!solver.step()) return std::printf("failed: %s\n", solver.failure().c_str()), 1;
    ++steps;
    passes += solver.last_report().iterations;
  }
  const double total = double(std::clock() - c0) / CLOCKS_PER_SEC;
  const double liquid = solver.cpu_liquid_seconds() - settle_cpu, rig = solver.cpu_rig_seconds();
  std::printf("rig_cfd S2, %d cells/R, %.1f s physical (+1 s held): CPU %.1f s total, held phase %.1f s, coupled: "
              "liquid %.1f s (%.1f %%), rig %.3f s (%.2f %%); %.2f passes/step, %ld steps\n",
              cpr, seconds, total, settle_cpu, liquid, 100 * liquid / (liquid + rig), rig, 100 * rig / (liquid + rig),
              double(passes) / double(steps), steps);
  const double at30 = seconds < 30 ? settle_cpu + (total - settle_cpu) * 30 / seconds : total;
  std::printf("%s CPU for 30 s: %.1f s; goal 600 s; ratio to goal %.2f\n", seconds < 30 ? "extrapolated" : "measured",
              at30, at30 / 600);
  return 0;
}
