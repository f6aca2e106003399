// Thread policy of the sloshing solver (issue 17 item 1; docs/slosh.md, Threads): how many OpenMP threads a
// step uses, and how idle threads wait.
//
// Count: numerics.threads > 0 asks for at most that many; 0 (automatic) takes 1 thread below
// kAutoThreadsCells cells (measured: fewer cells do not pay for the fork-joins) and every core above. Either is
// capped by the cores that are idle: cores minus the load average not caused by this run (the 1-minute
// load, re-read every kLoadRecheckSeconds), at least 1, so an over-subscribed machine falls back to one
// thread instead of making the run slower than one thread.
//
// Wait policy: waiting OpenMP threads spin (libgomp: 300000 iterations) before they sleep, unless
// OMP_WAIT_POLICY=PASSIVE is set (`make test` and the dam-break benchmark set it). The library cannot set it
// itself: libgomp reads its environment in its constructor, after libc's own initialiser has reset environ
// to the original block, so even a .preinit_array setenv is not seen (measured with libgomp's
// OMP_DISPLAY_ENV=VERBOSE: GOMP_SPINCOUNT stays 300000). Spinning only hurts when the cores are taken, and
// then the count above is 1 and nothing spins.
//
// Thread safety: the functions are pure or read process-wide state; ThreadGovernor is per solver.
#pragma once

#include <chrono>
#include <cstddef>

namespace fsdyn::slosh {

inline constexpr std::size_t kAutoThreadsCells = 100'000;
inline constexpr double kLoadRecheckSeconds = 2.0;

// Threads for a run of `cells` cells: requested (0 = automatic) capped by the idle cores, where `load` is
// the 1-minute load average and `own` the threads this run has been using (they are part of the load).
int choose_thread_count(int requested, std::size_t cells, int cores, double load, int own);

// Cores online and the 1-minute load average (0 when unknown).
int online_cores();
double load_average();

// Re-applies choose_thread_count to the calling thread's OpenMP team size, at most every
// kLoadRecheckSeconds.
class ThreadGovernor {
 public:
  // cap_by_load false: the requested (or automatic) count whatever the load (benchmarks of the scaling).
  ThreadGovernor(int requested, std::size_t cells, bool cap_by_load = true)
      : requested_(requested), cells_(cells), cap_by_load_(cap_by_load) {}
  // Sets omp_set_num_threads for the calling thread when the count is due for a re-check.
  void apply();
  int threads() const { return threads_; }

 private:
  int requested_;
  std::size_t cells_;
  bool cap_by_load_;
  int threads_ = 0;  // 0: not chosen yet
  std::chrono::steady_clock::time_point checked_{};
};

}  // namespace fsdyn::slosh
