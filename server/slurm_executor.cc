#include "server/slurm_executor.h"

#include <filesystem>
#include <map>
#include <set>
#include <sstream>

#include "jobs/kinds.h"
#include "server/log.h"
#include "server/subprocess.h"
#ifdef FSDYN_HAVE_RIG
#include "jobs/rig/sweep_points.h"
#endif

namespace fsdyn::server {
namespace {

std::vector<std::string> job_ids(const std::string& batch_job) {
  std::vector<std::string> ids;
  std::string id;
  std::istringstream in(batch_job);
  while (std::getline(in, id, ','))
    if (!id.empty()) ids.push_back(id);
  return ids;
}

std::string join(const std::vector<std::string>& v) {
  std::string out;
  for (const auto& s : v) out += (out.empty() ? "" : ",") + s;
  return out;
}

storage::RunError error_of(int code, std::string reason, std::string message) {
  storage::RunError e;
  e.code = code;
  e.reason = std::move(reason);
  e.message = std::move(message);
  return e;
}

// sbatch failures that say nothing about the run: try again next cycle instead of failing it.
bool transient_submit_failure(const CommandResult& r) {
  if (!r.started || r.timed_out) return true;
  for (const char* s : {"Unable to contact", "Socket timed out", "Zero Bytes were transmitted", "Resource temporarily"})
    if (r.err.find(s) != std::string::npos) return true;
  return false;
}

std::string default_worker_path() {
  std::error_code ec;
  const auto self = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) return "fsdyn-worker";
  return (self.parent_path() / "fsdyn-worker").string();
}

constexpr int kCodeAborted = 10, kCodeInvalidArgument = 3;

}  // namespace

int batch_cpus(const fsdyn::v1::RunSpec& spec) {
  if (spec.has_slosh()) return std::max(1, spec.slosh().numerics().threads());
  return 1;
}

int batch_ranks(const fsdyn::v1::RunSpec&) { return 1; }

SlurmExecutor::SlurmExecutor(storage::Store& store, ExecutorOptions options, SlurmOptions slurm)
    : store_(store), options_(std::move(options)), slurm_(std::move(slurm)) {
  if (slurm_.worker.empty()) slurm_.worker = default_worker_path();
  if (slurm_.log_dir.empty())
    slurm_.log_dir = (std::filesystem::path(slurm_.db_path).parent_path() / "fsdyn-slurm-logs").string();
  if (slurm_.poll_interval.count() < 50) slurm_.poll_interval = std::chrono::milliseconds(50);
}

SlurmExecutor::~SlurmExecutor() { shutdown(); }

void SlurmExecutor::start() {
  configure();
  std::lock_guard lock(mutex_);
  if (started_) return;
  started_ = true;
  thread_ = std::thread([this] { loop(); });
}

void SlurmExecutor::configure() {
  const CommandResult r = run_command({slurm_.scontrol, "show", "config"});
  if (r.ok()) {
    config_ = parse_scontrol_config(r.out);
  } else {
    log_event(LogLevel::kWarn, "slurm_config", {{"warning", "cannot read the cluster's configuration: " + r.describe(slurm_.scontrol)}});
  }
  if (slurm_.max_array_size > 0) config_.max_array_size = slurm_.max_array_size;
  std::error_code ec;
  std::filesystem::create_directories(slurm_.log_dir, ec);
  log_event(LogLevel::kInfo, "slurm_executor",
            {{"worker", slurm_.worker}, {"max_array_size", config_.max_array_size},
             {"status_query", config_.accounting ? "sacct" : "squeue"}, {"log_dir", slurm_.log_dir},
             {"partition", slurm_.partition}, {"poll_interval_ms", static_cast<int64_t>(slurm_.poll_interval.count())}});
}

void SlurmExecutor::wake() {
  {
    std::lock_guard lock(mutex_);
    woken_ = true;
  }
  wake_cv_.notify_one();
}

void SlurmExecutor::shutdown() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  wake_cv_.notify_all();
  if (thread_.joinable()) thread_.join();
}

bool SlurmExecutor::cancel(const std::string& run_id) {
  const auto run = store_.get_run(run_id);
  if (!run || run->batch_job.empty()) return false;
  // The store says CANCELLING (or CANCELLED if it was pending): the worker sees it on SIGTERM and ends the
  // run CANCELLED; a job killed before it could is ended CANCELLED by the next poll.
  scancel(run->batch_job);
  wake();
  return true;
}

void SlurmExecutor::scancel(const std::string& batch_job) {
  std::vector<std::string> argv = {slurm_.scancel};
  for (const auto& id : job_ids(batch_job)) argv.push_back(id);
  if (argv.size() == 1) return;
  const CommandResult r = run_command(argv);
  if (!r.ok()) log_event(LogLevel::kWarn, "slurm_scancel", {{"jobs", batch_job}, {"error", r.describe(slurm_.scancel)}});
}

void SlurmExecutor::loop() {
  while (true) {
    poll_once();
    std::unique_lock lock(mutex_);
    wake_cv_.wait_for(lock, slurm_.poll_interval, [this] { return woken_ || stopping_; });
    if (stopping_) return;
    woken_ = false;
  }
}

void SlurmExecutor::poll_once() {
  try {
    submit_queued();
    follow_jobs();
  } catch (const std::exception& e) {
    log_event(LogLevel::kError, "slurm_poll", {{"error", e.what()}});
  }
}

void SlurmExecutor::submit_queued() {
  for (int round = 0; round < 10; ++round) {
    const auto runs = store_.unsubmitted_runs(100);
    for (const auto& run : runs) {
      {
        std::lock_guard lock(mutex_);
        if (stopping_) return;
      }
      submit(run);
    }
    if (runs.size() < 100) return;
  }
}

void SlurmExecutor::end_run(const std::string& id, storage::RunState state, const storage::RunError& error,
                            const std::string& note) {
  const storage::Status st = store_.end_batch_run(id, state, error, note);
  log_event(st.ok() ? LogLevel::kWarn : LogLevel::kError, "run_finished",
            {{"run", id}, {"state", storage::to_string(state)}, {"reason", error.reason}, {"message", error.message},
             {"executor", "slurm"}, {"store_ok", st.ok()}});
}

void SlurmExecutor::submit(const storage::RunRecord& run) {
  if (run.attempt >= slurm_.max_attempts) {
    end_run(run.id, storage::RunState::kFailed,
            error_of(kCodeAborted, "TOO_MANY_ATTEMPTS",
                     "the run was started " + std::to_string(run.attempt) + " times without ending (" + run.note + ")"),
            "");
    return;
  }
  fsdyn::v1::RunSpec spec;
  const jobs::JobKind* kind = nullptr;
  if (!spec.ParseFromString(run.spec) || !(kind = jobs::find_job_kind(spec.kind_case()))) {
    end_run(run.id, storage::RunState::kFailed,
            error_of(13, "UNKNOWN_KIND", "this server cannot run kind '" + run.kind + "'"), "");
    return;
  }
  BatchJobRequest req;
  req.run_id = run.id;
  req.sbatch = slurm_.sbatch;
  req.worker = slurm_.worker;
  req.db_path = slurm_.db_path;
  req.artifact_dir = artifact_dir(run.id);
  req.log_dir = slurm_.log_dir;
  req.partition = slurm_.partition;
  req.account = slurm_.account;
  auto wall = run.max_wall_time_ms > 0 ? std::chrono::milliseconds(run.max_wall_time_ms) : options_.default_wall_time;
  if (wall > options_.max_wall_time) wall = options_.max_wall_time;
  req.wall_time_ms = wall.count();
  req.cpus = batch_cpus(spec);
  req.ranks = batch_ranks(spec);
  req.memory_bytes = kind->estimate ? kind->estimate(spec).memory_bytes : 0;
  req.signal_seconds = slurm_.signal_seconds;
  if (!req.artifact_dir.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(req.artifact_dir, ec);
  }

  std::vector<BatchJobRequest> requests;
  if (spec.has_sweep()) {
#ifdef FSDYN_HAVE_RIG
    const int64_t points = jobs::sweep_point_count(spec);
    const int64_t per_task = std::max<int64_t>(1, slurm_.points_per_task);
    for (const ArrayChunk& c : split_array((points + per_task - 1) / per_task, config_.max_array_size)) {
      BatchJobRequest r = req;
      r.array_tasks = c.tasks;
      r.point_offset = c.offset * per_task;
      r.points_per_task = per_task;
      r.memory_bytes = 0;  // one point: the worker's own footprint
      requests.push_back(r);
    }
#endif
  } else {
    requests.push_back(req);
  }
  std::vector<std::string> submitted;
  for (const auto& r : requests) {
    const CommandResult res = run_command(sbatch_command(r));
    const std::string job = res.ok() ? parse_sbatch_job_id(res.out) : std::string();
    if (job.empty()) {
      if (!submitted.empty()) scancel(join(submitted));
      if (transient_submit_failure(res)) {
        log_event(LogLevel::kWarn, "slurm_submit_retry", {{"run", run.id}, {"error", res.describe(slurm_.sbatch)}});
        return;  // stays QUEUED with no job: the next cycle tries again
      }
      end_run(run.id, storage::RunState::kFailed,
              error_of(kCodeInvalidArgument, "SUBMIT_FAILED", "Slurm refused the batch job: " + res.describe(slurm_.sbatch)),
              "");
      return;
    }
    submitted.push_back(job);
  }
  const std::string batch_job = join(submitted);
  const storage::Status st = store_.set_batch_job(run.id, batch_job);
  if (!st.ok()) {
    // Cancelled (or deleted) while sbatch ran: the job must not run.
    scancel(batch_job);
    log_event(LogLevel::kInfo, "slurm_submit_dropped", {{"run", run.id}, {"jobs", batch_job}, {"reason", st.message}});
    return;
  }
  log_event(LogLevel::kInfo, "run_submitted",
            {{"run", run.id}, {"kind", run.kind}, {"jobs", batch_job}, {"arrays", static_cast<int64_t>(requests.size())},
             {"attempt", run.attempt + 1}});
}

void SlurmExecutor::follow_jobs() {
  const auto live = store_.live_batch_runs();
  int running = 0;
  for (const auto& r : live)
    if (r.state == storage::RunState::kRunning || r.state == storage::RunState::kCancelling) ++running;
  running_ = running;
  if (live.empty()) return;
  std::set<std::string> ids;
  for (const auto& r : live)
    for (const auto& id : job_ids(r.batch_job)) ids.insert(id);
  const std::vector<std::string> id_list(ids.begin(), ids.end());
  const CommandResult res = run_command(config_.accounting ? sacct_command(slurm_.sacct, id_list)
                                                           : squeue_command(slurm_.squeue, id_list));
  std::vector<SlurmTask> tasks;
  if (res.ok()) {
    tasks = config_.accounting ? parse_sacct(res.out) : parse_squeue(res.out);
  } else if (!config_.accounting && res.started && res.err.find("Invalid job id specified") != std::string::npos) {
    // squeue says this when none of the ids is known any more: every job left the queue.
  } else {
    log_event(LogLevel::kWarn, "slurm_query", {{"error", res.describe(config_.accounting ? slurm_.sacct : slurm_.squeue)}});
    return;  // decide nothing on a failed query
  }
  std::map<std::string, std::vector<SlurmTask>> by_job;
  for (auto& t : tasks) by_job[t.job].push_back(std::move(t));
  for (const auto& r : live) {
    std::vector<SlurmTask> mine;
    for (const auto& id : job_ids(r.batch_job)) {
      auto it = by_job.find(id);
      if (it != by_job.end()) mine.insert(mine.end(), it->second.begin(), it->second.end());
    }
    const JobVerdict verdict = summarize_job(mine);
    if (verdict.phase == SlurmPhase::kPending || verdict.phase == SlurmPhase::kRunning) continue;
    // Read the run again after the query: a worker that ended it wrote its marker before its job ended.
    const auto now = store_.get_run(r.id);
    if (!now || now->batch_job != r.batch_job) continue;
    const BatchAction action = decide_batch_action(*now, verdict);
    switch (action.kind) {
      case BatchAction::Kind::kNone:
        break;
      case BatchAction::Kind::kEnd:
        end_run(r.id, action.state, action.error, now->note);
        break;
      case BatchAction::Kind::kRequeue: {
        scancel(r.batch_job);  // a requeued job must not run again beside the new attempt
        const storage::Status st = store_.requeue_batch_run(r.id, false, action.note);
        log_event(LogLevel::kWarn, "run_requeued", {{"run", r.id}, {"reason", action.note}, {"store_ok", st.ok()}});
        if (st.ok()) wake();
        break;
      }
    }
  }
}

}  // namespace fsdyn::server
