// Timing of the seed rig (issue 4 "Speed"; docs/reference/flexible-rig.md 6.6 P5): S1-type spin-up, gravity,
// staggered direct scheme, dt = 5 ms, 3 s simulated, recorded every step into a MemoryContext.
// Anchors: 19 DOF < 0.1 s, 43 DOF < 0.3 s wall time on one core (the seed: 15.6 CPU s on a DECstation 3100).
// Prints the best of 5 runs and its ratio to the anchor (< 1 meets it).
#include <chrono>
#include <cstdio>
#include <numbers>

#include "solvers/common/memory_context.h"
#include "solvers/flex/flex.h"
#include "solvers/flex/seed_rig.h"

using namespace fsdyn::flex;

static double time_run(int elements, Scheme scheme) {
  FlexParams p;
  SeedRigOptions o;
  o.arm_elements = o.rod_elements = elements;
  p.model = seed_rig(o);
  p.spin = {SpinProfile::Kind::kCosineRamp, 2 * std::numbers::pi, 3.0};
  p.initial_lambda1 = std::numbers::pi / 180;
  p.integrator.scheme = scheme;
  p.integrator.dt = 0.005;
  p.end_time = 3.0;
  double best = 1e300;
  for (int rep = 0; rep < 5; ++rep) {
    fsdyn::MemoryContext ctx;
    const auto t0 = std::chrono::steady_clock::now();
    const auto out = run(p, ctx);
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (out.status != fsdyn::SolverStatus::kCompleted) std::printf("run did not complete: %s\n", out.message.c_str());
    best = std::min(best, s);
  }
  return best;
}

int main() {
  struct Case {
    const char* name;
    int elements;
    Scheme scheme;
    double anchor;
  } cases[] = {{"19 DOF, staggered direct, 3 s at 5 ms", 1, Scheme::kStaggeredDirect, 0.1},
               {"43 DOF, staggered direct, 3 s at 5 ms", 2, Scheme::kStaggeredDirect, 0.3},
               {"19 DOF, staggered iterative", 1, Scheme::kStaggeredIterative, 0.1},
               {"19 DOF, monolithic", 1, Scheme::kMonolithic, 0.1}};
  for (const Case& c : cases) {
    const double s = time_run(c.elements, c.scheme);
    std::printf("%-45s %8.4f s  anchor %.2f s  ratio %.3f\n", c.name, s, c.anchor, s / c.anchor);
  }
  return 0;
}
