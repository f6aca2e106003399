// What Slurm says about the jobs of runs, and what it means for them (docs/operations.md "Cluster"): parsing
// of squeue and sacct output, the state mapping, and the decision for a run whose job has moved on. Pure
// functions, tested without a cluster (tests/cluster/slurm_status_test.cc).
//
// Mapping: PENDING -> the run stays QUEUED; RUNNING (and COMPLETING, SUSPENDED...) -> RUNNING, which the
// worker records itself as it starts; COMPLETED -> SUCCEEDED only if the worker wrote its completion marker
// (it ends the run itself), else FAILED NO_COMPLETION_MARKER; FAILED, OUT_OF_MEMORY, TIMEOUT, NODE_FAIL,
// BOOT_FAIL, DEADLINE -> FAILED with reason SLURM_<STATE>; CANCELLED -> CANCELLED when fsdyn asked for it,
// else FAILED SLURM_CANCELLED (scancel or a killed worker); PREEMPTED, REQUEUED -> requeued as a new attempt;
// a job that left the queue without a marker -> FAILED BATCH_JOB_LOST. Never stuck.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "storage/store.h"

namespace fsdyn::server {

enum class SlurmPhase { kPending, kRunning, kCompleted, kFailed, kCancelled, kRequeued, kGone };

// The phase of a Slurm job state name ("RUNNING", "CANCELLED by 0", "OUT_OF_MEMORY"); unknown names count as
// running (wait and see), so that a newer Slurm's states never end a run early.
SlurmPhase slurm_phase(const std::string& state);

// One job or array task as squeue or sacct lists it.
struct SlurmTask {
  std::string job;    // the job id, or the array's job id
  std::string task;   // array task id ("5", or a pending range "[6-999]"); empty for a plain job
  std::string state;  // first word: "CANCELLED by 0" -> "CANCELLED"
  std::string reason; // squeue's reason, sacct's exit code
};

// squeue --noheader --array --states=all --format='%F|%K|%T|%r' lines ("1234|N/A|RUNNING|None").
std::vector<SlurmTask> parse_squeue(const std::string& out);
// sacct --noheader --parsable2 --allocations --format=JobID,State,ExitCode lines ("1234_5|FAILED|1:0");
// job steps ("1234.batch") are skipped.
std::vector<SlurmTask> parse_sacct(const std::string& out);

// The argv of the one status query of a poll cycle for these job ids.
std::vector<std::string> squeue_command(const std::string& squeue, const std::vector<std::string>& jobs);
std::vector<std::string> sacct_command(const std::string& sacct, const std::vector<std::string>& jobs);

// What the cluster's configuration says (scontrol show config): MaxArraySize, and whether accounting is on
// (AccountingStorageType other than accounting_storage/none: sacct can answer).
struct SlurmConfig {
  int64_t max_array_size = 1001;
  bool accounting = false;
};
SlurmConfig parse_scontrol_config(const std::string& out);

// The state of one run's job (all the tasks of its arrays): running while any task is pending or running,
// else the worst ending (requeued, failed, cancelled, then completed). Gone when Slurm lists no task.
struct JobVerdict {
  SlurmPhase phase = SlurmPhase::kGone;
  std::string state;   // the Slurm state behind the phase ("TIMEOUT")
  std::string detail;  // e.g. "task 3 OUT_OF_MEMORY", exit code
  int64_t tasks = 0, running = 0, pending = 0;
};
JobVerdict summarize_job(const std::vector<SlurmTask>& tasks);

// What the server does for a run (as the store has it, read after the Slurm query) given its job's verdict.
struct BatchAction {
  enum class Kind { kNone, kEnd, kRequeue } kind = Kind::kNone;
  storage::RunState state = storage::RunState::kFailed;  // kEnd
  storage::RunError error;                                // kEnd
  std::string note;
};
BatchAction decide_batch_action(const storage::RunRecord& run, const JobVerdict& verdict);

}  // namespace fsdyn::server
