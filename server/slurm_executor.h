// SlurmExecutor runs each queued run as a Slurm batch job (fsdynd --executor slurm; docs/operations.md
// "Cluster"). One thread, once per poll interval (or at once when a run is queued):
//   1. submits the runs the queue holds with no job yet (sbatch; a sweep as job arrays, one point per task,
//      split under the cluster's MaxArraySize) and records the job id in the store;
//   2. asks Slurm about every live job in one query (sacct when accounting is on, squeue otherwise), and ends
//      or requeues the runs whose jobs ended without their worker's completion marker (server/slurm_status.h).
// The worker on the node (fsdyn-worker, server/worker_main.cc) marks the run RUNNING, writes its samples and
// ends it in the shared store itself. Cancel is scancel. shutdown() leaves the jobs running: the next fsdynd
// follows them from the store.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "fsdyn/v1/runs.pb.h"
#include "server/executor.h"
#include "server/slurm_sbatch.h"
#include "server/slurm_status.h"
#include "storage/store.h"

namespace fsdyn::server {

struct SlurmOptions {
  std::string partition, account;  // sbatch --partition / --account; empty = the cluster's defaults
  std::chrono::milliseconds poll_interval{std::chrono::seconds(2)};
  std::string worker;              // fsdyn-worker path on the nodes; empty = next to this fsdynd
  std::string db_path;             // the store as the nodes see it: SQLite path or postgresql:// URL
  std::string log_dir;             // job output files; empty = <database folder>/fsdyn-slurm-logs
  // The Slurm programs (a test may point them at fakes).
  std::string sbatch = "sbatch", squeue = "squeue", sacct = "sacct", scancel = "scancel", scontrol = "scontrol";
  int64_t max_array_size = 0;      // tasks per job array; 0 = the cluster's MaxArraySize
  int max_attempts = 3;            // a run requeued this often ends FAILED TOO_MANY_ATTEMPTS
  int signal_seconds = 60;         // --signal=B:USR1@S
  int64_t points_per_task = 1;     // sweep points per array task (1: one point per task)
};

// CPUs (--cpus-per-task) and MPI ranks a run asks for. Ranks: RunSpec has no rank count yet (no MPI
// decomposition exists), so this is 1; it is the hook where numerics.ranks > 1 turns into `srun -n R`.
int batch_cpus(const fsdyn::v1::RunSpec& spec);
int batch_ranks(const fsdyn::v1::RunSpec& spec);

class SlurmExecutor final : public Executor {
 public:
  SlurmExecutor(storage::Store& store, ExecutorOptions options, SlurmOptions slurm);
  ~SlurmExecutor() override;

  // configure(), then starts the poll thread.
  void start() override;
  // Reads the cluster's configuration (scontrol show config: MaxArraySize, accounting).
  void configure();
  void wake() override;
  bool cancel(const std::string& run_id) override;
  void shutdown() override;
  int running_count() const override { return running_.load(); }
  int worker_count() const override { return 0; }  // the cluster's nodes, not threads here
  std::string artifact_dir(const std::string& run_id) const override {
    return options_.artifact_root.empty() ? std::string() : options_.artifact_root + "/" + run_id;
  }
  // One cycle (submit, then query and act), as the poll thread runs it; for tests.
  void poll_once();

 private:
  void loop();
  void submit_queued();
  void submit(const storage::RunRecord& run);
  void follow_jobs();
  void end_run(const std::string& id, storage::RunState state, const storage::RunError& error, const std::string& note);
  void scancel(const std::string& batch_job);

  storage::Store& store_;
  ExecutorOptions options_;
  SlurmOptions slurm_;
  SlurmConfig config_;
  std::atomic<int> running_{0};
  std::thread thread_;
  std::mutex mutex_;
  std::condition_variable wake_cv_;
  bool woken_ = false;
  bool stopping_ = false;
  bool started_ = false;
};

}  // namespace fsdyn::server
