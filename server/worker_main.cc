// fsdyn-worker: runs one run of the store on a cluster node, as the batch job fsdynd --executor slurm
// submitted for it (server/batch_worker.h; docs/operations.md "Cluster").
//   fsdyn-worker --db PATH|URL [--artifact-dir DIR] [--point-offset N [--points-per-task K]] [--wall-time S] [--job ID] RUN_ID
// The job id comes from Slurm's environment (SLURM_ARRAY_JOB_ID, else SLURM_JOB_ID) unless --job is given;
// in a job array the sweep point is --point-offset + SLURM_ARRAY_TASK_ID.
#include <csignal>
#include <cstdlib>
#include <iostream>

#include <CLI/CLI.hpp>

#include "server/batch_worker.h"

namespace {
void on_stop_signal(int signal_number) { fsdyn::server::g_worker_signal.store(signal_number); }

std::string env(const char* name) {
  const char* v = std::getenv(name);
  return v ? v : "";
}
}  // namespace

int main(int argc, char** argv) {
  fsdyn::server::WorkerOptions o;
  int64_t point_offset = -1;
  double wall_time = 0;
  CLI::App app{"fsdyn-worker: runs one fsdyn run as a Slurm batch job"};
  app.add_option("--db", o.db_path, "The store fsdynd uses, as this node sees it: a SQLite file path or a postgresql:// URL")->required();
  app.add_option("--artifact-dir", o.artifact_dir, "The run's folder for field files");
  app.add_option("--point-offset", point_offset, "Job array task: the sweep point of task 0")->check(CLI::NonNegativeNumber);
  int64_t points_per_task = 1;
  app.add_option("--points-per-task", points_per_task, "Job array task: sweep points per task")->check(CLI::PositiveNumber);
  app.add_option("--job", o.job, "The batch job id (default: from Slurm's environment)");
  app.add_option("--wall-time", wall_time, "The run's wall-time limit as fsdynd resolved it, s (default: the run's own, or 1 h)")->check(CLI::NonNegativeNumber);
  app.add_option("run_id", o.run_id, "The run")->required();
  CLI11_PARSE(app, argc, argv);

  if (o.job.empty()) o.job = !env("SLURM_ARRAY_JOB_ID").empty() ? env("SLURM_ARRAY_JOB_ID") : env("SLURM_JOB_ID");
  if (o.job.empty()) {
    std::cerr << "fsdyn-worker: --job: no job id (not in a Slurm job: SLURM_JOB_ID is unset)\n";
    return 2;
  }
  if (point_offset >= 0) {
    const std::string task = env("SLURM_ARRAY_TASK_ID");
    if (task.empty()) {
      std::cerr << "fsdyn-worker: --point-offset: SLURM_ARRAY_TASK_ID is unset (not a job array task)\n";
      return 2;
    }
    o.array_task = true;
    o.point = point_offset + std::stoll(task) * points_per_task;
    o.points = points_per_task;
  }
  o.wall_time_ms = static_cast<int64_t>(wall_time * 1000);
  std::signal(SIGTERM, on_stop_signal);
  std::signal(SIGUSR1, on_stop_signal);
  std::signal(SIGINT, on_stop_signal);
  std::signal(SIGPIPE, SIG_IGN);
  return fsdyn::server::run_batch_worker(o);
}
