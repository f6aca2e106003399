// The store's batch-execution operations (storage/store.h "batch execution", migration 4) and the worker of
// a batch job (server/batch_worker.h) on a real SQLite file, without a cluster: the worker is given its job id
// as Slurm would (--job). References: the contracts of store.h; for the numbers, the same run executed
// in-process by the solver library (rig::sweep_points for a sweep, the local executor's record of a rig run),
// which the batch path must reproduce exactly (same code, same machine: equal to the last bit).
#include <google/protobuf/util/json_util.h>
#include <gtest/gtest.h>

#include <cmath>

#include "examples/embedded_examples.h"
#include "fsdyn/v1/runs.pb.h"
#include "server/batch_worker.h"
#include "storage/store.h"
#include "tests/storage/temp_db.h"
#ifdef FSDYN_HAVE_RIG
#include "jobs/rig/spec_convert.h"
#include "solvers/rig/sweep.h"
#endif

namespace fsdyn::server {
namespace {

using storage::RunState;
using storage::testing::open_store;
using storage::testing::TempDir;

fsdyn::v1::RunSpec example_spec(const std::string& name) {
  fsdyn::v1::RunSpec spec;
  for (const auto& e : examples::embedded_examples())
    if (e.name == name) {
      EXPECT_TRUE(google::protobuf::util::JsonStringToMessage(std::string(e.json), &spec).ok());
    }
  return spec;
}

storage::RunRecord run_of(const std::string& id, const fsdyn::v1::RunSpec& spec) {
  storage::RunRecord r;
  r.id = id;
  r.kind = spec.has_sweep() ? "sweep" : "rig";
  r.spec = spec.SerializeAsString();
  r.owner = "local";
  return r;
}

TEST(BatchStore, SubmittedRunsStayQueuedUntilTheirWorkerStarts) {
  TempDir dir;
  auto store = open_store(dir);
  ASSERT_TRUE(store->insert_run(storage::testing::make_run("a", 0, 1), nullptr).ok());
  ASSERT_TRUE(store->insert_run(storage::testing::make_run("b", 5, 2), nullptr).ok());
  auto pending = store->unsubmitted_runs(10);
  ASSERT_EQ(pending.size(), 2u);
  EXPECT_EQ(pending[0].id, "b");  // queue order: priority first
  ASSERT_TRUE(store->set_batch_job("b", "101").ok());
  EXPECT_EQ(store->set_batch_job("b", "102").code, storage::Status::Code::kFailedPrecondition);  // already submitted
  ASSERT_EQ(store->unsubmitted_runs(10).size(), 1u);
  auto live = store->live_batch_runs();
  ASSERT_EQ(live.size(), 1u);
  EXPECT_EQ(live[0].batch_job, "101");
  EXPECT_EQ(live[0].state, RunState::kQueued);

  // Only the run's own job starts it; the attempt counts from there.
  storage::RunRecord started;
  EXPECT_EQ(store->start_batch_run("b", "999", false, &started).code, storage::Status::Code::kFailedPrecondition);
  ASSERT_TRUE(store->start_batch_run("b", "101", false, &started).ok());
  EXPECT_EQ(started.state, RunState::kRunning);
  EXPECT_EQ(started.attempt, 1);
  // Another task of an array joins the attempt; Slurm rerunning the same job starts a new one.
  ASSERT_TRUE(store->start_batch_run("b", "101", true, &started).ok());
  EXPECT_EQ(started.attempt, 1);
  ASSERT_TRUE(store->start_batch_run("b", "101", false, &started).ok());
  EXPECT_EQ(started.attempt, 2);

  // A restarting fsdynd leaves batch runs to their jobs.
  EXPECT_TRUE(store->requeue_interrupted_runs().empty());
  EXPECT_EQ(store->get_run("b")->state, RunState::kRunning);

  // The end is fenced by the job and leaves the marker.
  EXPECT_EQ(store->finish_batch_run("b", "100", RunState::kSucceeded, {}, "", "x").code,
            storage::Status::Code::kFailedPrecondition);
  ASSERT_TRUE(store->finish_batch_run("b", "101", RunState::kSucceeded, {}, "", "SUCCEEDED by job 101").ok());
  EXPECT_EQ(store->get_run("b")->batch_marker, "SUCCEEDED by job 101");
  EXPECT_TRUE(store->live_batch_runs().empty());
}

TEST(BatchStore, RequeueClearsTheJobAndTheServerCanEndAnyLiveRun) {
  TempDir dir;
  auto store = open_store(dir);
  ASSERT_TRUE(store->insert_run(storage::testing::make_run("a"), nullptr).ok());
  ASSERT_TRUE(store->set_batch_job("a", "7,9").ok());
  ASSERT_TRUE(store->start_batch_run("a", "9", true, nullptr).ok());  // a task of the second array
  int64_t stored = 0;
  ASSERT_TRUE(store->put_sweep_point("a", 3, "row3", &stored).ok());
  ASSERT_TRUE(store->put_sweep_point("a", 3, "row3again", &stored).ok());
  EXPECT_EQ(stored, 1);  // the same point twice is one point
  ASSERT_TRUE(store->put_sweep_point("a", 0, "row0", &stored).ok());
  EXPECT_EQ(stored, 2);
  ASSERT_TRUE(store->requeue_batch_run("a", false, "requeued: preempted").ok());
  auto r = store->get_run("a");
  EXPECT_EQ(r->state, RunState::kQueued);
  EXPECT_EQ(r->batch_job, "");
  EXPECT_EQ(r->note, "requeued: preempted");
  EXPECT_TRUE(store->sweep_points("a").empty());  // the attempt's points go with it
  ASSERT_EQ(store->unsubmitted_runs(5).size(), 1u);

  ASSERT_TRUE(store->set_batch_job("a", "12").ok());
  storage::RunError e;
  e.code = 10;
  e.reason = "BATCH_JOB_LOST";
  ASSERT_TRUE(store->end_batch_run("a", RunState::kFailed, e, "n").ok());
  EXPECT_EQ(store->get_run("a")->error.reason, "BATCH_JOB_LOST");
  EXPECT_EQ(store->end_batch_run("a", RunState::kFailed, e, "n").code, storage::Status::Code::kFailedPrecondition);
}

#ifdef FSDYN_HAVE_RIG
TEST(BatchWorker, RunsARigRunIntoTheStoreAndLeavesItsMarker) {
  TempDir dir;
  const std::string db = dir.file("w.db");
  fsdyn::v1::RunSpec spec = example_spec("rig/seed_nominal");
  ASSERT_TRUE(spec.has_rig());
  {
    auto store = open_store(dir, {}, "w.db");
    ASSERT_TRUE(store->insert_run(run_of("r1", spec), nullptr).ok());
    ASSERT_TRUE(store->set_batch_job("r1", "4242").ok());
  }
  WorkerOptions o;
  o.db_path = db;
  o.run_id = "r1";
  o.job = "4242";
  EXPECT_EQ(run_batch_worker(o), 0);
  auto store = open_store(dir, {}, "w.db");
  auto r = store->get_run("r1");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->state, RunState::kSucceeded) << r->error.message;
  EXPECT_EQ(r->batch_marker, "SUCCEEDED by job 4242");
  EXPECT_EQ(r->attempt, 1);
  const auto channels = store->channels("r1");
  ASSERT_FALSE(channels.empty());
  // seed_nominal records 2 s at its sample rate: every row made it to the store.
  EXPECT_GT(channels[0].samples, 100);
  // A second start of the same job finds nothing to run (the run has ended) and says so with exit 0.
  EXPECT_EQ(run_batch_worker(o), 0);
  EXPECT_EQ(store->get_run("r1")->attempt, 1);
}

TEST(BatchWorker, ArrayTasksStorePointsAndTheLastGathersTheSweepAsTheLocalRunDoes) {
  TempDir dir;
  const std::string db = dir.file("s.db");
  fsdyn::v1::RunSpec spec = example_spec("rig/sweep_s3_iyy");
  ASSERT_TRUE(spec.has_sweep());
  spec.mutable_sweep()->mutable_axes(0)->set_count(5);
  {
    auto store = open_store(dir, {}, "s.db");
    ASSERT_TRUE(store->insert_run(run_of("s1", spec), nullptr).ok());
    ASSERT_TRUE(store->set_batch_job("s1", "50,51").ok());  // split in two arrays
  }
  // Points in any order, from both arrays' tasks.
  for (int64_t point : {3, 0, 4, 1, 2}) {
    WorkerOptions o;
    o.db_path = db;
    o.run_id = "s1";
    o.job = point < 3 ? "50" : "51";
    o.array_task = true;
    o.point = point;
    EXPECT_EQ(run_batch_worker(o), 0) << point;
  }
  auto store = open_store(dir, {}, "s.db");
  auto r = store->get_run("s1");
  EXPECT_EQ(r->state, RunState::kSucceeded) << r->error.message;
  EXPECT_EQ(r->attempt, 1);
  EXPECT_TRUE(store->sweep_points("s1").empty());  // gathered, then dropped
  const auto channels = store->channels("s1");
  ASSERT_EQ(channels.size(), 4u);  // param1, max_real_part, verdict, hessian_index
  std::vector<double> t, v;
  ASSERT_TRUE(store->read_series("s1", 1, 0, 1e9, &t, &v).ok());
  ASSERT_EQ(v.size(), 5u);

  // Reference: the solver library's own evaluation of the same sweep in this process.
  FieldViolations violations;
  fsdyn::rig::SweepParams params;
  jobs::rig_spec::to_sweep_params(spec.sweep(), violations, &params);
  const auto reference = fsdyn::rig::sweep_points(params);
  ASSERT_EQ(reference.size(), 5u);
  for (size_t i = 0; i < 5; ++i) {
    EXPECT_EQ(t[i], static_cast<double>(i));
    EXPECT_EQ(v[i], reference[i].max_real_part) << i;  // same code, same inputs: bit-identical
  }
}

TEST(BatchWorker, TasksOfSeveralPointsCoverTheSweep) {
  TempDir dir;
  const std::string db = dir.file("p.db");
  fsdyn::v1::RunSpec spec = example_spec("rig/sweep_s3_iyy");
  spec.mutable_sweep()->mutable_axes(0)->set_count(5);
  {
    auto store = open_store(dir, {}, "p.db");
    ASSERT_TRUE(store->insert_run(run_of("p1", spec), nullptr).ok());
    ASSERT_TRUE(store->set_batch_job("p1", "60").ok());
  }
  // --points-per-task 2: tasks 0, 1, 2 evaluate points {0, 1}, {2, 3}, {4}.
  for (int64_t task : {2, 0, 1}) {
    WorkerOptions o;
    o.db_path = db;
    o.run_id = "p1";
    o.job = "60";
    o.array_task = true;
    o.point = task * 2;
    o.points = 2;
    EXPECT_EQ(run_batch_worker(o), 0) << task;
  }
  auto store = open_store(dir, {}, "p.db");
  EXPECT_EQ(store->get_run("p1")->state, RunState::kSucceeded);
  EXPECT_EQ(store->channels("p1")[0].samples, 5);
}
#endif

TEST(BatchWorker, AJobWithoutItsRunExitsCleanly) {
  TempDir dir;
  { auto store = open_store(dir, {}, "e.db"); }
  WorkerOptions o;
  o.db_path = dir.file("e.db");
  o.run_id = "missing";
  o.job = "1";
  EXPECT_EQ(run_batch_worker(o), 0);
  o.db_path = dir.file("no/such/dir/x.db");
  EXPECT_EQ(run_batch_worker(o), 1);
}

}  // namespace
}  // namespace fsdyn::server
