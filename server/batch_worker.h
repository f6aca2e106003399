// The node side of a run executed as a Slurm batch job (fsdyn-worker, server/worker_main.cc; docs/operations.md
// "Cluster"). The worker opens the shared store itself (not through fsdynd's start-up: it takes no owner
// lock and runs no open check), marks the run RUNNING as its job's attempt, runs the solver into a
// RunContext (samples and progress go to the store, where fsdynd streams them from), and ends the run with
// its completion marker. A sweep array task evaluates its point and stores the row; the task that stores
// the last point gathers them all into the run.
//
// Stop requests: the store saying CANCELLING (fsdyn cancel) ends the run CANCELLED; SIGTERM or SIGUSR1 from
// Slurm (scancel of the job, preemption, the --signal before the time limit) requeue the run in the store for
// a new attempt, unless it is being cancelled. The run's own wall-time limit ends it FAILED
// WALL_TIME_EXCEEDED, as on the local executor.
#pragma once

#include <atomic>
#include <cstdint>
#include <string>

namespace fsdyn::server {

struct WorkerOptions {
  std::string db_path;
  std::string run_id;
  std::string job;            // the Slurm job id (SLURM_ARRAY_JOB_ID or SLURM_JOB_ID)
  std::string artifact_dir;   // the run's folder; empty = none
  bool array_task = false;    // a task of a sweep's job array
  int64_t point = 0;          // array task: its first sweep point (point offset + task id x points per task)
  int64_t points = 1;         // array task: how many points from there (fewer at the sweep's end)
  int64_t wall_time_ms = 0;   // the limit fsdynd resolved; 0 = the run's own, else 1 h
};

// Set by the worker's SIGTERM / SIGUSR1 handlers; read by run_batch_worker.
extern std::atomic<int> g_worker_signal;

// Runs the worker; returns its exit code: 0 when the run's outcome (or its requeue) is recorded, or when the
// job has nothing to run (the run was cancelled or taken by another attempt meanwhile); 1 when the store
// cannot be opened or written. Messages go to stderr (the job's output file).
int run_batch_worker(const WorkerOptions& options);

}  // namespace fsdyn::server
