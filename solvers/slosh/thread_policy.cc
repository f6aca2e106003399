#include "solvers/slosh/thread_policy.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace fsdyn::slosh {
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
  if (wanted == 1 || !cap_by_load_)
    threads_ = wanted;
  else
    threads_ = choose_thread_count(requested_, cells_, online_cores(), load_average(), threads_);
#ifdef _OPENMP
  omp_set_num_threads(threads_);
#endif
}

}  // namespace fsdyn::slosh
