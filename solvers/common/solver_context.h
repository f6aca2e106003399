// SolverContext is the one seam between a solver and whatever runs it (the service's worker, a test, a
// benchmark). A solver declares its output channels, emits samples row by row, checks the stop flag every
// step and reports progress; it never knows about protobuf, gRPC or SQLite (docs/design.md, "Layers").
//
// Threading: a solver calls its context from the thread that runs it (and, for solvers that use threads
// inside a step, only from that thread). Implementations must make stop_requested() cheap and safe to call
// while another thread requests the stop.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace fsdyn {

// One output channel of a run: a scalar time history such as "theta1" in "rad".
struct ChannelInfo {
  std::string name;         // [a-z0-9_.]+, unique within a run
  std::string unit;         // SI symbol ("rad", "m/s", "N m", "1" for dimensionless)
  std::string description;  // one line for listings
};

// Why a solver stopped. Anything but kCompleted ends the run FAILED or CANCELLED; what was recorded stays.
enum class SolverStatus {
  kCompleted,  // reached its end time / finished its analysis
  kStopped,    // stop_requested() became true (cancel, deadline, shutdown); not an error
  kDiverged,   // non-finite state, blow-up, Newton failure: reason "SOLVER_DIVERGED"
  kFailed,     // any other failure (e.g. "TIME_STEP_UNDERFLOW", "COLLAR_CONTACT" when told to stop)
};

struct SolverOutcome {
  SolverStatus status = SolverStatus::kCompleted;
  std::string reason;   // UPPER_SNAKE_CASE, e.g. "SOLVER_DIVERGED"; empty when completed
  std::string message;  // human readable, names what happened
  int64_t step = 0;     // step at which the solver stopped (or the last step)
  double time = 0.0;    // simulated time at which it stopped, s

  static SolverOutcome completed(int64_t step, double time) {
    return {SolverStatus::kCompleted, "", "", step, time};
  }
  static SolverOutcome stopped(int64_t step, double time) {
    return {SolverStatus::kStopped, "STOPPED", "stop requested", step, time};
  }
  static SolverOutcome diverged(std::string message, int64_t step, double time) {
    return {SolverStatus::kDiverged, "SOLVER_DIVERGED", std::move(message), step, time};
  }
  static SolverOutcome failed(std::string reason, std::string message, int64_t step, double time) {
    return {SolverStatus::kFailed, std::move(reason), std::move(message), step, time};
  }
};

// A scalar or text result of the whole run (eigenvalues, verdicts, peak values, wall time...).
struct SummaryValue {
  std::string key;
  double number = 0.0;
  std::string text;  // used when non-empty; otherwise number
  std::string unit;
};

class SolverContext {
 public:
  virtual ~SolverContext() = default;

  // Declares the run's channels, once, before the first record(). Samples of a run share one time axis.
  virtual void declare_channels(std::vector<ChannelInfo> channels) = 0;

  // Appends one sample of every declared channel at time t (values in declaration order). t must not
  // decrease between calls. For non-time results (a sweep map, a mode table) t is the row index.
  virtual void record(double t, std::span<const double> values) = 0;

  // Adds or replaces a summary entry of the run.
  virtual void set_summary(SummaryValue value) = 0;

  // True once the run must end (cancel, wall-time limit, shutdown). Check it at least once per step;
  // when true return SolverOutcome::stopped(...) promptly (within 1 s of wall time).
  virtual bool stop_requested() const = 0;

  // Progress for watchers: simulated time reached (s), fraction done in [0, 1], steps taken.
  // Cheap to call every step; implementations rate-limit.
  virtual void report_progress(double sim_time, double fraction, int64_t step) = 0;

  // A directory where the solver may write field files (VTK, .pvd). Empty when artifacts are disabled.
  virtual std::string artifact_dir() const = 0;

  // Informational log line (shown in server logs under the run id).
  virtual void log(std::string_view message) = 0;
};

}  // namespace fsdyn
