// squeue / sacct / scontrol output parsing, the Slurm state -> fsdyn state mapping, and the decision for a
// run whose job has moved on (server/slurm_status.h). The squeue lines are what Slurm 22.05 printed on the
// test cluster (tests/cluster/start_slurm.sh) for a plain job and a 4-task array; the sacct lines follow
// sacct(1)'s --parsable2 form (accounting is off on the test cluster). The mapping is the one of issue 16
// part 2 (docs/operations.md "Cluster").
#include <gtest/gtest.h>

#include "server/slurm_status.h"

namespace fsdyn::server {
namespace {

using storage::RunState;

TEST(SlurmStatus, SqueueLinesOfAJobAndAnArray) {
  const std::string out =
      "2|1|RUNNING|None\n"
      "1|N/A|RUNNING|None\n"
      "2|0|COMPLETED|None\n"
      "2|2|PENDING|Resources\n"
      "\n";
  const auto t = parse_squeue(out);
  ASSERT_EQ(t.size(), 4u);
  EXPECT_EQ(t[0].job, "2");
  EXPECT_EQ(t[0].task, "1");
  EXPECT_EQ(t[1].job, "1");
  EXPECT_EQ(t[1].task, "");
  EXPECT_EQ(t[3].state, "PENDING");
  EXPECT_EQ(t[3].reason, "Resources");
}

TEST(SlurmStatus, SacctSkipsStepsAndReadsTheFirstWordOfTheState) {
  const std::string out =
      "1234|CANCELLED by 0|0:15\n"
      "1234.batch|CANCELLED|0:15\n"
      "1240_3|OUT_OF_MEMORY|0:125\n"
      "1240_[4-9]|PENDING|0:0\n"
      "1240_3.extern|COMPLETED|0:0\n";
  const auto t = parse_sacct(out);
  ASSERT_EQ(t.size(), 3u);
  EXPECT_EQ(t[0].job, "1234");
  EXPECT_EQ(t[0].state, "CANCELLED");
  EXPECT_EQ(t[0].reason, "exit 0:15");
  EXPECT_EQ(t[1].job, "1240");
  EXPECT_EQ(t[1].task, "3");
  EXPECT_EQ(t[2].task, "[4-9]");
  EXPECT_EQ(slurm_phase(t[2].state), SlurmPhase::kPending);
}

TEST(SlurmStatus, QueryCommandsAreOneCallForAllJobs) {
  const auto q = squeue_command("squeue", {"12", "15", "20"});
  EXPECT_EQ(q.back(), "--jobs=12,15,20");
  EXPECT_EQ(q[4], "--format=%F|%K|%T|%r");
  const auto a = sacct_command("sacct", {"12", "15"});
  EXPECT_EQ(a.back(), "--jobs=12,15");
}

TEST(SlurmStatus, ScontrolConfig) {
  const std::string out =
      "Configuration data as of 2026-12-18T23:10:00\n"
      "AccountingStorageType   = accounting_storage/none\n"
      "MaxArraySize            = 1001\n";
  auto c = parse_scontrol_config(out);
  EXPECT_EQ(c.max_array_size, 1001);
  EXPECT_FALSE(c.accounting);
  c = parse_scontrol_config("AccountingStorageType = accounting_storage/slurmdbd\nMaxArraySize = 40001\n");
  EXPECT_TRUE(c.accounting);
  EXPECT_EQ(c.max_array_size, 40001);
}

TEST(SlurmStatus, StateNamesMapToPhases) {
  EXPECT_EQ(slurm_phase("PENDING"), SlurmPhase::kPending);
  EXPECT_EQ(slurm_phase("RUNNING"), SlurmPhase::kRunning);
  EXPECT_EQ(slurm_phase("COMPLETING"), SlurmPhase::kRunning);
  EXPECT_EQ(slurm_phase("COMPLETED"), SlurmPhase::kCompleted);
  for (const char* s : {"FAILED", "OUT_OF_MEMORY", "TIMEOUT", "NODE_FAIL", "BOOT_FAIL", "DEADLINE"})
    EXPECT_EQ(slurm_phase(s), SlurmPhase::kFailed) << s;
  EXPECT_EQ(slurm_phase("CANCELLED by 1000"), SlurmPhase::kCancelled);
  EXPECT_EQ(slurm_phase("PREEMPTED"), SlurmPhase::kRequeued);
  EXPECT_EQ(slurm_phase("REQUEUED"), SlurmPhase::kRequeued);
  EXPECT_EQ(slurm_phase("SOME_NEW_STATE"), SlurmPhase::kRunning);  // wait and see, never end a run early
}

SlurmTask task(std::string state, std::string id = "") { return {"7", std::move(id), std::move(state), ""}; }

TEST(SlurmStatus, AnArrayRunsWhileAnyTaskDoesAndEndsWithItsWorstTask) {
  EXPECT_EQ(summarize_job({}).phase, SlurmPhase::kGone);
  EXPECT_EQ(summarize_job({task("COMPLETED", "0"), task("RUNNING", "1"), task("FAILED", "2")}).phase,
            SlurmPhase::kRunning);
  EXPECT_EQ(summarize_job({task("COMPLETED", "0"), task("PENDING", "1")}).phase, SlurmPhase::kPending);
  EXPECT_EQ(summarize_job({task("COMPLETED", "0"), task("COMPLETED", "1")}).phase, SlurmPhase::kCompleted);
  const JobVerdict v = summarize_job({task("COMPLETED", "0"), task("OUT_OF_MEMORY", "1"), task("TIMEOUT", "2"),
                                      task("CANCELLED", "3")});
  EXPECT_EQ(v.phase, SlurmPhase::kFailed);
  EXPECT_EQ(v.state, "OUT_OF_MEMORY");
  EXPECT_EQ(v.detail, "task 1 of job 7 OUT_OF_MEMORY and 1 more");
  EXPECT_EQ(summarize_job({task("FAILED", "0"), task("PREEMPTED", "1")}).phase, SlurmPhase::kRequeued);
}

storage::RunRecord run(RunState state) {
  storage::RunRecord r;
  r.id = "r1";
  r.state = state;
  r.batch_job.assign(1, '7');  // (not = "7": GCC 12 -O3 warns falsely, -Wrestrict)
  return r;
}

JobVerdict verdict(SlurmPhase phase, std::string state) {
  JobVerdict v;
  v.phase = phase;
  v.state = std::move(state);
  v.detail = "job 7 " + v.state;
  return v;
}

TEST(SlurmStatus, CompletedIsSucceededOnlyWithTheWorkersMarker) {
  // The worker ended the run itself (its marker): nothing to do.
  EXPECT_EQ(decide_batch_action(run(RunState::kSucceeded), verdict(SlurmPhase::kCompleted, "COMPLETED")).kind,
            BatchAction::Kind::kNone);
  // COMPLETED, but the run is still RUNNING in the store: no marker, FAILED.
  const BatchAction a = decide_batch_action(run(RunState::kRunning), verdict(SlurmPhase::kCompleted, "COMPLETED"));
  EXPECT_EQ(a.kind, BatchAction::Kind::kEnd);
  EXPECT_EQ(a.state, RunState::kFailed);
  EXPECT_EQ(a.error.reason, "NO_COMPLETION_MARKER");
}

TEST(SlurmStatus, FailuresCarryTheSlurmStateInTheReason) {
  for (const char* s : {"FAILED", "OUT_OF_MEMORY", "TIMEOUT", "NODE_FAIL"}) {
    const BatchAction a = decide_batch_action(run(RunState::kRunning), verdict(SlurmPhase::kFailed, s));
    EXPECT_EQ(a.kind, BatchAction::Kind::kEnd) << s;
    EXPECT_EQ(a.state, RunState::kFailed) << s;
    EXPECT_EQ(a.error.reason, std::string("SLURM_") + s);
    EXPECT_EQ(a.error.metadata.at("slurm_state"), s);
    EXPECT_NE(a.error.message.find("batch job 7"), std::string::npos) << a.error.message;
  }
  EXPECT_EQ(decide_batch_action(run(RunState::kRunning), verdict(SlurmPhase::kFailed, "OUT_OF_MEMORY")).error.code, 8);
  EXPECT_EQ(decide_batch_action(run(RunState::kRunning), verdict(SlurmPhase::kFailed, "TIMEOUT")).error.code, 4);
}

TEST(SlurmStatus, CancelledIsCancelledWhenAskedForElseAFailure) {
  BatchAction a = decide_batch_action(run(RunState::kCancelling), verdict(SlurmPhase::kCancelled, "CANCELLED"));
  EXPECT_EQ(a.state, RunState::kCancelled);
  EXPECT_EQ(a.error.reason, "CANCELLED");
  a = decide_batch_action(run(RunState::kRunning), verdict(SlurmPhase::kCancelled, "CANCELLED"));
  EXPECT_EQ(a.state, RunState::kFailed);
  EXPECT_EQ(a.error.reason, "SLURM_CANCELLED");
}

TEST(SlurmStatus, PreemptedAndRequeuedAreANewAttempt) {
  for (const char* s : {"PREEMPTED", "REQUEUED"}) {
    BatchAction a = decide_batch_action(run(RunState::kRunning), verdict(SlurmPhase::kRequeued, s));
    EXPECT_EQ(a.kind, BatchAction::Kind::kRequeue) << s;
    EXPECT_NE(a.note.find(s), std::string::npos) << a.note;
    // ... unless the user is cancelling it.
    a = decide_batch_action(run(RunState::kCancelling), verdict(SlurmPhase::kRequeued, s));
    EXPECT_EQ(a.kind, BatchAction::Kind::kEnd);
    EXPECT_EQ(a.state, RunState::kCancelled);
  }
}

TEST(SlurmStatus, AJobThatLeftTheQueueWithoutAMarkerFailsNeverStuck) {
  const BatchAction a = decide_batch_action(run(RunState::kRunning), verdict(SlurmPhase::kGone, ""));
  EXPECT_EQ(a.kind, BatchAction::Kind::kEnd);
  EXPECT_EQ(a.error.reason, "BATCH_JOB_LOST");
  EXPECT_EQ(decide_batch_action(run(RunState::kQueued), verdict(SlurmPhase::kGone, "")).kind, BatchAction::Kind::kEnd);
  // Pending and running jobs are left alone.
  EXPECT_EQ(decide_batch_action(run(RunState::kQueued), verdict(SlurmPhase::kPending, "PENDING")).kind,
            BatchAction::Kind::kNone);
  EXPECT_EQ(decide_batch_action(run(RunState::kRunning), verdict(SlurmPhase::kRunning, "RUNNING")).kind,
            BatchAction::Kind::kNone);
}

}  // namespace
}  // namespace fsdyn::server
