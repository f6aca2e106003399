// The queue and the run state machine of storage/store.h: claim order (priority desc, then first in first
// out, then id), QUEUED -> RUNNING -> CANCELLING -> terminal, cancel/finish/requeue rules (AIP-216: a
// disallowed transition is FAILED_PRECONDITION), and requeue of interrupted runs at start-up.
#include <gtest/gtest.h>

#include "storage/store.h"
#include "backend.h"

namespace fsdyn::storage {
namespace {

using testing::make_run;

class StoreQueue : public testing::BackendTest {};

TEST_P(StoreQueue, ClaimsByPriorityThenOldestThenId) {
  auto store = open_store();
  // (id, priority, create_time)
  const std::vector<std::tuple<std::string, int, Micros>> runs = {
      {"a", 0, 100}, {"b", 5, 300}, {"c", 5, 200}, {"d", -1, 50}, {"e", 0, 100}, {"f", 5, 200}};
  for (const auto& [id, p, t] : runs) ASSERT_TRUE(store->insert_run(make_run(id, p, t), nullptr).ok());
  EXPECT_EQ(store->queued_count(), 6);
  std::vector<std::string> order;
  while (auto r = store->claim_next_run()) {
    EXPECT_EQ(r->state, RunState::kRunning);
    EXPECT_EQ(r->attempt, 1);
    EXPECT_GT(r->start_time, 0);
    order.push_back(r->id);
  }
  EXPECT_EQ(order, (std::vector<std::string>{"c", "f", "b", "a", "e", "d"}));
  EXPECT_EQ(store->queued_count(), 0);
  EXPECT_FALSE(store->claim_next_run());
}

TEST_P(StoreQueue, CancelFollowsTheStateMachine) {
  auto store = open_store();
  ASSERT_TRUE(store->insert_run(make_run("q", 0, 1), nullptr).ok());
  ASSERT_TRUE(store->insert_run(make_run("r", 9, 2), nullptr).ok());
  RunRecord after;
  // QUEUED -> CANCELLED at once, with the canonical CANCELLED code.
  ASSERT_TRUE(store->request_cancel("q", &after).ok());
  EXPECT_EQ(after.state, RunState::kCancelled);
  EXPECT_EQ(after.error.code, 1);
  EXPECT_EQ(after.error.reason, "CANCELLED");
  EXPECT_GT(after.end_time, 0);
  // A cancelled run is never claimed: the only candidate is r.
  auto claimed = store->claim_next_run();
  ASSERT_TRUE(claimed);
  EXPECT_EQ(claimed->id, "r");
  // RUNNING -> CANCELLING, then idempotent.
  ASSERT_TRUE(store->request_cancel("r", &after).ok());
  EXPECT_EQ(after.state, RunState::kCancelling);
  ASSERT_TRUE(store->request_cancel("r", &after).ok());
  EXPECT_EQ(after.state, RunState::kCancelling);
  ASSERT_TRUE(store->request_cancel("q", &after).ok());
  EXPECT_EQ(after.state, RunState::kCancelled);
  EXPECT_EQ(store->request_cancel("zz", nullptr).code, Status::Code::kNotFound);
  // The worker ends it CANCELLED.
  ASSERT_TRUE(store->finish_run("r", RunState::kCancelled, {1, "CANCELLED", "stopped at step 7", {{"step", "7"}}}, "").ok());
  EXPECT_EQ(store->get_run("r")->state, RunState::kCancelled);
  EXPECT_FALSE(store->claim_next_run());
}

TEST_P(StoreQueue, FinishedRunsCannotBeCancelledOrFinishedAgain) {
  auto store = open_store();
  ASSERT_TRUE(store->insert_run(make_run("s"), nullptr).ok());
  ASSERT_TRUE(store->insert_run(make_run("f"), nullptr).ok());
  // finish before claim: not RUNNING.
  EXPECT_EQ(store->finish_run("s", RunState::kSucceeded, {}, "").code, Status::Code::kFailedPrecondition);
  ASSERT_TRUE(store->claim_next_run());
  ASSERT_TRUE(store->claim_next_run());
  EXPECT_EQ(store->finish_run("s", RunState::kRunning, {}, "").code, Status::Code::kInvalidArgument);
  EXPECT_EQ(store->finish_run("zz", RunState::kSucceeded, {}, "").code, Status::Code::kNotFound);
  ASSERT_TRUE(store->finish_run("s", RunState::kSucceeded, {}, std::string("sum\0mary", 8)).ok());
  RunError err{13, "SOLVER_DIVERGED", "non-finite state at step 120", {{"step", "120"}, {"time", "0.25"}}};
  ASSERT_TRUE(store->finish_run("f", RunState::kFailed, err, "").ok());
  auto s = store->get_run("s");
  EXPECT_EQ(s->state, RunState::kSucceeded);
  EXPECT_EQ(s->summary, std::string("sum\0mary", 8));
  EXPECT_GE(s->end_time, s->start_time);
  auto f = store->get_run("f");
  EXPECT_EQ(f->state, RunState::kFailed);
  EXPECT_EQ(f->error.code, 13);
  EXPECT_EQ(f->error.reason, "SOLVER_DIVERGED");
  EXPECT_EQ(f->error.message, err.message);
  EXPECT_EQ(f->error.metadata, err.metadata);
  for (const char* id : {"s", "f"}) {
    Status st = store->request_cancel(id, nullptr);
    EXPECT_EQ(st.code, Status::Code::kFailedPrecondition);
    EXPECT_NE(st.message.find(id == std::string("s") ? "SUCCEEDED" : "FAILED"), std::string::npos) << st.message;
    EXPECT_EQ(store->finish_run(id, RunState::kCancelled, {}, "").code, Status::Code::kFailedPrecondition);
    EXPECT_EQ(store->requeue_run(id, "x").code, Status::Code::kFailedPrecondition);
  }
}

TEST_P(StoreQueue, CancellingRunMayStillSucceed) {
  auto store = open_store();
  ASSERT_TRUE(store->insert_run(make_run("r"), nullptr).ok());
  ASSERT_TRUE(store->claim_next_run());
  ASSERT_TRUE(store->request_cancel("r", nullptr).ok());
  ASSERT_TRUE(store->finish_run("r", RunState::kSucceeded, {}, "").ok());
  EXPECT_EQ(store->get_run("r")->state, RunState::kSucceeded);
}

TEST_P(StoreQueue, RequeueRunDropsPartialResultsAndKeepsSeqMonotone) {
  auto store = open_store();
  ASSERT_TRUE(store->insert_run(make_run("r"), nullptr).ok());
  EXPECT_EQ(store->requeue_run("r", "n").code, Status::Code::kFailedPrecondition);  // QUEUED
  EXPECT_EQ(store->requeue_run("zz", "n").code, Status::Code::kNotFound);
  ASSERT_TRUE(store->claim_next_run());
  auto w = store->begin_results("r", {{"x", "m", "", 0}});
  ASSERT_TRUE(w);
  const double v = 1.0;
  w->append_row(0.0, &v, 1);
  w->flush(true);
  EXPECT_EQ(store->get_run("r")->last_seq, 1);
  ASSERT_TRUE(store->requeue_run("r", "drained at shutdown").ok());
  auto r = store->get_run("r");
  EXPECT_EQ(r->state, RunState::kQueued);
  EXPECT_EQ(r->note, "drained at shutdown");
  EXPECT_TRUE(store->channels("r").empty());
  EXPECT_TRUE(store->read_chunks("r", 0, {}, 1000).empty());
  // The old writer is retired: what it writes now is dropped.
  w->append_row(1.0, &v, 1);
  w->flush(true);
  EXPECT_TRUE(store->read_chunks("r", 0, {}, 1000).empty());
  auto again = store->claim_next_run();
  ASSERT_TRUE(again);
  EXPECT_EQ(again->attempt, 2);
  auto w2 = store->begin_results("r", {{"x", "m", "", 0}});
  w2->append_row(0.0, &v, 1);
  w2->flush(true);
  auto chunks = store->read_chunks("r", 0, {}, 1000);
  ASSERT_EQ(chunks.size(), 1u);
  EXPECT_EQ(chunks[0].seq, 2);  // never reused
}

TEST_P(StoreQueue, RequeueInterruptedRunsAtStartUp) {
  {
    auto store = open_store();
    Micros t = 1;
    for (const char* id : {"queued", "running", "cancelling", "done"}) {
      ASSERT_TRUE(store->insert_run(make_run(id, id == std::string("queued") ? -5 : 0, t++), nullptr).ok());
    }
    ASSERT_TRUE(store->claim_next_run());  // running
    ASSERT_TRUE(store->claim_next_run());  // cancelling
    ASSERT_TRUE(store->claim_next_run());  // done
    ASSERT_TRUE(store->request_cancel("cancelling", nullptr).ok());
    ASSERT_TRUE(store->finish_run("done", RunState::kSucceeded, {}, "").ok());
    auto w = store->begin_results("running", {{"x", "m", "", 0}});
    const double v = 2.0;
    w->append_row(0.5, &v, 1);
    w->flush(true);
    store->update_progress("running", {0.5, 0.25, 10, 3.0, 0});
    // Process "dies" with runs RUNNING and CANCELLING (the store is closed without finishing them).
  }
  auto store = open_store();
  std::vector<std::string> cancelled;
  auto requeued = store->requeue_interrupted_runs(&cancelled);
  EXPECT_EQ(requeued, (std::vector<std::string>{"running"}));
  EXPECT_EQ(cancelled, (std::vector<std::string>{"cancelling"}));
  auto r = store->get_run("running");
  EXPECT_EQ(r->state, RunState::kQueued);
  EXPECT_EQ(r->note, "requeued after restart (was RUNNING)");
  EXPECT_EQ(r->progress.fraction, 0);
  EXPECT_EQ(store->read_chunks("running", 0, {}, 100).size(), 1u);  // kept until the next attempt starts
  auto c = store->get_run("cancelling");
  EXPECT_EQ(c->state, RunState::kCancelled);
  EXPECT_EQ(c->error.reason, "CANCELLED");
  EXPECT_EQ(store->get_run("done")->state, RunState::kSucceeded);
  EXPECT_TRUE(store->requeue_interrupted_runs().empty());  // idempotent
  // The requeued run is claimed before the lower-priority queued one, as attempt 2.
  auto next = store->claim_next_run();
  ASSERT_TRUE(next);
  EXPECT_EQ(next->id, "running");
  EXPECT_EQ(next->attempt, 2);
}

TEST_P(StoreQueue, ProgressIsStoredForRunningRunsOnly) {
  auto store = open_store();
  ASSERT_TRUE(store->insert_run(make_run("r"), nullptr).ok());
  store->update_progress("r", {1.0, 0.5, 3, 2.0, 0});  // QUEUED: ignored
  auto w = store->begin_results("r", {{"x", "", "", 0}});  // not RUNNING: refused
  EXPECT_FALSE(w);
  ASSERT_TRUE(store->claim_next_run());
  for (int i = 1; i <= 100; ++i) store->update_progress("r", {0.01 * i, 0.001 * i, i, 100.0 - i, 0});
  ASSERT_TRUE(store->finish_run("r", RunState::kSucceeded, {}, "").ok());  // commits after the updates
  auto r = store->get_run("r");
  EXPECT_DOUBLE_EQ(r->progress.sim_time, 1.0);  // the newest update wins
  EXPECT_DOUBLE_EQ(r->progress.fraction, 0.1);
  EXPECT_EQ(r->progress.step, 100);
  EXPECT_DOUBLE_EQ(r->progress.eta_seconds, 0.0);
  EXPECT_GT(r->progress.update_time, 0);
}

FSDYN_STORE_BACKENDS(StoreQueue);

}  // namespace
}  // namespace fsdyn::storage
