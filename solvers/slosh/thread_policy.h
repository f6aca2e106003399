// Thread policy of the sloshing solver (issue 17 item 1; docs/slosh.md, Threads): how many OpenMP threads a
// step uses, and how idle threads wait.
//
// Count: numerics.threads > 0 asks for at most that many; 0 (automatic) takes 1 thread below
// kAutoThreadsCells cells (measured: fewer cells do not pay for the fork-joins) and every core above. Either is
// capped by the cores that are idle: cores minus the load average not caused by this run (the 1-minute
// load, re-read every kLoadRecheckSeconds), at least 1, so an over-subscribed machine falls back to one
// thread instead of making the run slower than one thread.
//
// Wait policy: waiting OpenMP threads spin by default (libgomp: 300000 iterations) before sleeping, which on
// a loaded machine burns the core the other thread needs. The library sets OMP_WAIT_POLICY=PASSIVE for the
// process before the OpenMP runtime starts (unless the environment sets a policy), so no executable or test
// has to (thread_policy.cc says how).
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
  ThreadGovernor(int requested, std::size_t cells) : requested_(requested), cells_(cells) {}
  // Sets omp_set_num_threads for the calling thread when the count is due for a re-check.
  void apply();
  int threads() const { return threads_; }

 private:
  int requested_;
  std::size_t cells_;
  int threads_ = 0;  // 0: not chosen yet
  std::chrono::steady_clock::time_point checked_{};
};

}  // namespace fsdyn::slosh
