#include "solvers/common/run_driver.h"

#include <algorithm>

namespace fsdyn {

RunDriver::RunDriver(SolverContext& ctx, double end_time, double sample_interval)
    : ctx_(ctx),
      end_time_(end_time),
      sample_interval_(sample_interval),
      next_sample_(sample_interval > 0 ? sample_interval : 0),
      outcome_(SolverOutcome::completed(0, 0)) {}

double RunDriver::tolerance() const { return kLandingTolerance * std::max(1.0, end_time_); }

bool RunDriver::at_end(double t) const { return t >= end_time_ * (1 - kLandingTolerance); }

std::optional<double> RunDriver::next_step(double t, int64_t steps) {
  if (at_end(t)) {
    outcome_ = SolverOutcome::completed(steps, t);
    return std::nullopt;
  }
  if (should_stop(t, steps)) return std::nullopt;
  double limit = end_time_ - t;
  if (sample_interval_ > 0) limit = std::min(limit, next_sample_ - t);
  return std::max(limit, kMinLandingStep);
}

bool RunDriver::sample_due(double t) {
  const bool due = sample_interval_ <= 0 || t >= next_sample_ - tolerance() || at_end(t);
  if (due)
    while (sample_interval_ > 0 && next_sample_ <= t + tolerance()) next_sample_ += sample_interval_;
  return due;
}

bool RunDriver::should_stop(double t, int64_t steps) {
  if (!ctx_.stop_requested()) return false;
  outcome_ = SolverOutcome::stopped(steps, t);
  return true;
}

void RunDriver::progress(double t, int64_t steps) { ctx_.report_progress(t, std::min(1.0, t / end_time_), steps); }

double RunDriver::wall_seconds() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0_).count();
}

SolverOutcome RunDriver::finish(SolverOutcome out) {
  ctx_.set_summary({"wall_time", wall_seconds(), "", "s"});
  return out;
}

}  // namespace fsdyn
