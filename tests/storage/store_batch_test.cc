// The batch-execution operations of storage/store.h (runs executed by a cluster scheduler's jobs,
// docs/operations.md "Cluster", docs/storage.md "Batch jobs") against every backend (backend.h). References:
// the contracts of store.h; the lease test checks docs/storage.md's rule that a run with a batch job is held
// by its job's worker, never requeued by a front-end's lease expiry, its writes fenced by the job id.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>

#include "storage/store.h"
#include "backend.h"

namespace fsdyn::storage {
namespace {

using testing::make_run;

class StoreBatch : public testing::BackendTest {};

TEST_P(StoreBatch, SubmittedRunsStayQueuedUntilTheirWorkerStarts) {
  auto store = open_store();
  ASSERT_TRUE(store->insert_run(make_run("a", 0, 1), nullptr).ok());
  ASSERT_TRUE(store->insert_run(make_run("b", 5, 2), nullptr).ok());
  auto pending = store->unsubmitted_runs(10);
  ASSERT_EQ(pending.size(), 2u);
  EXPECT_EQ(pending[0].id, "b");  // queue order: priority first
  ASSERT_TRUE(store->set_batch_job("b", "101").ok());
  EXPECT_EQ(store->set_batch_job("b", "102").code, Status::Code::kFailedPrecondition);  // already submitted
  EXPECT_EQ(store->set_batch_job("b", "").code, Status::Code::kInvalidArgument);
  ASSERT_EQ(store->unsubmitted_runs(10).size(), 1u);
  auto live = store->live_batch_runs();
  ASSERT_EQ(live.size(), 1u);
  EXPECT_EQ(live[0].batch_job, "101");
  EXPECT_EQ(live[0].state, RunState::kQueued);

  // Only the run's own job starts it; the attempt counts from there.
  RunRecord started;
  EXPECT_EQ(store->start_batch_run("b", "999", false, &started).code, Status::Code::kFailedPrecondition);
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
  EXPECT_EQ(store->finish_batch_run("b", "100", RunState::kSucceeded, {}, "", "x").code, Status::Code::kFailedPrecondition);
  ASSERT_TRUE(store->finish_batch_run("b", "101", RunState::kSucceeded, {}, "", "SUCCEEDED by job 101").ok());
  EXPECT_EQ(store->get_run("b")->batch_marker, "SUCCEEDED by job 101");
  EXPECT_EQ(store->get_run("b")->state, RunState::kSucceeded);
  EXPECT_TRUE(store->live_batch_runs().empty());
}

TEST_P(StoreBatch, RequeueClearsTheJobAndTheServerCanEndAnyLiveRun) {
  auto store = open_store();
  ASSERT_TRUE(store->insert_run(make_run("a"), nullptr).ok());
  ASSERT_TRUE(store->set_batch_job("a", "7,9").ok());
  ASSERT_TRUE(store->start_batch_run("a", "9", true, nullptr).ok());  // a task of the second array
  int64_t stored = 0;
  ASSERT_TRUE(store->put_sweep_point("a", 3, "row3", &stored).ok());
  ASSERT_TRUE(store->put_sweep_point("a", 3, std::string("row3\0again", 10), &stored).ok());
  EXPECT_EQ(stored, 1);  // the same point twice is one point
  ASSERT_TRUE(store->put_sweep_point("a", 0, "row0", &stored).ok());
  EXPECT_EQ(stored, 2);
  const auto points = store->sweep_points("a");
  ASSERT_EQ(points.size(), 2u);
  EXPECT_EQ(points[0], std::make_pair(int64_t{0}, std::string("row0")));
  EXPECT_EQ(points[1], std::make_pair(int64_t{3}, std::string("row3\0again", 10)));  // replaced, bytes intact
  ASSERT_TRUE(store->requeue_batch_run("a", false, "requeued: preempted").ok());
  auto r = store->get_run("a");
  EXPECT_EQ(r->state, RunState::kQueued);
  EXPECT_EQ(r->batch_job, "");
  EXPECT_EQ(r->note, "requeued: preempted");
  EXPECT_TRUE(store->sweep_points("a").empty());  // the attempt's points go with it
  EXPECT_EQ(store->put_sweep_point("a", 1, "x", &stored).code, Status::Code::kFailedPrecondition);  // not RUNNING
  ASSERT_EQ(store->unsubmitted_runs(5).size(), 1u);

  ASSERT_TRUE(store->set_batch_job("a", "12").ok());
  EXPECT_EQ(store->start_batch_run("a", "9", true, nullptr).code, Status::Code::kFailedPrecondition);  // the old job
  RunError e;
  e.code = 10;
  e.reason = "BATCH_JOB_LOST";
  ASSERT_TRUE(store->end_batch_run("a", RunState::kFailed, e, "n").ok());
  EXPECT_EQ(store->get_run("a")->error.reason, "BATCH_JOB_LOST");
  EXPECT_EQ(store->end_batch_run("a", RunState::kFailed, e, "n").code, Status::Code::kFailedPrecondition);
  EXPECT_EQ(store->end_batch_run("a", RunState::kRunning, e, "n").code, Status::Code::kInvalidArgument);
}

// A front-end (with a lease far shorter than the wait) and a worker's store on one database: the worker's
// RUNNING and CANCELLING runs outlive every lease, nobody claims a submitted run, and the worker still
// writes and ends its run afterwards.
TEST_P(StoreBatch, BatchRunsAreHeldByTheirJobNotByALease) {
  StoreOptions short_lease;
  short_lease.lease_duration = std::chrono::milliseconds(50);
  auto front = open_store(short_lease);
  auto worker = open_store(short_lease);
  for (const char* id : {"run", "cancel", "waiting"}) ASSERT_TRUE(front->insert_run(make_run(id), nullptr).ok());
  ASSERT_TRUE(front->set_batch_job("run", "1").ok());
  ASSERT_TRUE(front->set_batch_job("cancel", "2").ok());
  ASSERT_TRUE(front->set_batch_job("waiting", "3").ok());
  ASSERT_TRUE(worker->start_batch_run("run", "1", false, nullptr).ok());
  ASSERT_TRUE(worker->start_batch_run("cancel", "2", false, nullptr).ok());
  ASSERT_TRUE(front->request_cancel("cancel", nullptr).ok());
  EXPECT_FALSE(front->claim_next_run());  // "waiting" is its job's to start

  std::this_thread::sleep_for(std::chrono::milliseconds(400));  // 8 leases; the keepers ran every ~17 ms
  auto second = open_store(short_lease);
  std::vector<std::string> cancelled;
  EXPECT_TRUE(second->requeue_interrupted_runs(&cancelled).empty());
  EXPECT_TRUE(cancelled.empty());
  EXPECT_EQ(second->get_run("run")->state, RunState::kRunning);
  EXPECT_EQ(second->get_run("cancel")->state, RunState::kCancelling);
  EXPECT_EQ(second->get_run("waiting")->state, RunState::kQueued);
  EXPECT_FALSE(second->claim_next_run());

  Status st;
  auto w = worker->begin_results("run", {{"x", "m", "", 0}}, &st);
  ASSERT_TRUE(w) << st.message;
  for (int i = 0; i < 10; ++i) {
    const double v = i;
    w->append_row(0.1 * i, &v, 1);
  }
  w->flush(true);
  ASSERT_TRUE(worker->finish_batch_run("run", "1", RunState::kSucceeded, {}, "", "SUCCEEDED by job 1").ok());
  ASSERT_TRUE(worker->finish_batch_run("cancel", "2", RunState::kCancelled, {}, "", "CANCELLED by job 2").ok());
  auto done = second->get_run("run");
  EXPECT_EQ(done->state, RunState::kSucceeded);
  EXPECT_EQ(done->batch_marker, "SUCCEEDED by job 1");
  ASSERT_EQ(second->channels("run").size(), 1u);
  EXPECT_EQ(second->channels("run")[0].samples, 10);
  EXPECT_EQ(second->get_run("cancel")->state, RunState::kCancelled);
}

// The tasks of one job array store their points at once: exactly one sees the last point stored (and would
// gather the sweep), whatever the interleaving.
TEST_P(StoreBatch, ExactlyOneArrayTaskSeesTheLastPoint) {
  auto store = open_store();
  ASSERT_TRUE(store->insert_run(make_run("s"), nullptr).ok());
  ASSERT_TRUE(store->set_batch_job("s", "40").ok());
  ASSERT_TRUE(store->start_batch_run("s", "40", true, nullptr).ok());
  constexpr int kPoints = 16;
  std::atomic<int> saw_last{0}, failures{0};
  std::vector<std::thread> tasks;
  for (int p = 0; p < kPoints; ++p) {
    tasks.emplace_back([&, p] {
      int64_t stored = 0;
      if (!store->put_sweep_point("s", p, "row" + std::to_string(p), &stored).ok()) ++failures;
      if (stored == kPoints) ++saw_last;
    });
  }
  for (auto& t : tasks) t.join();
  EXPECT_EQ(failures.load(), 0);
  EXPECT_EQ(saw_last.load(), 1);
  EXPECT_EQ(store->sweep_points("s").size(), static_cast<size_t>(kPoints));
}

FSDYN_STORE_BACKENDS(StoreBatch);

}  // namespace
}  // namespace fsdyn::storage
