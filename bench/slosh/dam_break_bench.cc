// Dam-break benchmark of issue 5: column a x 2a (a = 0.146 m) in a 4a x 4a box, water/air, no obstacle,
// N x N cells (default 160), to T = t sqrt(2 g / a) = 3. Prints microseconds per cell per step, the wall time
// with 1 and 2 threads and the speed-up, and the surge front Z = x/a at the Martin & Moyce T points.
//
// Anchor: OpenFOAM interFoam v1912 (Debian `openfoam`) on the same obstacle-free case and grid, to the same
// end time, run in this benchmark by bench/slosh/interfoam_dam_break.sh when `interFoam` is on the PATH
// (protocol of ../shared/specs/openfoam-baseline.md 3.4: maxCo 1, no field output, per-step front probes);
// reported: wall and CPU time of both, the ratio, and both fronts at the Martin & Moyce T points with their
// largest difference (target: fsdyn >= 3x faster with |dZ| <= 0.05). Without OpenFOAM the recorded figure of
// the baseline (160^2: 4.9 us/cell/step, 53 s to t = 0.35 s, section 3.5) is the anchor. CPU times matter on
// a shared machine, where wall times depend on the load. Usage: slosh_dam_break_bench [N] [threads...]
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <unistd.h>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "solvers/slosh/slosh_solver.h"

using namespace fsdyn::slosh;

namespace {

SloshParams dam(int n, int threads) {
  const double a = 0.146;
  SloshParams p;
  p.box.nx = p.box.ny = n;
  p.box.nz = 1;
  p.box.dx = p.box.dy = 4 * a / n;
  p.box.dz = 1;
  p.liquid = {998, 1e-3};
  p.gas = {1.2, 1.8e-5};
  p.fill.kind = Fill::Kind::kBlocks;
  p.fill.blocks = {LiquidBlock{{0, 0, -1}, {a, 2 * a, 1}}};
  p.motion.gravity = {0, -9.81, 0};
  p.threads = threads;
  return p;
}

// Front as the baseline measures it (openfoam-baseline.md 3.4): right face of the last bottom-row cell with
// volume fraction >= 0.5, in units of a.
double front(const SloshSolver& s, double a) {
  int last = -1;
  for (int i = 0; i < s.grid().n(0); ++i)
    if (s.volume_fraction()[s.grid().cell(i, 0, 0)] >= 0.5) last = i;
  return (last + 1) * s.grid().h(0) / a;
}

double front_at(const std::vector<std::pair<double, double>>& hist, double T) {
  for (std::size_t i = 1; i < hist.size(); ++i)
    if (hist[i].first >= T)
      return hist[i - 1].second +
             (hist[i].second - hist[i - 1].second) * (T - hist[i - 1].first) / (hist[i].first - hist[i - 1].first);
  return hist.back().second;
}

}  // namespace

int main(int argc, char** argv) {
  // OpenMP threads that wait at a barrier spin by default; on a shared machine that turns 2 threads into a
  // 100x slow-down. The runtime reads OMP_WAIT_POLICY only at start-up, so re-execute with it set.
  if (!std::getenv("OMP_WAIT_POLICY")) {
    setenv("OMP_WAIT_POLICY", "PASSIVE", 1);
    execv("/proc/self/exe", argv);
  }
  const int n = argc > 1 ? std::atoi(argv[1]) : 160;
  std::vector<int> threads;
  for (int i = 2; i < argc; ++i) threads.push_back(std::atoi(argv[i]));
  if (threads.empty()) threads = {1, 2};
  const double a = 0.146, ts = std::sqrt(2 * 9.81 / a), t_end = 3.0 / ts;
  const double mm_T[] = {0.41, 0.84, 1.19, 1.43, 1.63, 1.82, 1.97, 2.20, 2.32, 2.50, 2.64, 2.82, 2.96};
  double wall1 = 0, wall_fsdyn = 0, cpu_fsdyn = 0;
  std::vector<std::pair<double, double>> hist1;
  for (int th : threads) {
    SloshSolver s(dam(n, th));
    std::vector<std::pair<double, double>> hist{{0, front(s, a)}};
    const auto t0 = std::chrono::steady_clock::now();
    const std::clock_t c0 = std::clock();
    long pit = 0;
    while (s.time() < t_end - 1e-12) {
      if (!s.step(t_end - s.time())) {
        std::printf("run failed: %s\n", s.failure_message().c_str());
        return 1;
      }
      pit += s.last_step().pressure_iterations;
      hist.emplace_back(s.time() * ts, front(s, a));
    }
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double cpu = double(std::clock() - c0) / CLOCKS_PER_SEC;
    if (th == threads.front()) { wall1 = wall; wall_fsdyn = wall; cpu_fsdyn = cpu; hist1 = hist; }
    const double us = wall * 1e6 / (double(s.steps()) * n * n);
    std::printf("fsdyn %dx%d threads %d: %ld steps, wall %.2f s, cpu %.2f s, %.3f us/cell/step (wall), "
                "%.3f (cpu), %.1f MG-PCG its/step, volume error %.2e, speed-up vs %d thread(s) %.2f\n",
                n, n, th, long(s.steps()), wall, cpu, us, cpu * 1e6 / (double(s.steps()) * n * n),
                double(pit) / s.steps(), s.diagnostics().volume_error, threads.front(), wall1 / wall);
    if (th == threads.front()) {
      std::printf("front Z at Martin & Moyce T:");
      for (double T : mm_T) {
        double z = hist.back().second;
        for (std::size_t i = 1; i < hist.size(); ++i)
          if (hist[i].first >= T) {
            z = hist[i - 1].second + (hist[i].second - hist[i - 1].second) * (T - hist[i - 1].first) /
                                         (hist[i].first - hist[i - 1].first);
            break;
          }
        std::printf(" %.2f:%.3f", T, z);
      }
      std::printf("\n");
      if (n == 160) {
        const double anchor = 53.0 * 0.2588 / 0.35;  // recorded interFoam wall, prorated to T = 3
        std::printf("anchor interFoam v1912 160x160 (recorded, openfoam-baseline.md 3.5, prorated to T = 3): "
                    "%.1f s wall, 4.9 us/cell/step; ratio interFoam/fsdyn = %.2f\n", anchor, anchor / wall);
      }
    }
  }
  // Side by side: interFoam on the same grid and end time.
  if (std::system("command -v interFoam > /dev/null 2>&1") == 0) {
    const std::string out = "/tmp/fsdyn_interfoam_" + std::to_string(n) + ".txt";
    const std::string cmd = std::string("sh -c '") + FSDYN_BENCH_DIR + "/interfoam_dam_break.sh " + std::to_string(n) +
                            " " + std::to_string(t_end) + " /tmp/fsdyn_interfoam_case_" + std::to_string(n) + "' > " + out;
    if (std::system(cmd.c_str()) != 0) {
      std::printf("interFoam run failed (%s)\n", cmd.c_str());
      return 0;
    }
    std::ifstream in(out);
    std::string line;
    double of_wall = 0, of_cpu = 0;
    long of_steps = 0;
    std::vector<std::pair<double, double>> of_hist{{0, 1.0}};
    while (std::getline(in, line)) {
      std::istringstream ls(line);
      std::string key;
      ls >> key;
      if (key == "step_count") ls >> of_steps;
      else if (key == "cpu_seconds") ls >> of_cpu;
      else if (key == "wall_seconds") ls >> of_wall;
      else if (key == "front") {
        double t, T, Z;
        ls >> t >> T >> Z;
        of_hist.emplace_back(T, Z);
      }
    }
    std::printf("interFoam v1912 %dx%d: %ld steps, wall %.2f s, cpu %.2f s, %.3f us/cell/step (cpu)\n", n, n, of_steps,
                of_wall, of_cpu, of_cpu * 1e6 / (double(of_steps) * n * n));
    double dz = 0;
    std::printf("front Z (fsdyn / interFoam):");
    for (double T : mm_T) {
      const double a1 = front_at(hist1, T), a2 = front_at(of_hist, T);
      dz = std::max(dz, std::abs(a1 - a2));
      std::printf(" %.2f:%.3f/%.3f", T, a1, a2);
    }
    std::printf("\nmax |Z_fsdyn - Z_interFoam| = %.3f (target <= 0.05; interFoam's front is cell-quantised, dx/a = %.3f)\n",
                dz, 4.0 / n);
    std::printf("ratio interFoam/fsdyn (1 thread): wall %.2f, cpu %.2f (target >= 3)\n", of_wall / wall_fsdyn,
                of_cpu / cpu_fsdyn);
  } else {
    std::printf("interFoam not on the PATH: apt-get install openfoam openfoam-examples for the side-by-side run\n");
  }
  return 0;
}
