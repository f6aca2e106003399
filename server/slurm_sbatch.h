// The sbatch command line of a run (docs/operations.md "Cluster"): pure functions, so that what is
// submitted can be checked without a cluster (tests/cluster/slurm_sbatch_test.cc).
//
// A run becomes one batch job named after the run id: --time from its wall-time limit (plus a minute, so that
// fsdyn's own limit ends it first, WALL_TIME_EXCEEDED, with its history kept), --cpus-per-task from its
// threads, --mem from its estimate, --signal=B:USR1@S (the worker records its state and requeues the run
// when Slurm is about to kill the job), --no-requeue (the server decides about new attempts). The job runs
// `fsdyn-worker` with exec, so that the worker is the batch step and gets the signals. A sweep becomes job
// arrays, one point per task, split under the cluster's MaxArraySize.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace fsdyn::server {

struct BatchJobRequest {
  std::string run_id;
  std::string sbatch = "sbatch";  // program
  std::string worker;             // path of fsdyn-worker on the nodes
  std::string db_path;            // the store (SQLite path or postgresql:// URL), as the nodes see it
  std::string artifact_dir;       // the run's artifact folder; empty = none
  std::string log_dir;            // where Slurm writes the job's stdout/stderr (<log_dir>/<run id>-<job>.out)
  std::string partition, account; // empty = the cluster's default
  int64_t wall_time_ms = 3600000;
  int cpus = 1;
  double memory_bytes = 0;        // estimate of the solver's peak
  int ranks = 1;                  // > 1: the worker is started by `srun -n ranks` (MPI hook, docs/operations.md)
  int signal_seconds = 60;        // --signal lead time before the time limit
  // Arrays (sweeps): task k of this job (0 <= k < array_tasks) evaluates points point_offset + k *
  // points_per_task onwards, points_per_task of them (fewer at the sweep's end). 0 tasks = no array.
  int64_t array_tasks = 0;
  int64_t point_offset = 0;
  int64_t points_per_task = 1;
};

// Minutes for --time: the wall-time limit rounded up, plus one.
int64_t batch_time_minutes(int64_t wall_time_ms);
// MiB for --mem: the estimate plus the worker's own footprint (64 MiB), at least 256.
int64_t batch_memory_mib(double estimate_bytes);
// argv of sbatch (argv[0] = request.sbatch); stdout of a successful call is "JOBID[;CLUSTER]" (--parsable).
std::vector<std::string> sbatch_command(const BatchJobRequest& request);
// The shell command the job runs (sbatch --wrap): exec [srun -n R] worker --db ... RUN_ID, each word quoted.
std::string batch_job_command(const BatchJobRequest& request);
// The job id in sbatch --parsable output ("1234" of "1234;cluster\n"); empty when there is none.
std::string parse_sbatch_job_id(const std::string& out);

// One job array of a split sweep: tasks 0..tasks-1 evaluate points offset..offset+tasks-1.
struct ArrayChunk {
  int64_t offset = 0;
  int64_t tasks = 0;
};
// Splits `points` into arrays of at most max_array_size tasks (Slurm's task ids must be < MaxArraySize).
std::vector<ArrayChunk> split_array(int64_t points, int64_t max_array_size);

// Single-quoted for a POSIX shell.
std::string shell_quote(const std::string& word);

}  // namespace fsdyn::server
