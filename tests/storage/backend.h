// The store test suites run against every backend (GoogleTest value-parametrised tests): each test gets a
// fresh database of its backend (a SQLite file in a temporary folder, or a PostgreSQL schema of its own in
// the test cluster that tests/cluster/start_postgres.sh starts, the CTest fixture "postgres") and opens
// stores on it by URL (Store::open_url), so a test can close a store and open another on the same data.
//
// PostgreSQL is found through FSDYN_TEST_PG_URL (a libpq URL) or FSDYN_TEST_PG_STATE (the folder where
// start_postgres.sh wrote `url`); CTest sets the latter. When neither is there the PostgreSQL tests FAIL:
// CI installs postgresql-15, and a skipped backend would pass unseen.
#pragma once

#include <gtest/gtest.h>
#include <sqlite3.h>
#include <unistd.h>

#include <atomic>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <random>
#include <string>

#include "storage/postgres_conn.h"
#include "storage/store.h"
#include "temp_db.h"

namespace fsdyn::storage::testing {

class TestDatabase {
 public:
  virtual ~TestDatabase() = default;
  virtual std::string url() const = 0;  // what Store::open_url takes
  // The first column of the first row of a query run behind the stores' back (an independent check).
  virtual int64_t query_int(const std::string& sql) = 0;
  virtual void exec(const std::string& sql) = 0;
};

class SqliteTestDatabase : public TestDatabase {
 public:
  std::string url() const override { return dir_.file("t.db"); }
  int64_t query_int(const std::string& sql) override {
    sqlite3* db = nullptr;
    int64_t out = -1;
    if (sqlite3_open_v2(url().c_str(), &db, SQLITE_OPEN_READONLY, nullptr) == SQLITE_OK) {
      sqlite3_stmt* s = nullptr;
      if (sqlite3_prepare_v2(db, sql.c_str(), -1, &s, nullptr) == SQLITE_OK && sqlite3_step(s) == SQLITE_ROW) {
        out = sqlite3_column_int64(s, 0);
      }
      sqlite3_finalize(s);
    }
    sqlite3_close(db);
    return out;
  }
  void exec(const std::string& sql) override {
    sqlite3* db = nullptr;
    ASSERT_EQ(sqlite3_open_v2(url().c_str(), &db, SQLITE_OPEN_READWRITE, nullptr), SQLITE_OK);
    sqlite3_busy_timeout(db, 5000);
    EXPECT_EQ(sqlite3_exec(db, sql.c_str(), nullptr, nullptr, nullptr), SQLITE_OK) << sql;
    sqlite3_close(db);
  }

 private:
  TempDir dir_;
};

// The libpq URL of the test cluster, or "" (and a test failure naming what is missing).
inline std::string postgres_test_url() {
  if (const char* url = std::getenv("FSDYN_TEST_PG_URL"); url && *url) return url;
  const char* state = std::getenv("FSDYN_TEST_PG_STATE");
  std::string url;
  if (state && *state) std::getline(std::ifstream(std::string(state) + "/url"), url);
  if (url.empty()) {
    ADD_FAILURE() << "no PostgreSQL for the tests: run them through ctest (fixture \"postgres\", "
                     "tests/cluster/start_postgres.sh; needs postgresql-15, make deps) or set FSDYN_TEST_PG_URL"
                  << (state ? std::string("; ") + state + "/url is missing" : std::string());
  }
  return url;
}

// A schema of its own in the test database: tests running in parallel never see each other's runs.
class PostgresTestDatabase : public TestDatabase {
 public:
  PostgresTestDatabase() {
    base_ = postgres_test_url();
    if (base_.empty()) return;
    static std::atomic<int> counter{0};
    schema_ = "t_" + std::to_string(::getpid()) + "_" + std::to_string(counter++) + "_" +
              std::to_string(std::random_device{}() % 100000);
    try {
      detail::PgConn(base_).exec_script("CREATE SCHEMA " + schema_);
    } catch (const detail::PgError& e) {
      ADD_FAILURE() << "cannot create the test schema on " << base_ << ": " << e.what();
      schema_.clear();
    }
  }
  ~PostgresTestDatabase() override {
    if (schema_.empty()) return;
    try {
      detail::PgConn(base_).exec_script("DROP SCHEMA " + schema_ + " CASCADE");
    } catch (const detail::PgError&) {
    }
  }
  std::string url() const override {
    if (schema_.empty()) return "postgresql://missing-test-cluster";
    return base_ + (base_.find('?') == std::string::npos ? "?" : "&") + "options=-csearch_path%3D" + schema_;
  }
  std::string conninfo() const { return url(); }
  int64_t query_int(const std::string& sql) override {
    detail::PgConn c(url());
    detail::PgResult r = c.exec_once(sql);
    return r.rows() ? r.i64(0, 0) : -1;
  }
  void exec(const std::string& sql) override {
    try {
      detail::PgConn(url()).exec_script(sql);
    } catch (const detail::PgError& e) {
      ADD_FAILURE() << sql << ": " << e.what();
    }
  }

 private:
  std::string base_, schema_;
};

inline std::unique_ptr<TestDatabase> make_test_database(const std::string& backend) {
  if (backend == "postgresql") return std::make_unique<PostgresTestDatabase>();
  return std::make_unique<SqliteTestDatabase>();
}

// Base of every parametrised store suite: GetParam() is the backend, "sqlite" or "postgresql".
class BackendTest : public ::testing::TestWithParam<std::string> {
 protected:
  TestDatabase& db() {
    if (!db_) db_ = make_test_database(GetParam());
    return *db_;
  }
  bool is_postgres() const { return GetParam() == "postgresql"; }
  // Opens a store on this test's database (the same data every call), failing the test if it cannot.
  std::unique_ptr<Store> open_store(StoreOptions options = {}) {
    Status st;
    auto store = Store::open_url(db().url(), options, &st);
    EXPECT_TRUE(st.ok()) << st.message;
    return store;
  }

 private:
  std::unique_ptr<TestDatabase> db_;  // declared first in derived fixtures' lifetime: outlives their stores
};

}  // namespace fsdyn::storage::testing

// Runs the suite once per backend, the backend in the test name (Backends/StoreRuns.X/postgresql).
#define FSDYN_STORE_BACKENDS(suite)                                                           \
  INSTANTIATE_TEST_SUITE_P(Backends, suite, ::testing::Values("sqlite", "postgresql"),        \
                           [](const ::testing::TestParamInfo<std::string>& i) { return i.param; })
