// Runs: insert/get round trip, request_id idempotency (AIP-155), listing with filters, order and pagination
// (AIP-132/158), delete. References: the contracts in storage/store.h, and for listings an independent
// filter/sort of the inserted records in the test itself.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "storage/store.h"
#include "backend.h"

namespace fsdyn::storage {
namespace {

using testing::make_run;

class StoreRuns : public testing::BackendTest {};

TEST_P(StoreRuns, InsertThenGetReturnsEveryField) {
  auto store = open_store();
  RunRecord r = make_run("r1", 7, 1'700'000'000'000'000);
  r.request_id = "req-1";
  r.labels = {{"campaign", "a"}, {"tank", "t2"}};
  r.max_wall_time_ms = 60'000;
  r.state = RunState::kSucceeded;  // ignored: a new run is QUEUED
  ASSERT_TRUE(store->insert_run(r, nullptr).ok());
  auto got = store->get_run("r1");
  ASSERT_TRUE(got);
  EXPECT_EQ(got->id, "r1");
  EXPECT_EQ(got->kind, "rig");
  EXPECT_EQ(got->title, r.title);
  EXPECT_EQ(got->spec, r.spec);  // opaque bytes, NUL included
  EXPECT_EQ(got->request_id, "req-1");
  EXPECT_EQ(got->owner, "alice");
  EXPECT_EQ(got->labels, r.labels);
  EXPECT_EQ(got->priority, 7);
  EXPECT_EQ(got->state, RunState::kQueued);
  EXPECT_EQ(got->create_time, r.create_time);
  EXPECT_EQ(got->start_time, 0);
  EXPECT_EQ(got->max_wall_time_ms, 60'000);
  EXPECT_EQ(got->attempt, 0);
  EXPECT_EQ(got->last_seq, 0);
  EXPECT_LT(got->progress.eta_seconds, 0);
  EXPECT_FALSE(store->get_run("nope"));
}

TEST_P(StoreRuns, ZeroCreateTimeMeansNow) {
  auto store = open_store();
  ASSERT_TRUE(store->insert_run(make_run("r1"), nullptr).ok());
  using namespace std::chrono;
  const Micros now = duration_cast<microseconds>(system_clock::now().time_since_epoch()).count();
  EXPECT_NEAR(static_cast<double>(store->get_run("r1")->create_time), static_cast<double>(now), 5e6);
}

TEST_P(StoreRuns, RepeatedRequestIdReturnsTheFirstRun) {
  auto store = open_store();
  RunRecord a = make_run("a");
  a.request_id = "same";
  std::optional<RunRecord> existing;
  ASSERT_TRUE(store->insert_run(a, &existing).ok());
  EXPECT_FALSE(existing);
  RunRecord b = make_run("b", 3);
  b.request_id = "same";
  ASSERT_TRUE(store->insert_run(b, &existing).ok());
  ASSERT_TRUE(existing);
  EXPECT_EQ(existing->id, "a");
  EXPECT_FALSE(store->get_run("b"));
  EXPECT_EQ(store->list_runs({}).total, 1);
  // Runs without a request_id never collide with each other.
  ASSERT_TRUE(store->insert_run(make_run("c"), &existing).ok());
  ASSERT_TRUE(store->insert_run(make_run("d"), &existing).ok());
  EXPECT_FALSE(existing);
  EXPECT_EQ(store->list_runs({}).total, 3);
}

// Request-id retention (store.h prune_request_ids): the request hash is stored with its id, and pruning
// forgets ids of runs created before the cutoff (the runs stay), so the same id then makes a new run.
TEST_P(StoreRuns, RequestHashIsKeptAndOldRequestIdsArePruned) {
  auto store = open_store();
  RunRecord old_run = make_run("old", 0, 1'700'000'000'000'000);
  old_run.request_id = "req-old";
  old_run.request_hash = "hash-1";
  RunRecord new_run = make_run("new", 0, 1'700'000'100'000'000);
  new_run.request_id = "req-new";
  ASSERT_TRUE(store->insert_run(old_run, nullptr).ok());
  ASSERT_TRUE(store->insert_run(new_run, nullptr).ok());
  EXPECT_EQ(store->get_run("old")->request_hash, "hash-1");
  auto pruned = store->prune_request_ids(1'700'000'050'000'000);
  ASSERT_TRUE(pruned.ok()) << pruned.status().message;
  EXPECT_EQ(*pruned, 1);
  EXPECT_EQ(store->get_run("old")->request_id, "");
  EXPECT_EQ(store->get_run("new")->request_id, "req-new");
  std::optional<RunRecord> existing;
  RunRecord again = make_run("again", 0, 0);
  again.request_id = "req-old";
  ASSERT_TRUE(store->insert_run(again, &existing).ok());
  EXPECT_FALSE(existing);  // a new run, not the pruned one
  EXPECT_TRUE(store->get_run("again"));
}

TEST_P(StoreRuns, BadInsertsNameTheField) {
  auto store = open_store();
  RunRecord r;
  Status st = store->insert_run(r, nullptr);
  EXPECT_EQ(st.code, Status::Code::kInvalidArgument);
  EXPECT_NE(st.message.find("run.id"), std::string::npos);
  EXPECT_NE(st.message.find("run.kind"), std::string::npos);  // both violations in one answer
  ASSERT_TRUE(store->insert_run(make_run("x"), nullptr).ok());
  st = store->insert_run(make_run("x"), nullptr);
  EXPECT_EQ(st.code, Status::Code::kAlreadyExists);
}

class StoreListing : public testing::BackendTest {
 protected:
  void SetUp() override {
    store_ = open_store();
    // 30 runs: kinds alternate, priorities cycle 0..4, labels on every third, strictly increasing create time
    // with two ties to exercise the id tie-break.
    for (int i = 0; i < 30; ++i) {
      RunRecord r = make_run("run" + std::to_string(100 + i), i % 5, 1000 + (i == 11 ? 10 : i), i % 2 ? "slosh" : "rig");
      if (i % 3 == 0) r.labels = {{"campaign", "c" + std::to_string(i % 2)}, {"who", "bob"}};
      ASSERT_TRUE(store_->insert_run(r, nullptr).ok());
      all_.push_back(r);
    }
    // Move a few into other states.
    auto claimed = store_->claim_next_run();  // priority 4, oldest: run104
    ASSERT_TRUE(claimed);
    EXPECT_EQ(claimed->id, "run104");
    ASSERT_TRUE(store_->request_cancel("run100", nullptr).ok());
  }
  std::vector<std::string> ids(const RunPage& p) {
    std::vector<std::string> out;
    for (const auto& r : p.runs) out.push_back(r.id);
    return out;
  }
  std::unique_ptr<Store> store_;
  std::vector<RunRecord> all_;
};

TEST_P(StoreListing, FiltersAreAndedAndCounted) {
  RunQuery q;
  q.kind = "slosh";
  q.min_priority = 2;
  q.limit = 100;
  auto page = store_->list_runs(q);
  // Independent count: odd i with i % 5 >= 2.
  int expected = 0;
  for (int i = 0; i < 30; ++i) expected += (i % 2 == 1 && i % 5 >= 2);
  EXPECT_EQ(page.total, expected);
  EXPECT_EQ(static_cast<int>(page.runs.size()), expected);
  for (const auto& r : page.runs) {
    EXPECT_EQ(r.kind, "slosh");
    EXPECT_GE(r.priority, 2);
  }

  RunQuery labels;
  labels.labels = {{"campaign", "c0"}, {"who", "bob"}};
  page = store_->list_runs(labels);
  // i % 3 == 0 and i even: 0, 6, 12, 18, 24.
  EXPECT_EQ(page.total, 5);
  for (const auto& r : page.runs) EXPECT_EQ(r.labels.at("campaign"), "c0");

  RunQuery states;
  states.states = {RunState::kRunning, RunState::kCancelled};
  EXPECT_EQ(ids(store_->list_runs(states)), (std::vector<std::string>{"run104", "run100"}));

  RunQuery window;
  window.created_after = 1005;
  window.created_before = 1009;
  window.order = RunQuery::Order::kCreateTimeAsc;
  EXPECT_EQ(ids(store_->list_runs(window)), (std::vector<std::string>{"run106", "run107", "run108"}));

  RunQuery none;
  none.labels = {{"campaign", "zzz"}};
  EXPECT_EQ(store_->list_runs(none).total, 0);
}

TEST_P(StoreListing, OrdersMatchAnIndependentSort) {
  auto sorted = all_;
  std::sort(sorted.begin(), sorted.end(), [](const RunRecord& a, const RunRecord& b) {
    if (a.priority != b.priority) return a.priority > b.priority;
    if (a.create_time != b.create_time) return a.create_time < b.create_time;
    return a.id < b.id;
  });
  RunQuery q;
  q.order = RunQuery::Order::kPriorityDesc;
  q.limit = 100;
  auto page = store_->list_runs(q);
  ASSERT_EQ(page.runs.size(), sorted.size());
  for (size_t i = 0; i < sorted.size(); ++i) EXPECT_EQ(page.runs[i].id, sorted[i].id) << i;

  q.order = RunQuery::Order::kCreateTimeDesc;
  page = store_->list_runs(q);
  for (size_t i = 1; i < page.runs.size(); ++i) {
    const auto &a = page.runs[i - 1], &b = page.runs[i];
    EXPECT_TRUE(a.create_time > b.create_time || (a.create_time == b.create_time && a.id > b.id)) << i;
  }
}

TEST_P(StoreListing, PagesCoverTheSetExactlyOnce) {
  RunQuery q;
  q.limit = 7;
  std::set<std::string> seen;
  int pages = 0;
  for (q.offset = 0;; q.offset += q.limit) {
    auto page = store_->list_runs(q);
    EXPECT_EQ(page.total, 30);
    if (page.runs.empty()) break;
    ++pages;
    for (const auto& r : page.runs) EXPECT_TRUE(seen.insert(r.id).second) << r.id;
  }
  EXPECT_EQ(pages, 5);  // 7+7+7+7+2
  EXPECT_EQ(seen.size(), 30u);
  q.limit = 0;  // count only
  auto page = store_->list_runs(q);
  EXPECT_TRUE(page.runs.empty());
  EXPECT_EQ(page.total, 30);
}

TEST_P(StoreRuns, DeleteRemovesTheRunAndRefusesRunningOnes) {
  auto store = open_store();
  RunRecord r = make_run("r1");
  r.labels = {{"k", "v"}};
  ASSERT_TRUE(store->insert_run(r, nullptr).ok());
  RunRecord r2 = make_run("r2");
  r2.labels = {{"k", "v"}};
  ASSERT_TRUE(store->insert_run(r2, nullptr).ok());
  EXPECT_EQ(store->delete_run("zz").code, Status::Code::kNotFound);
  auto claimed = store->claim_next_run();
  ASSERT_TRUE(claimed);
  EXPECT_EQ(store->delete_run(claimed->id).code, Status::Code::kFailedPrecondition);
  ASSERT_TRUE(store->request_cancel(claimed->id, nullptr).ok());  // CANCELLING: still refused
  EXPECT_EQ(store->delete_run(claimed->id).code, Status::Code::kFailedPrecondition);
  const std::string other = claimed->id == "r1" ? "r2" : "r1";
  ASSERT_TRUE(store->delete_run(other).ok());
  EXPECT_FALSE(store->get_run(other));
  RunQuery q;
  q.labels = {{"k", "v"}};
  EXPECT_EQ(store->list_runs(q).total, 1);  // only the claimed run's labels are left
  // The id is free again.
  EXPECT_TRUE(store->insert_run(make_run(other), nullptr).ok());
}

FSDYN_STORE_BACKENDS(StoreListing);
FSDYN_STORE_BACKENDS(StoreRuns);

}  // namespace
}  // namespace fsdyn::storage
