// SlurmExecutor's cycle (server/slurm_executor.h) against fake sbatch / squeue / sacct / scancel / scontrol:
// shell scripts that print what a test put in a file and log how they were called. This covers what the
// real test cluster cannot show: the sacct path (accounting is off there), Slurm states it does not produce
// on demand (OUT_OF_MEMORY, PREEMPTED), and sbatch refusing a job. Reference: the mapping of
// docs/operations.md "Cluster".
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <fstream>
#include <sstream>

#include "server/slurm_executor.h"
#include "storage/store.h"
#include "tests/storage/temp_db.h"

namespace fsdyn::server {
namespace {

using storage::RunState;
using storage::testing::TempDir;

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

class FakeSlurm {
 public:
  explicit FakeSlurm(const TempDir& dir) : dir_(dir) {
    // Each fake prints <name>.out and exits with the number in <name>.rc (0 when absent), logging its args.
    for (const char* name : {"sbatch", "squeue", "sacct", "scancel", "scontrol"}) {
      const std::string path = dir_.file(name);
      std::ofstream(path) << "#!/bin/sh\n"
                          << "echo \"$@\" >> '" << dir_.file(std::string(name) + ".log") << "'\n"
                          << "cat '" << dir_.file(std::string(name) + ".out") << "' 2>/dev/null\n"
                          << "cat '" << dir_.file(std::string(name) + ".err") << "' >&2 2>/dev/null\n"
                          << "exit $(cat '" << dir_.file(std::string(name) + ".rc") << "' 2>/dev/null || echo 0)\n";
      chmod(path.c_str(), 0755);
    }
    says("scontrol", "MaxArraySize = 1001\nAccountingStorageType = accounting_storage/none\n");
  }
  void says(const std::string& name, const std::string& out, int rc = 0, const std::string& err = "") {
    std::ofstream(dir_.file(name + ".out")) << out;
    std::ofstream(dir_.file(name + ".rc")) << rc;
    std::ofstream(dir_.file(name + ".err")) << err;
  }
  std::string log(const std::string& name) const { return read_text(dir_.file(name + ".log")); }
  SlurmOptions options() const {
    SlurmOptions o;
    o.sbatch = dir_.file("sbatch");
    o.squeue = dir_.file("squeue");
    o.sacct = dir_.file("sacct");
    o.scancel = dir_.file("scancel");
    o.scontrol = dir_.file("scontrol");
    o.worker = "/opt/fsdyn/fsdyn-worker";
    o.db_path = dir_.file("t.db");
    o.log_dir = dir_.file("logs");
    return o;
  }

 private:
  const TempDir& dir_;
};

class SlurmExecutorTest : public ::testing::Test {
 protected:
  void SetUp() override {
    store_ = storage::testing::open_store(dir_);
    storage::RunRecord r = storage::testing::make_run("run1");
    fsdyn::v1::RunSpec spec;
    spec.mutable_rig();  // a kind this build knows; never run here
    r.spec = spec.SerializeAsString();
    ASSERT_TRUE(store_->insert_run(r, nullptr).ok());
  }
  // An executor that read the fake cluster's configuration; the test runs its cycles (no poll thread).
  std::unique_ptr<SlurmExecutor> executor(SlurmOptions o) {
    auto e = std::make_unique<SlurmExecutor>(*store_, ExecutorOptions{}, o);
    e->configure();
    return e;
  }
  TempDir dir_;
  FakeSlurm slurm_{dir_};
  std::unique_ptr<storage::Store> store_;
};

TEST_F(SlurmExecutorTest, SubmitsAQueuedRunAndRecordsItsJob) {
  slurm_.says("sbatch", "123\n");
  slurm_.says("squeue", "123|N/A|PENDING|Priority\n");
  auto e = executor(slurm_.options());
  e->poll_once();
  const auto r = store_->get_run("run1");
  EXPECT_EQ(r->batch_job, "123");
  EXPECT_EQ(r->state, RunState::kQueued);  // PENDING stays QUEUED
  EXPECT_NE(slurm_.log("sbatch").find("--job-name=run1"), std::string::npos) << slurm_.log("sbatch");
  EXPECT_NE(slurm_.log("squeue").find("--jobs=123"), std::string::npos);
  e->shutdown();
}

TEST_F(SlurmExecutorTest, WithAccountingSacctAnswersAndOutOfMemoryFailsTheRun) {
  slurm_.says("scontrol", "MaxArraySize = 1001\nAccountingStorageType = accounting_storage/slurmdbd\n");
  slurm_.says("sbatch", "124\n");
  slurm_.says("sacct", "124|OUT_OF_MEMORY|0:125\n124.batch|OUT_OF_MEMORY|0:125\n");
  auto e = executor(slurm_.options());
  e->poll_once();
  const auto r = store_->get_run("run1");
  EXPECT_EQ(r->state, RunState::kFailed);
  EXPECT_EQ(r->error.reason, "SLURM_OUT_OF_MEMORY");
  EXPECT_EQ(r->error.code, 8);  // RESOURCE_EXHAUSTED
  EXPECT_NE(r->error.message.find("batch job 124"), std::string::npos) << r->error.message;
  EXPECT_EQ(slurm_.log("squeue"), "");  // one query per cycle, and it was sacct
  e->shutdown();
}

TEST_F(SlurmExecutorTest, PreemptedRunsAreRequeuedAndSubmittedAgain) {
  slurm_.says("sbatch", "200\n");
  slurm_.says("squeue", "200|N/A|PREEMPTED|None\n");
  auto e = executor(slurm_.options());
  e->poll_once();  // sees PREEMPTED: requeue (job cleared, old job cancelled)
  EXPECT_NE(slurm_.log("scancel").find("200"), std::string::npos);
  slurm_.says("sbatch", "201\n");
  slurm_.says("squeue", "201|N/A|PENDING|None\n");
  e->poll_once();  // submits the new attempt
  const auto r = store_->get_run("run1");
  EXPECT_EQ(r->state, RunState::kQueued);
  EXPECT_EQ(r->batch_job, "201");
  EXPECT_NE(r->note.find("PREEMPTED"), std::string::npos) << r->note;
  e->shutdown();
}

TEST_F(SlurmExecutorTest, AJobSqueueNoLongerKnowsEndsTheRunFailed) {
  slurm_.says("sbatch", "300\n");
  slurm_.says("squeue", "", 1, "slurm_load_jobs error: Invalid job id specified\n");
  auto e = executor(slurm_.options());
  e->poll_once();
  const auto r = store_->get_run("run1");
  EXPECT_EQ(r->state, RunState::kFailed);
  EXPECT_EQ(r->error.reason, "BATCH_JOB_LOST");
  e->shutdown();
}

TEST_F(SlurmExecutorTest, AFailedQueryDecidesNothing) {
  slurm_.says("sbatch", "301\n");
  slurm_.says("squeue", "", 1, "slurm_load_jobs error: Unable to contact slurm controller (connect failure)\n");
  auto e = executor(slurm_.options());
  e->poll_once();
  EXPECT_EQ(store_->get_run("run1")->state, RunState::kQueued);
  e->shutdown();
}

TEST_F(SlurmExecutorTest, SbatchRefusalFailsTheRunAndAnUnreachableControllerRetries) {
  slurm_.says("sbatch", "", 1, "sbatch: error: Unable to contact slurm controller (connect failure)\n");
  auto e = executor(slurm_.options());
  e->poll_once();
  auto r = store_->get_run("run1");
  EXPECT_EQ(r->state, RunState::kQueued);  // transient: tried again next cycle
  EXPECT_EQ(r->batch_job, "");
  slurm_.says("sbatch", "", 1, "sbatch: error: Batch job submission failed: Invalid partition name specified\n");
  e->poll_once();
  r = store_->get_run("run1");
  EXPECT_EQ(r->state, RunState::kFailed);
  EXPECT_EQ(r->error.reason, "SUBMIT_FAILED");
  EXPECT_NE(r->error.message.find("Invalid partition name specified"), std::string::npos) << r->error.message;
  e->shutdown();
}

TEST_F(SlurmExecutorTest, CancelIsScancelOfTheRunsJob) {
  slurm_.says("sbatch", "400\n");
  slurm_.says("squeue", "400|N/A|RUNNING|None\n");
  auto e = executor(slurm_.options());
  e->poll_once();
  storage::RunRecord after;
  ASSERT_TRUE(store_->request_cancel("run1", &after).ok());  // QUEUED (pending job) -> CANCELLED at once
  EXPECT_TRUE(e->cancel("run1"));
  EXPECT_NE(slurm_.log("scancel").find("400"), std::string::npos);
  EXPECT_FALSE(e->cancel("no-such-run"));
  e->shutdown();
}

}  // namespace
}  // namespace fsdyn::server
