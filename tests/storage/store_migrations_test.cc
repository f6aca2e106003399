// Opening a database: pragmas, numbered migrations (an old-version file is upgraded in place, a newer one is
// refused untouched), integrity checks at open, and the errors of bad paths and options. Reference: the
// schema contract in storage/migrations.h and docs/storage.md, checked through independent SQLite connections.
#include "storage/migrations.h"

#include <gtest/gtest.h>
#include <sqlite3.h>

#include <cstdio>
#include <fstream>
#include <thread>

#include "storage/store.h"
#include "temp_db.h"

namespace fsdyn::storage {
namespace {

using testing::make_run;
using testing::open_store;
using testing::TempDir;

// One-value query through a fresh raw connection (independent of the store's code).
std::string query(const std::string& path, const std::string& sql) {
  sqlite3* db = nullptr;
  sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READWRITE, nullptr);
  sqlite3_stmt* s = nullptr;
  std::string out = "<error>";
  if (sqlite3_prepare_v2(db, sql.c_str(), -1, &s, nullptr) == SQLITE_OK) {
    int rc = sqlite3_step(s);
    if (rc == SQLITE_ROW) {
      const unsigned char* p = sqlite3_column_text(s, 0);
      out = p ? reinterpret_cast<const char*>(p) : "";
    } else if (rc == SQLITE_DONE) {
      out = "";
    }
  }
  sqlite3_finalize(s);
  sqlite3_close(db);
  return out;
}

TEST(StoreOpen, NewFileGetsWalPagesAndEveryMigration) {
  TempDir dir;
  auto store = open_store(dir);
  const std::string path = dir.file("t.db");
  EXPECT_EQ(query(path, "PRAGMA journal_mode"), "wal");
  EXPECT_EQ(query(path, "PRAGMA page_size"), "16384");
  EXPECT_EQ(query(path, "SELECT count(*) FROM schema_migrations"), std::to_string(detail::latest_schema_version()));
  EXPECT_EQ(query(path, "SELECT max(version) FROM schema_migrations"), "4");
  // Migration 4 (batch jobs): the runs' job and marker columns and the sweep points table.
  EXPECT_EQ(query(path, "SELECT count(*) FROM pragma_table_info('runs') WHERE name IN ('batch_job', 'batch_marker')"), "2");
  EXPECT_EQ(query(path, "SELECT count(*) FROM sqlite_master WHERE name = 'sweep_points'"), "1");
  EXPECT_EQ(query(path, "SELECT count(*) FROM sqlite_master WHERE name IN ('chunks_time', 'chunks_seq', 'runs_queue', "
                        "'runs_request_id', 'runs_owner')"),
            "5");
  EXPECT_EQ(store->integrity_check(), "ok");
}

TEST(StoreOpen, VersionOneDatabaseIsMigratedAndKeepsItsData) {
  TempDir dir;
  const std::string path = dir.file("old.db");
  {
    detail::Db db(path, true);
    ASSERT_TRUE(detail::migrate(db, 1).ok());
    EXPECT_EQ(detail::schema_version(db), 1);
    // Rows as a version-1 fsdyn wrote them (no note column yet).
    db.exec(
        "INSERT INTO runs(id, kind, spec, state, create_time, priority) VALUES('old', 'slosh', x'0102', 1, 5, 2);"
        "INSERT INTO run_labels VALUES('old', 'campaign', 'legacy');");
  }
  EXPECT_EQ(query(path, "SELECT count(*) FROM pragma_table_info('runs') WHERE name = 'note'"), "0");
  auto store = open_store(dir, {}, "old.db");
  ASSERT_TRUE(store);
  EXPECT_EQ(query(path, "SELECT max(version) FROM schema_migrations"), "4");
  auto r = store->get_run("old");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->kind, "slosh");
  EXPECT_EQ(r->spec, "\x01\x02");
  EXPECT_EQ(r->labels.at("campaign"), "legacy");
  EXPECT_EQ(r->note, "");
  auto claimed = store->claim_next_run();  // uses the version-2 queue index
  ASSERT_TRUE(claimed);
  EXPECT_EQ(claimed->id, "old");
}

TEST(StoreOpen, NewerSchemaIsRefusedAndLeftUntouched) {
  TempDir dir;
  const std::string path = dir.file("t.db");
  { open_store(dir); }
  query(path, "INSERT INTO schema_migrations VALUES(99, 'from the future', 0)");
  Status st;
  auto store = Store::open(path, {}, &st);
  EXPECT_FALSE(store);
  EXPECT_EQ(st.code, Status::Code::kFailedPrecondition);
  EXPECT_NE(st.message.find("schema version 99"), std::string::npos) << st.message;
  EXPECT_NE(st.message.find("newer"), std::string::npos) << st.message;
  EXPECT_EQ(query(path, "SELECT count(*) FROM schema_migrations"), "5");
}

TEST(StoreOpen, NotADatabaseIsDataLoss) {
  TempDir dir;
  const std::string path = dir.file("junk.db");
  { std::ofstream(path) << std::string(20000, 'x'); }
  Status st;
  EXPECT_FALSE(Store::open(path, {}, &st));
  EXPECT_EQ(st.code, Status::Code::kDataLoss) << st.message;
  EXPECT_NE(st.message.find(path), std::string::npos) << st.message;
}

TEST(StoreOpen, CorruptPageFailsTheOpenCheck) {
  TempDir dir;
  const std::string path = dir.file("t.db");
  {
    StoreOptions o;
    o.chunk_samples = 64;
    auto store = open_store(dir, o);
    ASSERT_TRUE(store->insert_run(make_run("r"), nullptr).ok());
    ASSERT_TRUE(store->claim_next_run());
    auto w = store->begin_results("r", {{"a", "", "", 0}, {"b", "", "", 0}});
    for (int i = 0; i < 20000; ++i) {
      double v[2] = {double(i), -double(i)};
      w->append_row(i, v, 2);
    }
    ASSERT_TRUE(store->finish_run("r", RunState::kSucceeded, {}, "").ok());
  }  // last connection closed: the WAL is checkpointed into the main file
  // Scribble over the b-tree page headers of pages 8..11 (16 KiB pages).
  {
    std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
    for (int page = 7; page < 11; ++page) {
      f.seekp(static_cast<std::streamoff>(page) * 16384);
      f.write(std::string(64, '\x7f').data(), 64);
    }
  }
  Status st;
  EXPECT_FALSE(Store::open(path, {}, &st));
  EXPECT_EQ(st.code, Status::Code::kDataLoss) << st.message;
}

TEST(StoreOpen, BadOptionsAndPathsAreNamed) {
  TempDir dir;
  StoreOptions o;
  o.chunk_samples = 0;
  o.flush_interval = std::chrono::milliseconds(0);
  Status st;
  EXPECT_FALSE(Store::open(":memory:", o, &st));
  EXPECT_EQ(st.code, Status::Code::kInvalidArgument);
  for (const char* field : {"path", "options.chunk_samples", "options.flush_interval"}) {
    EXPECT_NE(st.message.find(field), std::string::npos) << field << " in " << st.message;
  }
  const std::string missing = dir.file("no/such/dir/t.db");
  EXPECT_FALSE(Store::open(missing, {}, &st));
  EXPECT_EQ(st.code, Status::Code::kInternal);
  EXPECT_NE(st.message.find(missing), std::string::npos) << st.message;
}

TEST(StoreOpen, TwoStoresOnOneFileShareIt) {
  // Two processes (here two Store objects with their own writer connections) serialize on BEGIN IMMEDIATE
  // and busy_timeout; each sees the other's committed runs.
  TempDir dir;
  auto a = open_store(dir);
  auto b = open_store(dir);
  std::thread ta([&] {
    for (int i = 0; i < 50; ++i) EXPECT_TRUE(a->insert_run(make_run(std::string("a").append(std::to_string(i))), nullptr).ok());
  });
  std::thread tb([&] {
    for (int i = 0; i < 50; ++i) EXPECT_TRUE(b->insert_run(make_run(std::string("b").append(std::to_string(i))), nullptr).ok());
  });
  ta.join();
  tb.join();
  EXPECT_EQ(a->list_runs({}).total, 100);
  EXPECT_EQ(b->list_runs({}).total, 100);
}

}  // namespace
}  // namespace fsdyn::storage
