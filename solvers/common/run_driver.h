// RunDriver is the part of every solver's time loop that is not the solver's: landing steps on sample times,
// the end and stop checks, progress, and the outcome with the solver's wall time (docs/design.md "One run,
// start to end", hop 6). A solver's run reads
//
//   RunDriver run(ctx, end_time, sample_interval);
//   record(t0);
//   while (auto next = run.next_step(t, steps)) {       // nullopt when a stop ends the loop: run.outcome()
//     if (!solver.step(*next)) return run.finish(failed(...));   // the step length is at most *next
//     if (run.sample_due(t)) record(t);
//     run.progress(t, steps);
//   }
//   return run.finish(run.outcome());
//
// Samples land on k * sample_interval (the step is shortened to reach them; 0: a sample after every step) and
// on end_time. Stop requests are checked before every step (SolverContext::stop_requested). Fixed-step
// solvers call only the stop, progress and finish parts (should_stop, progress, finish).
//
// Thread safety: one driver per run, used from the thread that runs it.
#pragma once

#include <chrono>
#include <cstdint>
#include <optional>

#include "solvers/common/solver_context.h"

namespace fsdyn {

class RunDriver {
 public:
  // end_time > 0 (s); sample_interval >= 0 (s), 0 = a sample after every step.
  RunDriver(SolverContext& ctx, double end_time, double sample_interval);

  // Relative tolerance of "t reached a sample time or the end": 1e-12 of max(1, end_time) seconds.
  static constexpr double kLandingTolerance = 1e-12;
  // The shortest step the landing asks for, s: below it a sample time counts as reached.
  static constexpr double kMinLandingStep = 1e-14;

  // Before a step at time t after `steps` steps: the longest step that lands on the next sample time or the
  // end; nullopt when the loop must end (end reached: completed; stop requested: stopped), with outcome().
  std::optional<double> next_step(double t, int64_t steps);

  // True once the end is reached (t >= end_time within the tolerance).
  bool at_end(double t) const;

  // True (and the driver moves to the next sample time) when t reached the next sample time or the end.
  bool sample_due(double t);

  // True when a stop was requested; the outcome is then stopped at (steps, t).
  bool should_stop(double t, int64_t steps);

  // Reports progress t / end_time (rate-limited by the context).
  void progress(double t, int64_t steps);

  // The outcome next_step() or should_stop() ended the loop with.
  const SolverOutcome& outcome() const { return outcome_; }

  // Seconds of wall time since construction.
  double wall_seconds() const;

  // Sets the summary entry "wall_time" (wall_seconds()) and returns `out`.
  SolverOutcome finish(SolverOutcome out);

 private:
  double tolerance() const;

  SolverContext& ctx_;
  const double end_time_;
  const double sample_interval_;
  double next_sample_;
  SolverOutcome outcome_;
  const std::chrono::steady_clock::time_point wall0_ = std::chrono::steady_clock::now();
};

}  // namespace fsdyn
