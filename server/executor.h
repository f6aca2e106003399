// Executor is what the service asks of whatever executes its queued runs (docs/design.md "Execution"):
// LocalExecutor below (threads in this process) or SlurmExecutor (server/slurm_executor.h: batch jobs on a
// cluster, --executor slurm). Thread-safe.
//
// LocalExecutor runs queued runs on a pool of worker threads inside the server process (docs/design.md
// "Execution"). Each worker claims the highest-priority oldest QUEUED run from the store, runs its JobKind
// into a RunContext and records the outcome: SUCCEEDED, FAILED (with the solver's reason, step and time) or
// CANCELLED. Cancellation and the wall-time limit are cooperative: the solver sees stop_requested().
//
// shutdown() drains: no new claims, running solvers are asked to stop, and a run interrupted that way is put
// back in the queue for the next start. Thread-safe.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "server/run_context.h"
#include "storage/store.h"

namespace fsdyn::server {

struct ExecutorOptions {
  int workers = 1;
  std::chrono::milliseconds default_wall_time{std::chrono::hours(1)};
  std::chrono::milliseconds max_wall_time{std::chrono::hours(24)};
  std::string artifact_root;  // per-run folders <root>/<run id>; empty = no artifacts
  // Runs of one owner running at once (0 = no limit): a worker passes over the queued runs of an owner at
  // the limit, which wait their turn (docs/operations.md "Limits").
  int64_t max_running_per_user = 0;
};

class Executor {
 public:
  virtual ~Executor() = default;
  virtual void start() = 0;
  // A run was queued: take it up soon.
  virtual void wake() = 0;
  // The store already records the cancel request; stops the run's execution. False if nothing ran it here.
  virtual bool cancel(const std::string& run_id) = 0;
  virtual void shutdown() = 0;
  virtual int running_count() const = 0;
  virtual int worker_count() const = 0;
  // <artifact_root>/<run id>: where the run's solver writes its field files; "" when artifacts are off.
  virtual std::string artifact_dir(const std::string& run_id) const = 0;
};

class LocalExecutor final : public Executor {
 public:
  LocalExecutor(storage::Store& store, ExecutorOptions options);
  ~LocalExecutor() override;

  void start() override;
  // A run was queued: wake an idle worker.
  void wake() override;
  // Asks a running run to stop as cancelled; false if it is not running here.
  bool cancel(const std::string& run_id) override;
  // Stops claiming, asks running solvers to stop, waits for the workers, requeues interrupted runs.
  void shutdown() override;
  int running_count() const override;
  int worker_count() const override { return options_.workers; }
  std::string artifact_dir(const std::string& run_id) const override {
    return options_.artifact_root.empty() ? std::string() : options_.artifact_root + "/" + run_id;
  }

 private:
  void worker_loop(int index);
  void execute(const storage::RunRecord& run);
  // Claims the next run that respects max_running_per_user and registers it as running, under claim_mutex_.
  std::optional<storage::RunRecord> claim(std::shared_ptr<StopSignal>* signal);

  storage::Store& store_;
  ExecutorOptions options_;
  std::vector<std::thread> threads_;
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  bool stopping_ = false;
  int pending_wakes_ = 0;
  struct Running {
    std::shared_ptr<StopSignal> signal;
    std::string owner;
  };
  std::map<std::string, Running> running_;
  std::mutex claim_mutex_;  // one claim at a time, so that two workers cannot both pass a per-user limit
};

}  // namespace fsdyn::server
