// Dam-break benchmark of issue 5: column a x 2a (a = 0.146 m) in a 4a x 4a box, water/air, no obstacle,
// N x N cells (default 160), to T = t sqrt(2 g / a) = 3. Prints microseconds per cell per step, the wall time
// with 1 and 2 threads and the speed-up, and the surge front Z = x/a at the Martin & Moyce T points.
//
// Anchor: OpenFOAM interFoam v1912 (Debian `openfoam`) on the same obstacle-free case and grid, to the same
// end time, run in this benchmark by bench/slosh/interfoam_dam_break.sh when `interFoam` is on the PATH
// (protocol of docs/reference/openfoam-baseline.md 3.4: maxCo 1, no field output, per-step front probes);
// reported: wall and CPU time of both, the ratio, and both fronts at the Martin & Moyce T points with their
// largest difference (issue 17's target: >= 10x less CPU than interFoam at maxCo 0.5, |dZ| <= 0.05). Without
// OpenFOAM, or with
// --interfoam=recorded, the interFoam run recorded in bench/slosh/results/interfoam_dam_break_<N>.txt (the
// same script's output) is the anchor, and the benchmark says so. CPU times matter on a shared machine,
// where wall times depend on the load (the benchmark prints the load average).
//
// Usage: slosh_dam_break_bench [N] [threads...] [--sigma=S] [--cfl=C] [--interfoam=run|recorded|skip]
//                              [--interfoam-maxco=M] [--separate] [--no-load-cap]
//   --sigma: fsdyn's surface tension (default 0.07 N/m, the interFoam tutorial's); --cfl: fsdyn's Courant
//   number (default 0.4); --interfoam-maxco: interFoam's maxCo = maxAlphaCo (default 1, the tutorial's; at
//   0.5 its front matches fsdyn's within 0.05, docs/slosh.md; recorded file interfoam_dam_break_<N>_maxco<M>.txt);
//   --no-load-cap: the thread counts asked for even on a loaded machine (the solver otherwise caps them by
//   the idle cores, solvers/slosh/thread_policy.h), to measure the scaling itself;
//   --separate: also runs fsdyn with sigma = 0 and with cfl / 2 (first-order time integration), and (with
//   --interfoam=run) interFoam with a closed lid and with sigma = 0, and prints every front difference.
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "solvers/slosh/slosh_solver.h"

using namespace fsdyn::slosh;

namespace {

bool g_load_cap = true;  // --no-load-cap: measure the scaling itself, whatever the machine's load

SloshParams dam(int n, int threads, double sigma, double cfl) {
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
  p.cap_threads_by_load = g_load_cap;
  p.surface_tension = sigma;
  p.cfl = cfl;
  return p;
}

// Front as the baseline measures it (docs/reference/openfoam-baseline.md 3.4): right face of the last bottom-row cell with
// volume fraction >= 0.5, in units of a.
double front(const SloshSolver& s, double a) {
  int last = -1;
  for (int i = 0; i < s.grid().n(0); ++i)
    if (s.volume_fraction()[s.grid().cell(i, 0, 0)] >= 0.5) last = i;
  return (last + 1) * s.grid().h(0) / a;
}

using History = std::vector<std::pair<double, double>>;  // (T, Z)

double front_at(const History& hist, double T) {
  for (std::size_t i = 1; i < hist.size(); ++i)
    if (hist[i].first >= T)
      return hist[i - 1].second +
             (hist[i].second - hist[i - 1].second) * (T - hist[i - 1].first) / (hist[i].first - hist[i - 1].first);
  return hist.back().second;
}

const double kA = 0.146;
const double kMmT[] = {0.41, 0.84, 1.19, 1.43, 1.63, 1.82, 1.97, 2.20, 2.32, 2.50, 2.64, 2.82, 2.96};

struct Run {
  History front;
  long steps = 0;
  double wall = 0, cpu = 0;
  bool ok = false;
};

// Per-stage split of the run's CPU time (StageProfile).
void print_profile(const StageProfile& p) {
  const double total = p.total_cpu();
  std::printf("  CPU per stage:");
  for (int i = 0; i < kStageCount; ++i)
    if (p.cpu_seconds[i] > 0.0005 * total)
      std::printf(" %s %.2f s (%.0f %%);", stage_name(Stage(i)), p.cpu_seconds[i], 100 * p.cpu_seconds[i] / total);
  std::printf("\n");
}

Run run_fsdyn(int n, int threads, double sigma, double cfl, double t_end, double ts) {
  SloshSolver s(dam(n, threads, sigma, cfl));
  Run r;
  r.front.emplace_back(0, front(s, kA));
  const auto t0 = std::chrono::steady_clock::now();
  const std::clock_t c0 = std::clock();
  long pit = 0, vit = 0;
  while (s.time() < t_end - 1e-12) {
    if (!s.step(t_end - s.time())) {
      std::printf("fsdyn run failed: %s\n", s.failure_message().c_str());
      return r;
    }
    pit += s.last_step().pressure_iterations;
    vit += s.last_step().viscous_iterations;
    r.front.emplace_back(s.time() * ts, front(s, kA));
  }
  r.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.cpu = double(std::clock() - c0) / CLOCKS_PER_SEC;
  r.steps = long(s.steps());
  r.ok = true;
  print_profile(s.profile());
  std::printf(
      "fsdyn %dx%d sigma %.3g cfl %.2g threads %d (used %d): %ld steps, wall %.2f s, cpu %.2f s, %.3f us/cell/step "
      "(wall), %.3f (cpu), %.1f MG-PCG its/step, %.1f viscous CG its/step, volume error %.2e\n",
      n, n, sigma, cfl, threads, s.threads_in_use(), r.steps, r.wall, r.cpu, r.wall * 1e6 / (double(r.steps) * n * n),
      r.cpu * 1e6 / (double(r.steps) * n * n), double(pit) / r.steps, double(vit) / r.steps, s.diagnostics().volume_error);
  return r;
}

// Reads interfoam_dam_break.sh's output (from a run or a recorded results file); '#' lines are comments.
Run read_interfoam(const std::string& path) {
  std::ifstream in(path);
  Run r;
  if (!in) return r;
  std::string line;
  r.front.emplace_back(0, 1.0);
  while (std::getline(in, line)) {
    std::istringstream ls(line);
    std::string key;
    ls >> key;
    if (key == "step_count")
      ls >> r.steps;
    else if (key == "cpu_seconds")
      ls >> r.cpu;
    else if (key == "wall_seconds")
      ls >> r.wall;
    else if (key == "front") {
      double t, T, Z;
      ls >> t >> T >> Z;
      r.front.emplace_back(T, Z);
    }
  }
  r.ok = r.steps > 0 && r.front.size() > 1;
  return r;
}

Run run_interfoam(int n, double t_end, const std::string& top, double sigma, double maxco = 1) {
  const std::string tag = std::to_string(n) + "_" + top + "_" + std::to_string(sigma) + "_" + std::to_string(maxco);
  const std::string out = "/tmp/fsdyn_interfoam_" + tag + ".txt";
  char cmd[1024];
  std::snprintf(cmd, sizeof cmd, "sh -c '%s/interfoam_dam_break.sh %d %.9g /tmp/fsdyn_interfoam_case_%s %s %g %g' > %s",
                FSDYN_BENCH_DIR, n, t_end, tag.c_str(), top.c_str(), sigma, maxco, out.c_str());
  if (std::system(cmd) != 0) {
    std::printf("interFoam run failed (%s)\n", cmd);
    return Run{};
  }
  return read_interfoam(out);
}

void print_fronts(const char* what, const History& a, const History& b) {
  double dz = 0, at = 0;
  std::printf("front Z (%s):", what);
  for (double T : kMmT) {
    const double a1 = front_at(a, T), a2 = front_at(b, T);
    if (std::abs(a1 - a2) > dz) {
      dz = std::abs(a1 - a2);
      at = T;
    }
    std::printf(" %.2f:%.3f/%.3f", T, a1, a2);
  }
  std::printf("\n  max |dZ| = %.3f at T = %.2f\n", dz, at);
}

}  // namespace

int main(int argc, char** argv) {
  // OpenMP threads that wait at a barrier spin by default; on a shared machine that turns 2 threads into a
  // 100x slow-down. The runtime reads OMP_WAIT_POLICY only at start-up, so re-execute with it set
  // (solvers/slosh/thread_policy.h says why the library cannot set it).
  if (!std::getenv("OMP_WAIT_POLICY")) {
    setenv("OMP_WAIT_POLICY", "PASSIVE", 1);
    execv("/proc/self/exe", argv);
  }
  int n = 160;
  double sigma = 0.07, cfl = 0.4, maxco = 1;
  std::string interfoam = "run";
  bool separate = false, have_n = false;
  std::vector<int> threads;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a.rfind("--sigma=", 0) == 0)
      sigma = std::atof(a.c_str() + 8);
    else if (a.rfind("--cfl=", 0) == 0)
      cfl = std::atof(a.c_str() + 6);
    else if (a.rfind("--interfoam=", 0) == 0)
      interfoam = a.substr(12);
    else if (a.rfind("--interfoam-maxco=", 0) == 0)
      maxco = std::atof(a.c_str() + 18);
    else if (a == "--no-load-cap")
      g_load_cap = false;
    else if (a == "--separate")
      separate = true;
    else if (!have_n) {
      n = std::atoi(a.c_str());
      have_n = true;
    } else
      threads.push_back(std::atoi(a.c_str()));
  }
  if (threads.empty()) threads = {1, 2};
  const bool bad_threads = std::any_of(threads.begin(), threads.end(), [](int t) { return t < 1; });
  if (n < 4 || bad_threads || (interfoam != "run" && interfoam != "recorded" && interfoam != "skip")) {
    std::fprintf(stderr,
                 "usage: slosh_dam_break_bench [N (cells per side, >= 4)=160] [threads...=1 2] "
                 "[--sigma=S] [--cfl=C] [--interfoam=run|recorded|skip] [--interfoam-maxco=M] [--separate] [--no-load-cap]\n");
    return 2;
  }
  const double ts = std::sqrt(2 * 9.81 / kA), t_end = 3.0 / ts;
  double load[3] = {0, 0, 0};
  if (getloadavg(load, 3) > 0)
    std::printf("load average %.2f %.2f %.2f on %ld cores\n", load[0], load[1], load[2], sysconf(_SC_NPROCESSORS_ONLN));

  Run first;
  for (int th : threads) {
    Run r = run_fsdyn(n, th, sigma, cfl, t_end, ts);
    if (!r.ok) return 1;
    if (th == threads.front())
      first = r;
    else
      std::printf("  %d vs %d threads: speed-up %.2f (wall), CPU ratio %.2f\n", th, threads.front(),
                  first.wall / r.wall, r.cpu / first.cpu);
  }
  std::printf("front Z at Martin & Moyce T:");
  for (double T : kMmT) std::printf(" %.2f:%.3f", T, front_at(first.front, T));
  std::printf("\n");

  // interFoam on the same grid and end time: run, or the recorded run.
  const bool on_path = std::system("command -v interFoam > /dev/null 2>&1") == 0;
  char suffix[32] = "";
  if (maxco != 1) std::snprintf(suffix, sizeof suffix, "_maxco%g", maxco);
  const std::string recorded =
      std::string(FSDYN_BENCH_DIR) + "/results/interfoam_dam_break_" + std::to_string(n) + suffix + ".txt";
  Run of;
  const bool ran_interfoam = interfoam == "run" && on_path;  // else read the recorded file (unless skip)
  if (ran_interfoam) {
    of = run_interfoam(n, t_end, "open", 0.07, maxco);
    std::printf("interFoam v1912 %dx%d (run now, tutorial settings: open top, sigma 0.07, maxCo %g): ", n, n, maxco);
  } else if (interfoam != "skip") {
    of = read_interfoam(recorded);
    std::printf("interFoam v1912 %dx%d (recorded in bench/slosh/results/%s%s): ", n, n,
                recorded.substr(recorded.rfind('/') + 1).c_str(), on_path ? "" : "; interFoam not on the PATH");
  }
  if (of.ok) {
    std::printf("%ld steps, wall %.2f s, cpu %.2f s, %.3f us/cell/step (cpu)\n", of.steps, of.wall, of.cpu,
                of.cpu * 1e6 / (double(of.steps) * n * n));
    print_fronts("fsdyn / interFoam", first.front, of.front);
    std::printf("  target |dZ| <= 0.05; interFoam's front is cell-quantised, dx/a = %.3f\n", 4.0 / n);
    std::printf("ratio interFoam/fsdyn (%d thread): wall %.2f, cpu %.2f (target >= 10)\n", threads.front(),
                of.wall / first.wall, of.cpu / first.cpu);
  } else if (interfoam != "skip") {
    const std::string why = ran_interfoam ? "the interFoam run failed"
                                          : "no recording bench/slosh/results/" + recorded.substr(recorded.rfind('/') + 1);
    std::printf("no interFoam figures (%s)\n", why.c_str());
  }

  if (separate) {
    // Causes of the front difference, one change at a time.
    std::printf("-- separating the causes (fsdyn 1 thread) --\n");
    const Run no_sigma = run_fsdyn(n, threads.front(), 0, cfl, t_end, ts);
    const Run half_dt = run_fsdyn(n, threads.front(), sigma, 0.5 * cfl, t_end, ts);
    print_fronts("fsdyn sigma 0 / sigma", no_sigma.front, first.front);
    print_fronts("fsdyn cfl/2 / cfl", half_dt.front, first.front);
    if (of.ok) print_fronts("fsdyn cfl/2 / interFoam", half_dt.front, of.front);
    if (on_path && interfoam == "run") {
      const Run wall = run_interfoam(n, t_end, "wall", 0.07), open0 = run_interfoam(n, t_end, "open", 0);
      if (wall.ok && of.ok) print_fronts("interFoam closed lid / open", wall.front, of.front);
      if (wall.ok) print_fronts("fsdyn / interFoam closed lid", first.front, wall.front);
      if (open0.ok && of.ok) print_fronts("interFoam sigma 0 / sigma 0.07", open0.front, of.front);
    }
  }
  return 0;
}
