// Benchmarks of the rig solver against the issue-3 targets (docs/reference/rigid-pendulum.md 6.7): a 20-s S run
// at rtol 1e-10 under 50 ms, linearisation + classification under 10 ms, a 100 x 100 sweep under 10 s. Each
// benchmark reports its figure and `ratio_to_target` (< 1 meets the target): process CPU time per
// iteration for the single-threaded ones (the machine is shared, so wall time overstates), wall time for the
// multi-threaded sweep.
#include <benchmark/benchmark.h>

#include <chrono>
#include <ctime>

#include "solvers/common/memory_context.h"
#include "solvers/rig/equilibrium.h"
#include "solvers/rig/simulate.h"
#include "solvers/rig/stability.h"
#include "solvers/rig/sweep.h"

namespace {

using namespace fsdyn::rig;

// Seed run S2 (Appendix B Table 1) in US units with the spec's scenario settings.
RigParams s2() {
  RigParams p;
  p.upper_mass = 0.6924;
  p.pendulum_mass = 0.0354;
  p.hinge_radius = 0.833;
  p.hinge_height = -0.6973;
  p.pendulum_length = 0.1625;
  p.i_xx = 0.444;
  p.i_yy = 0.233;
  p.i_zz = 0.448;
  p.shaft_inertia = 0.01;
  p.spin.rate = 10.5;
  p.gravity = 32.174;
  p.cg_height = balanced_cg_height(p, 10.5, 32.174);
  p.lambda1 = p.lambda2 = 0.05;
  for (int i : {kTheta1, kPhi1, kTheta2, kPhi2}) p.damping.c[i] = 0.002;
  p.rtol = 1e-10;
  p.atol = 1e-12;
  p.sample_rate = 100;
  p.end_time = 20;
  return p;
}

void BM_SRun20s(benchmark::State& state) {
  const RigParams p = s2();
  int64_t steps = 0;
  const std::clock_t c0 = std::clock();
  for (auto _ : state) {
    fsdyn::MemoryContext ctx;
    const auto out = run_rig(p, ctx);
    steps = out.step;
    benchmark::DoNotOptimize(ctx.sample_count());
  }
  const double cpu_ms = 1e3 * (std::clock() - c0) / CLOCKS_PER_SEC / state.iterations();
  state.counters["steps"] = static_cast<double>(steps);
  state.counters["cpu_ms"] = cpu_ms;
  state.counters["ratio_to_target"] = cpu_ms / 50;
}
BENCHMARK(BM_SRun20s)->Unit(benchmark::kMillisecond);

void BM_LinearizeAndClassify(benchmark::State& state) {
  const RigParams p = s2();
  const std::clock_t c0 = std::clock();
  for (auto _ : state) benchmark::DoNotOptimize(analyze_stability(p).max_real_part);
  const double cpu_ms = 1e3 * (std::clock() - c0) / CLOCKS_PER_SEC / state.iterations();
  state.counters["cpu_ms"] = cpu_ms;
  state.counters["ratio_to_target"] = cpu_ms / 10;
}
BENCHMARK(BM_LinearizeAndClassify)->Unit(benchmark::kMillisecond);

void BM_Sweep100x100(benchmark::State& state) {
  SweepParams s;
  s.base = s2();
  s.axes = {{"upper.inertia.xx", 0.40, 0.52, 100}, {"upper.inertia.yy", 0.20, 0.30, 100}};
  double wall_ms = 0;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(sweep_points(s).size());
    wall_ms += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  }
  wall_ms /= state.iterations();
  state.counters["wall_ms"] = wall_ms;
  state.counters["ratio_to_target"] = wall_ms / 10000;
}
BENCHMARK(BM_Sweep100x100)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
