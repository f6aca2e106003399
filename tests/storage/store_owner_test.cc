// What the service's isolation and limits ask of the store (docs/operations.md): ListRuns filtered by owner
// (counts included), claim_next_run passing over owners at their running limit while keeping the queue
// order for the rest, and a size-capped database (StoreOptions::max_bytes, PRAGMA max_page_count) whose
// chunk writes fail as ResourceExhausted in RunWriter::status() while reads and state changes still work.
#include <gtest/gtest.h>

#include <filesystem>

#include "storage/store.h"
#include "backend.h"

namespace fsdyn::storage {
namespace {

using testing::make_run;

class StoreOwner : public testing::BackendTest {};

RunRecord owned(const std::string& id, const std::string& owner, int priority = 0, Micros t = 0) {
  RunRecord r = make_run(id, priority, t);
  r.owner = owner;
  return r;
}

TEST_P(StoreOwner, ListRunsByOwnerCountsOnlyTheirRuns) {
  auto store = open_store();
  for (int i = 0; i < 5; ++i) ASSERT_TRUE(store->insert_run(owned("a" + std::to_string(i), "alice", 0, 100 + i), nullptr).ok());
  for (int i = 0; i < 3; ++i) ASSERT_TRUE(store->insert_run(owned("b" + std::to_string(i), "bob", 0, 200 + i), nullptr).ok());
  RunQuery q;
  q.owner = "bob";
  auto page = store->list_runs(q);
  EXPECT_EQ(page.total, 3);
  ASSERT_EQ(page.runs.size(), 3u);
  for (const auto& r : page.runs) EXPECT_EQ(r.owner, "bob");
  q.owner = "alice";
  q.states = {RunState::kQueued};
  q.limit = 0;  // count only
  page = store->list_runs(q);
  EXPECT_EQ(page.total, 5);
  EXPECT_TRUE(page.runs.empty());
  q.owner = "carol";
  EXPECT_EQ(store->list_runs(q).total, 0);
}

TEST_P(StoreOwner, ClaimPassesOverSkippedOwnersInQueueOrder) {
  auto store = open_store();
  // Queue order by priority then age: a-hi, b-hi, a-lo, b-lo.
  ASSERT_TRUE(store->insert_run(owned("a-hi", "alice", 5, 10), nullptr).ok());
  ASSERT_TRUE(store->insert_run(owned("b-hi", "bob", 5, 20), nullptr).ok());
  ASSERT_TRUE(store->insert_run(owned("a-lo", "alice", 1, 5), nullptr).ok());
  ASSERT_TRUE(store->insert_run(owned("b-lo", "bob", 1, 6), nullptr).ok());
  EXPECT_EQ(store->claim_next_run({"alice"})->id, "b-hi");
  EXPECT_EQ(store->claim_next_run({"alice"})->id, "b-lo");
  EXPECT_FALSE(store->claim_next_run({"alice"}));  // only alice's runs are left
  EXPECT_FALSE(store->claim_next_run({"alice", "bob"}));
  EXPECT_EQ(store->claim_next_run()->id, "a-hi");
  EXPECT_EQ(store->claim_next_run({"bob"})->id, "a-lo");
}

// SQLite only: max_bytes is its page cap (PRAGMA max_page_count); a PostgreSQL server's disk is its own.
TEST(StoreOwnerSqlite, CappedDatabaseFailsChunkWritesAsResourceExhausted) {
  testing::TempDir dir;
  StoreOptions o;
  o.max_bytes = 1 << 20;  // 1 MiB = 64 pages of 16 KiB
  o.chunk_samples = 1024;
  auto store = testing::open_store(dir, o);
  ASSERT_TRUE(store);
  ASSERT_TRUE(store->insert_run(make_run("r"), nullptr).ok());
  ASSERT_TRUE(store->claim_next_run());
  Status st;
  auto w = store->begin_results("r", {{"x", "m", "", 0}, {"y", "m", "", 0}}, &st);
  ASSERT_TRUE(w) << st.message;
  // 2 channels x 16 bytes x 100k rows = 3.2 MB of blobs: past the cap.
  const double v[2] = {1, 2};
  for (int i = 0; i < 100000; ++i) w->append_row(i, v, 2);
  w->flush(true);
  const Status ws = w->status();
  EXPECT_EQ(ws.code, Status::Code::kResourceExhausted) << ws.message;
  EXPECT_NE(ws.message.find("full"), std::string::npos) << ws.message;
  // What fitted is readable, the file stayed under its cap, and the run can still be ended.
  std::vector<double> t, x;
  ASSERT_TRUE(store->read_series("r", 0, 0, 1e9, &t, &x).ok());
  EXPECT_GT(t.size(), 1000u);
  EXPECT_LT(t.size(), 100000u);
  EXPECT_LE(std::filesystem::file_size(dir.file("t.db")), static_cast<uintmax_t>(o.max_bytes));
  RunError e;
  e.reason = "DISK_FULL";
  EXPECT_TRUE(store->finish_run("r", RunState::kFailed, e, "").ok());
  EXPECT_EQ(store->get_run("r")->state, RunState::kFailed);
  EXPECT_EQ(store->integrity_check(), "ok");
}

FSDYN_STORE_BACKENDS(StoreOwner);

}  // namespace
}  // namespace fsdyn::storage
