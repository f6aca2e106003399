#include "server/executor.h"

#include <filesystem>


#include "jobs/kinds.h"
#include "server/log.h"
#include "server/run_convert.h"

namespace fsdyn::server {

namespace {

// A run's error as stored: the canonical code of the outcome (base/status.h; the transports map it).
storage::RunError make_error(Status::Code code, std::string reason, std::string message, int64_t step, double time) {
  storage::RunError e;
  e.code = static_cast<int>(code);
  e.reason = std::move(reason);
  e.message = std::move(message);
  e.metadata["step"] = std::to_string(step);
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", time);
  e.metadata["time"] = buf;
  return e;
}

}  // namespace

LocalExecutor::LocalExecutor(storage::Store& store, ExecutorOptions options) : store_(store), options_(std::move(options)) {
  if (options_.workers < 1) options_.workers = 1;
}

LocalExecutor::~LocalExecutor() { shutdown(); }

void LocalExecutor::start() {
  for (int i = 0; i < options_.workers; ++i) threads_.emplace_back([this, i] { worker_loop(i); });
}

void LocalExecutor::wake() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    ++pending_wakes_;
  }
  wake_.notify_one();
}

bool LocalExecutor::cancel(const std::string& run_id) {
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = running_.find(run_id);
  if (it == running_.end()) return false;
  it->second.signal->raise(StopReason::kCancel);
  return true;
}

int LocalExecutor::running_count() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return static_cast<int>(running_.size());
}

void LocalExecutor::shutdown() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (stopping_ && threads_.empty()) return;
    stopping_ = true;
    for (auto& [id, r] : running_) r.signal->raise(StopReason::kShutdown);
  }
  wake_.notify_all();
  for (auto& t : threads_)
    if (t.joinable()) t.join();
  threads_.clear();
}

void LocalExecutor::worker_loop(int index) {
  while (true) {
    {
      std::unique_lock<std::mutex> lock(mutex_);
      if (stopping_) return;
      if (pending_wakes_ == 0) wake_.wait_for(lock, std::chrono::milliseconds(500));
      if (stopping_) return;
      if (pending_wakes_ > 0) --pending_wakes_;
    }
    // Drain the queue before sleeping again.
    while (true) {
      {
        std::lock_guard<std::mutex> lock(mutex_);
        if (stopping_) return;
      }
      std::shared_ptr<StopSignal> signal;
      std::optional<storage::RunRecord> run = claim(&signal);
      if (!run) break;
      log_event(LogLevel::kInfo, "run_started", {{"run", run->id}, {"kind", run->kind}, {"owner", run->owner}, {"worker", index}, {"attempt", run->attempt}});
      execute(*run);
      // A run of an owner that was at its limit may be claimable now.
      if (options_.max_running_per_user > 0) wake();
    }
  }
}

std::optional<storage::RunRecord> LocalExecutor::claim(std::shared_ptr<StopSignal>* signal) {
  std::lock_guard<std::mutex> claim_lock(claim_mutex_);
  std::vector<std::string> skip;
  if (options_.max_running_per_user > 0) {
    std::lock_guard<std::mutex> lock(mutex_);
    std::map<std::string, int64_t> per_owner;
    for (const auto& [id, r] : running_) ++per_owner[r.owner];
    for (const auto& [owner, n] : per_owner)
      if (n >= options_.max_running_per_user) skip.push_back(owner);
  }
  std::optional<storage::RunRecord> run = store_.claim_next_run(skip);
  if (!run) return run;
  *signal = std::make_shared<StopSignal>();
  std::lock_guard<std::mutex> lock(mutex_);
  running_[run->id] = Running{*signal, run->owner};
  if (stopping_) (*signal)->raise(StopReason::kShutdown);
  return run;
}

void LocalExecutor::execute(const storage::RunRecord& run) {
  std::shared_ptr<StopSignal> signal;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    signal = running_.at(run.id).signal;
  }
  // A cancel that arrived between claim and registration.
  if (auto now = store_.get_run(run.id); now && now->state == storage::RunState::kCancelling) signal->raise(StopReason::kCancel);

  auto wall = run.max_wall_time_ms > 0 ? std::chrono::milliseconds(run.max_wall_time_ms) : options_.default_wall_time;
  if (wall > options_.max_wall_time) wall = options_.max_wall_time;
  std::string artifacts;
  if (!options_.artifact_root.empty()) {
    std::error_code ec;
    artifacts = (std::filesystem::path(options_.artifact_root) / run.id).string();
    std::filesystem::create_directories(artifacts, ec);
    if (ec) artifacts.clear();
  }
  RunContext ctx(store_, run.id, signal, std::chrono::steady_clock::now() + wall, artifacts);
  const auto started = std::chrono::steady_clock::now();

  storage::RunState state = storage::RunState::kSucceeded;
  storage::RunError error;
  bool requeue = false;
  fsdyn::v1::RunSpec spec;
  const jobs::JobKind* kind = nullptr;
  if (!spec.ParseFromString(run.spec) || !(kind = jobs::find_job_kind(spec.kind_case()))) {
    state = storage::RunState::kFailed;
    error = make_error(Status::Code::kInternal, "UNKNOWN_KIND", "this server cannot run kind '" + run.kind + "'", 0, 0);
  } else {
    SolverOutcome outcome;
    try {
      // The worker's one conversion of the stored spec (validated when it was created).
      StatusOr<jobs::PreparedRun> prepared = kind->prepare(spec);
      outcome = prepared.ok() ? prepared->run(ctx)
                              : SolverOutcome::failed("INVALID_SPEC", "the stored spec no longer prepares: " +
                                                                          prepared.status().message, 0, 0);
    } catch (const std::exception& ex) {
      outcome = SolverOutcome::failed("INTERNAL", std::string("solver raised an exception: ") + ex.what(), 0, 0);
    } catch (...) {
      outcome = SolverOutcome::failed("INTERNAL", "solver raised an unknown exception", 0, 0);
    }
    try {
      ctx.flush();
    } catch (const std::exception& ex) {
      outcome = SolverOutcome::failed("STORAGE_ERROR", ex.what(), outcome.step, outcome.time);
    }
    // Samples that could not be stored fail the run whatever the solver said: its history is incomplete.
    if (const Status ws = ctx.status(); !ws.ok()) {
      const bool full = ws.code == Status::Code::kResourceExhausted;
      const bool misuse = ws.code == Status::Code::kInternal;  // the solver broke the SolverContext contract
      outcome = SolverOutcome::failed(full ? "DISK_FULL" : (misuse ? "INTERNAL" : "STORAGE_ERROR"),
                                      std::string(full ? "the database is full (its disk, or --db-max-bytes); samples from t = "
                                                       : "storing samples failed; samples from t = ") +
                                          std::to_string(outcome.time) + " on may be missing: " + ws.message,
                                      outcome.step, outcome.time);
    }
    switch (outcome.status) {
      case SolverStatus::kCompleted: {
        state = storage::RunState::kSucceeded;
        // A solver that reported no (or partial) progress still ends at 100 %.
        storage::Progress done;
        done.sim_time = outcome.time;
        done.fraction = 1.0;
        done.step = outcome.step;
        done.eta_seconds = 0;
        done.update_time = now_micros();
        store_.update_progress(run.id, done);
        break;
      }
      case SolverStatus::kStopped:
        switch (signal->reason()) {
          case StopReason::kCancel:
            state = storage::RunState::kCancelled;
            error = make_error(Status::Code::kCancelled, "CANCELLED", "cancelled by request", outcome.step, outcome.time);
            break;
          case StopReason::kWallTime:
            state = storage::RunState::kFailed;
            error = make_error(Status::Code::kDeadlineExceeded, "WALL_TIME_EXCEEDED",
                               "run exceeded its wall-time limit of " + std::to_string(wall.count() / 1000.0) + " s",
                               outcome.step, outcome.time);
            break;
          case StopReason::kShutdown:
            requeue = true;
            break;
          case StopReason::kStorage:  // replaced by the DISK_FULL / STORAGE_ERROR outcome above
          case StopReason::kNone:
            state = storage::RunState::kFailed;
            error = make_error(Status::Code::kInternal, "STOPPED", "solver stopped without a stop request", outcome.step,
                               outcome.time);
            break;
        }
        break;
      case SolverStatus::kDiverged:
        state = storage::RunState::kFailed;
        error = make_error(Status::Code::kAborted, outcome.reason.empty() ? "SOLVER_DIVERGED" : outcome.reason,
                           outcome.message, outcome.step, outcome.time);
        break;
      case SolverStatus::kFailed:
        state = storage::RunState::kFailed;
        error = make_error(outcome.reason == "DISK_FULL" ? Status::Code::kResourceExhausted : Status::Code::kAborted,
                           outcome.reason.empty() ? "SOLVER_FAILED" : outcome.reason, outcome.message, outcome.step,
                           outcome.time);
        break;
    }
  }
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  ctx.add_summary("wall_time", wall_s, "s");
  ctx.add_summary("samples_written", static_cast<double>(ctx.samples_written()), "1");

  {
    std::lock_guard<std::mutex> lock(mutex_);
    running_.erase(run.id);
  }
  if (requeue) {
    if (store_.requeue_run(run.id, "requeued: server shut down while the run was RUNNING").ok()) {
      log_event(LogLevel::kInfo, "run_requeued", {{"run", run.id}, {"reason", "shutdown"}});
      return;
    }
    // requeue_run refuses a CANCELLING run (cancelled during the drain): end it CANCELLED, do not rerun it.
    state = storage::RunState::kCancelled;
    error = make_error(Status::Code::kCancelled, "CANCELLED", "cancelled while the server shut down", 0, 0);
  }
  fsdyn::v1::Run holder;
  *holder.mutable_summary() = ctx.summary();
  auto st = store_.finish_run(run.id, state, error, holder.SerializeAsString());
  if (!st.ok() && st.code != storage::Status::Code::kNotFound) {
    // A full database may still take the state change without the summary (an in-place row update): a run
    // must never stay RUNNING because its outcome did not fit.
    storage::RunError fallback = error;
    if (state == storage::RunState::kSucceeded) {
      state = storage::RunState::kFailed;
      fallback = make_error(Status::Code::kResourceExhausted, "DISK_FULL", "the run's outcome could not be stored: " + st.message, 0, 0);
    }
    st = store_.finish_run(run.id, state, fallback, std::string());
  }
  log_event(state == storage::RunState::kSucceeded ? LogLevel::kInfo : LogLevel::kWarn, "run_finished",
            {{"run", run.id},
             {"state", storage::to_string(state)},
             {"reason", error.reason},
             {"message", error.message},
             {"wall_time_s", wall_s},
             {"samples", ctx.samples_written()},
             {"store_ok", st.ok()}});
}

}  // namespace fsdyn::server
