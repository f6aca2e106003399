// Google Benchmark: one time step of the swimming beam (panel solve, dMM/dpsi, Newton) for case i)
// (N = 9, 4 panels per element) and case xii) (N = 27), and the panel/added-mass part alone.
// Anchors (issue 7): case i) over 120 s (12000 steps) in under 2 s, i.e. < 167 us per step; N = 27 under
// 20 s, i.e. < 1.67 ms per step.
#include <benchmark/benchmark.h>

#include "solvers/swim/swim.h"
#include "solvers/swim/table1.h"

namespace {

using fsdyn::swim::Swimmer;

void BM_Step(benchmark::State& state, const char* name) {
  Swimmer sw(*fsdyn::swim::table1_case(name));
  for (int i = 0; i < 50; ++i) sw.step();  // leave the start-up
  for (auto _ : state) benchmark::DoNotOptimize(sw.step());
  // Ratio of the CPU time per step to the anchor (167 us for N = 9, 1.67 ms for N = 27) is printed by
  // swim_case_timing for whole runs; here the Time/CPU columns are the figure.
}
BENCHMARK_CAPTURE(BM_Step, case_i_N9, "i")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Step, case_xii_N27, "xii")->Unit(benchmark::kMicrosecond);

void BM_AddedMassWithDerivative(benchmark::State& state, const char* name) {
  Swimmer sw(*fsdyn::swim::table1_case(name));
  for (int i = 0; i < 50; ++i) sw.step();
  for (auto _ : state) benchmark::DoNotOptimize(sw.metric(sw.q(), true));
}
BENCHMARK_CAPTURE(BM_AddedMassWithDerivative, case_i_N9, "i")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_AddedMassWithDerivative, case_xii_N27, "xii")->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
