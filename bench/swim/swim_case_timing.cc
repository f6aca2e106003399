// Full-run timing of Table 1 cases against the issue-7 anchors: case i) (N = 9, 4 p/el, dt = 0.01, 120 s)
// under 2 s; an N = 27 run of 120 s under 20 s. Prints wall time, the ratio to the anchor and the mean
// centre-of-mass velocity. The ratio uses the process CPU time (the machine is shared; wall time is printed
// too). The issue-17 goal is printed with it: case i) under its anchor, N = 27 within 2x of its anchor.
// Usage: swim_case_timing [case ...] (default: i xii120; xii120 = case xii run for 120 s).
#include <chrono>
#include <ctime>
#include <cstdio>
#include <string>
#include <vector>

#include "solvers/common/memory_context.h"
#include "solvers/swim/swim.h"
#include "solvers/swim/table1.h"

int main(int argc, char** argv) {
  std::vector<std::string> cases(argv + 1, argv + argc);
  if (cases.empty()) cases = {"i", "xii120"};
  for (const std::string& name : cases) {
    const bool n27 = name == "xii120";
    auto p = fsdyn::swim::table1_case(n27 ? "xii" : name);
    if (!p) {
      std::fprintf(stderr, "unknown case %s\n", name.c_str());
      return 2;
    }
    if (n27) p->end_time = 120;
    p->output_every = 100;
    fsdyn::MemoryContext ctx;
    const auto t0 = std::chrono::steady_clock::now();
    const std::clock_t c0 = std::clock();
    const auto out = fsdyn::swim::run_swim(*p, ctx);
    const double cpu = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double anchor = p->elements >= 27 ? 20.0 * p->end_time / 120.0 : 2.0 * p->end_time / 120.0;
    const double goal = p->elements >= 27 ? 2 * anchor : anchor;  // issue 17 item 5
    std::printf("case %-7s N = %2d  %6.0f s simulated  cpu %.3f s  wall %.3f s  anchor %.2f s  ratio %.3f  "
                "goal %.2f s  ratio to goal %.3f  status %d  mean v = (%.3e, %.3e) m/s\n",
                name.c_str(), p->elements, p->end_time, cpu, wall, anchor, cpu / anchor, goal, cpu / goal,
                static_cast<int>(out.status),
                ctx.summary("mean_vx").number, ctx.summary("mean_vy").number);
  }
  return 0;
}
