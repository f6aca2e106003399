#include "server/batch_worker.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <thread>

#include "jobs/kinds.h"
#include "server/run_context.h"
#include "server/run_convert.h"
#include "storage/store.h"
#ifdef FSDYN_HAVE_RIG
#include "jobs/rig/sweep_points.h"
#endif

namespace fsdyn::server {

std::atomic<int> g_worker_signal{0};

namespace {

constexpr int kCancelled = 1, kDeadlineExceeded = 4, kResourceExhausted = 8, kAborted = 10, kInternal = 13;

storage::RunError make_error(int code, std::string reason, std::string message, int64_t step, double time) {
  storage::RunError e;
  e.code = code;
  e.reason = std::move(reason);
  e.message = std::move(message);
  e.metadata["step"] = std::to_string(step);
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", time);
  e.metadata["time"] = buf;
  return e;
}

void say(const WorkerOptions& o, const std::string& what) {
  std::fprintf(stderr, "fsdyn-worker: run %s job %s: %s\n", o.run_id.c_str(), o.job.c_str(), what.c_str());
}

// Raises the run's stop signal when the store says CANCELLING or Slurm signalled the worker.
class StopWatcher {
 public:
  StopWatcher(storage::Store& store, std::string run_id, std::shared_ptr<StopSignal> signal)
      : store_(store), run_id_(std::move(run_id)), signal_(std::move(signal)), thread_([this] { watch(); }) {}
  ~StopWatcher() {
    done_ = true;
    thread_.join();
  }

 private:
  void watch() {
    while (!done_) {
      if (g_worker_signal.load() != 0) {
        // A cancel through fsdyn is scancel's SIGTERM too: the store tells the two apart.
        const auto run = store_.get_run(run_id_);
        signal_->raise(run && run->state == storage::RunState::kCancelling ? StopReason::kCancel : StopReason::kShutdown);
      } else if (const auto run = store_.get_run(run_id_); run && run->state == storage::RunState::kCancelling) {
        signal_->raise(StopReason::kCancel);
      }
      for (int i = 0; i < 4 && !done_ && g_worker_signal.load() == 0; ++i)
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
  }
  storage::Store& store_;
  std::string run_id_;
  std::shared_ptr<StopSignal> signal_;
  std::atomic<bool> done_{false};
  std::thread thread_;
};

struct Ending {
  bool requeue = false;
  storage::RunState state = storage::RunState::kSucceeded;
  storage::RunError error;
};

// The run's state from how its solver ended (the local executor's rules, server/executor.cc).
Ending ending_of(SolverOutcome outcome, const RunContext& ctx, StopReason reason, std::chrono::milliseconds wall) {
  Ending e;
  if (const storage::Status ws = ctx.status(); !ws.ok()) {
    const bool full = ws.code == storage::Status::Code::kResourceExhausted;
    outcome = SolverOutcome::failed(full ? "DISK_FULL" : "STORAGE_ERROR", "storing samples failed: " + ws.message,
                                    outcome.step, outcome.time);
  }
  switch (outcome.status) {
    case SolverStatus::kCompleted:
      return e;
    case SolverStatus::kStopped:
      if (reason == StopReason::kCancel) {
        e.state = storage::RunState::kCancelled;
        e.error = make_error(kCancelled, "CANCELLED", "cancelled by request", outcome.step, outcome.time);
      } else if (reason == StopReason::kWallTime) {
        e.state = storage::RunState::kFailed;
        e.error = make_error(kDeadlineExceeded, "WALL_TIME_EXCEEDED",
                             "run exceeded its wall-time limit of " + std::to_string(wall.count() / 1000.0) + " s",
                             outcome.step, outcome.time);
      } else if (reason == StopReason::kShutdown) {
        e.requeue = true;
      } else {
        e.state = storage::RunState::kFailed;
        e.error = make_error(kInternal, "STOPPED", "solver stopped without a stop request", outcome.step, outcome.time);
      }
      return e;
    case SolverStatus::kDiverged:
      e.state = storage::RunState::kFailed;
      e.error = make_error(kAborted, outcome.reason.empty() ? "SOLVER_DIVERGED" : outcome.reason, outcome.message,
                           outcome.step, outcome.time);
      return e;
    case SolverStatus::kFailed:
      e.state = storage::RunState::kFailed;
      e.error = make_error(outcome.reason == "DISK_FULL" ? kResourceExhausted : kAborted,
                           outcome.reason.empty() ? "SOLVER_FAILED" : outcome.reason, outcome.message, outcome.step,
                           outcome.time);
      return e;
  }
  return e;
}

SolverOutcome run_guarded(const std::function<SolverOutcome()>& f) {
  try {
    return f();
  } catch (const std::exception& ex) {
    return SolverOutcome::failed("INTERNAL", std::string("solver raised an exception: ") + ex.what(), 0, 0);
  } catch (...) {
    return SolverOutcome::failed("INTERNAL", "solver raised an unknown exception", 0, 0);
  }
}

// Runs the solver (or, for the array task that completes a sweep, the gather) and records the ending.
int execute(storage::Store& store, const WorkerOptions& o, const storage::RunRecord& run,
            const std::function<SolverOutcome(RunContext&)>& body) {
  auto signal = std::make_shared<StopSignal>();
  const auto wall = std::chrono::milliseconds(o.wall_time_ms > 0 ? o.wall_time_ms
                                              : run.max_wall_time_ms > 0 ? run.max_wall_time_ms
                                                                         : int64_t{3600000});
  // The attempt's wall time counts from its start in the store (for the gather of a sweep: the first task's).
  const double elapsed_s = std::max(0.0, (now_micros() - run.start_time) / 1e6);
  const auto started = std::chrono::steady_clock::now();
  const auto deadline =
      started + wall - std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(elapsed_s));
  std::string artifacts = o.artifact_dir;
  if (!artifacts.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(artifacts, ec);
    if (ec) artifacts.clear();
  }
  RunContext ctx(store, run.id, signal, deadline, artifacts);
  SolverOutcome outcome;
  {
    StopWatcher watcher(store, run.id, signal);
    outcome = run_guarded([&] { return body(ctx); });
  }
  try {
    ctx.flush();
  } catch (const std::exception& ex) {
    outcome = SolverOutcome::failed("STORAGE_ERROR", ex.what(), outcome.step, outcome.time);
  }
  Ending end = ending_of(outcome, ctx, signal->reason(), wall);
  if (end.requeue) {
    const storage::Status st = store.requeue_batch_run(
        run.id, false, "requeued: Slurm signalled batch job " + o.job + " (preempted, scancel, or near its time limit)");
    if (st.ok()) {
      say(o, "signalled: run requeued for a new attempt");
      return 0;
    }
    // Cancelled meanwhile: end it CANCELLED rather than run it again.
    end.state = storage::RunState::kCancelled;
    end.error = make_error(kCancelled, "CANCELLED", "cancelled by request", outcome.step, outcome.time);
  }
  if (end.state == storage::RunState::kSucceeded) {
    storage::Progress done;
    done.sim_time = outcome.time;
    done.fraction = 1.0;
    done.step = outcome.step;
    done.eta_seconds = 0;
    store.update_progress(run.id, done);
  }
  ctx.add_summary("wall_time", elapsed_s + std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count(),
                  "s");
  ctx.add_summary("samples_written", static_cast<double>(ctx.samples_written()), "1");
  fsdyn::v1::Run holder;
  *holder.mutable_summary() = ctx.summary();
  const std::string marker = std::string(storage::to_string(end.state)) + " by job " + o.job;
  storage::Status st = store.finish_batch_run(run.id, o.job, end.state, end.error, holder.SerializeAsString(), marker);
  if (!st.ok() && st.code == storage::Status::Code::kResourceExhausted)
    st = store.finish_batch_run(run.id, o.job, storage::RunState::kFailed,
                                make_error(kResourceExhausted, "DISK_FULL", "the run's outcome could not be stored: " + st.message, 0, 0),
                                std::string(), marker);
  if (!st.ok()) {
    say(o, "could not record the outcome: " + st.message);
    return st.code == storage::Status::Code::kFailedPrecondition ? 0 : 1;
  }
  say(o, std::string("ended ") + storage::to_string(end.state) + (end.error.reason.empty() ? "" : " " + end.error.reason));
  return 0;
}

}  // namespace

int run_batch_worker(const WorkerOptions& o) {
  storage::StoreOptions so;
  so.open_check = storage::StoreOptions::OpenCheck::kNone;  // fsdynd checked the file at its start
  storage::Status st;
  // A SQLite path or a postgresql:// URL: the store fsdynd runs on (docs/operations.md "Cluster").
  auto store = storage::Store::open_url(o.db_path, so, &st);
  if (!store) {
    say(o, "cannot open database " + o.db_path + ": " + st.message);
    return 1;
  }
  storage::RunRecord run;
  st = store->start_batch_run(o.run_id, o.job, o.array_task, &run);
  if (!st.ok()) {
    say(o, "nothing to run: " + st.message);
    return st.code == storage::Status::Code::kFailedPrecondition || st.code == storage::Status::Code::kNotFound ? 0 : 1;
  }
  fsdyn::v1::RunSpec spec;
  const jobs::JobKind* kind = nullptr;
  if (!spec.ParseFromString(run.spec) || !(kind = jobs::find_job_kind(spec.kind_case()))) {
    store->finish_batch_run(run.id, o.job, storage::RunState::kFailed,
                            make_error(kInternal, "UNKNOWN_KIND", "this worker cannot run kind '" + run.kind + "'", 0, 0),
                            std::string(), "FAILED by job " + o.job);
    return 0;
  }
  if (!o.array_task) {
    say(o, "started attempt " + std::to_string(run.attempt));
    return execute(*store, o, run, [&](RunContext& ctx) { return kind->run(spec, ctx); });
  }
#ifdef FSDYN_HAVE_RIG
  if (!spec.has_sweep()) {
    say(o, "an array task needs a sweep run, not " + run.kind);
    return 1;
  }
  const int64_t points = jobs::sweep_point_count(spec);
  if (o.point < 0 || o.point >= points) {
    say(o, "point " + std::to_string(o.point) + " is outside the sweep's " + std::to_string(points) + " points");
    return 1;
  }
  int64_t stored = 0;
  const int64_t last = std::min(points, o.point + std::max<int64_t>(1, o.points));
  for (int64_t point = o.point; point < last; ++point) {
    if (g_worker_signal.load() != 0 || run.state == storage::RunState::kCancelling) return 0;
    const std::string row = jobs::evaluate_sweep_point(spec, point);
    st = store->put_sweep_point(run.id, point, row, &stored);
    if (!st.ok()) {
      say(o, "point " + std::to_string(point) + " not stored: " + st.message);
      return st.code == storage::Status::Code::kFailedPrecondition ? 0 : 1;
    }
  }
  storage::Progress p;
  p.sim_time = static_cast<double>(stored);
  p.fraction = static_cast<double>(stored) / static_cast<double>(points);
  p.step = stored;
  store->update_progress(run.id, p);
  if (stored < points) {
    store->close();  // the progress update commits before the task ends
    return 0;
  }
  say(o, "stored the last of " + std::to_string(points) + " points: gathering");
  const double wall_s = std::max(0.0, (now_micros() - run.start_time) / 1e6);
  return execute(*store, o, run,
                 [&](RunContext& ctx) { return jobs::gather_sweep(spec, store->sweep_points(run.id), wall_s, ctx); });
#else
  say(o, "this build has no sweep kind");
  return 1;
#endif
}

}  // namespace fsdyn::server
