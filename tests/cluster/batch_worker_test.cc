// The worker of a batch job (server/batch_worker.h) on a real SQLite file, without a cluster: the worker is
// given its job id as Slurm would (--job). References: the contracts of store.h; for the numbers, the same run executed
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

// The store's batch operations themselves are tested against both backends in
// tests/storage/store_batch_test.cc.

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
