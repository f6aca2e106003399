#include "solvers/slosh/thread_policy.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace fsdyn::slosh {
namespace {

// libgomp reads OMP_WAIT_POLICY once, in its own constructor, which the dynamic loader runs before the
// program's constructors and main; only functions in the executable's .preinit_array run earlier (System V
// ABI, "Initialization and Termination Functions"). This object is linked into every program that uses the
// solver (SloshSolver calls ThreadGovernor), so its entry goes with it. An explicit OMP_WAIT_POLICY or
// GOMP_SPINCOUNT in the environment wins (setenv with overwrite 0, and no change when either is set).
void choose_passive_wait(int, char**, char**) {
  if (!std::getenv("OMP_WAIT_POLICY") && !std::getenv("GOMP_SPINCOUNT")) setenv("OMP_WAIT_POLICY", "PASSIVE", 0);
}
[[gnu::used, gnu::section(".preinit_array")]] void (*const kPreinitPassiveWait)(int, char**, char**) =
    &choose_passive_wait;

}  // namespace

int choose_thread_count(int requested, std::size_t cells, int cores, double load, int own) {
  cores = std::max(cores, 1);
  const int wanted = requested > 0 ? requested : (cells < kAutoThreadsCells ? 1 : cores);
  // Load from other processes, rounded to the nearest whole thread.
  const double others = std::max(0.0, load - std::max(own, 0));
  const int idle = std::max(1, cores - int(std::lround(others)));
  return std::max(1, std::min(wanted, idle));
}

int online_cores() {
  const long n = sysconf(_SC_NPROCESSORS_ONLN);
  return n > 0 ? int(n) : 1;
}

double load_average() {
  double l[1] = {0};
  return getloadavg(l, 1) == 1 ? l[0] : 0.0;
}

void ThreadGovernor::apply() {
  const auto now = std::chrono::steady_clock::now();
  if (threads_ > 0 && std::chrono::duration<double>(now - checked_).count() < kLoadRecheckSeconds) {
#ifdef _OPENMP
    // The count is per calling thread (an OpenMP ICV); a run may move between threads (flex coupling).
    if (omp_get_max_threads() != threads_) omp_set_num_threads(threads_);
#endif
    return;
  }
  checked_ = now;
  const int wanted = requested_ > 0 ? requested_ : (cells_ < kAutoThreadsCells ? 1 : online_cores());
  // A single thread needs no load figure (and no system call).
  threads_ = wanted == 1 ? 1 : choose_thread_count(requested_, cells_, online_cores(), load_average(), threads_);
#ifdef _OPENMP
  omp_set_num_threads(threads_);
#endif
}

}  // namespace fsdyn::slosh
