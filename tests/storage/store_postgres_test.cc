// What only the PostgreSQL store has: several stores (front-ends) on one database. A run created through one
// is read, streamed and cancelled through another; a cancel reaches the holder's worker through the database;
// start-up requeues only runs whose lease expired; a holder that dies (a forked child that _exits without
// closing, as SIGKILL would) has its run requeued by lease expiry and claimed again as attempt 2; a holder
// that lost its lease cannot finish or write the new attempt. References: the Store contracts (store.h) and
// the lease rules of docs/storage.md "PostgreSQL"; times are bounds with wide margins for a loaded machine.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <condition_variable>
#include <mutex>
#include <thread>

#include "backend.h"
#include "storage/postgres_migrations.h"

namespace fsdyn::storage {
namespace {

using testing::make_run;
using testing::PostgresTestDatabase;
using Clock = std::chrono::steady_clock;

std::unique_ptr<Store> open_on(const PostgresTestDatabase& db, int lease_ms = 30000) {
  Status st;
  auto store = Store::open_url(db.url() + "&fsdyn_lease_ms=" + std::to_string(lease_ms), {}, &st);
  EXPECT_TRUE(store) << st.message;
  return store;
}

// Collects the ids the store's stop listener reports.
struct StopLog {
  std::mutex mu;
  std::condition_variable cv;
  std::vector<std::string> ids;
  void attach(Store& s) {
    s.set_stop_listener([this](const std::string& id) {
      std::lock_guard lock(mu);
      ids.push_back(id);
      cv.notify_all();
    });
  }
  bool wait_for(const std::string& id, std::chrono::seconds limit) {
    std::unique_lock lock(mu);
    return cv.wait_for(lock, limit, [&] { return std::find(ids.begin(), ids.end(), id) != ids.end(); });
  }
};

TEST(StorePostgres, TwoFrontEndsShareRunsStreamsAndCancels) {
  PostgresTestDatabase db;
  auto a = open_on(db), b = open_on(db);
  ASSERT_TRUE(a && b);
  StopLog stops;
  stops.attach(*a);
  RunRecord r = make_run("shared");
  r.labels = {{"campaign", "x"}};
  ASSERT_TRUE(a->insert_run(r, nullptr).ok());
  // Created on A, visible on B, and claimed on A (B finds nothing left to claim).
  ASSERT_EQ(b->get_run("shared")->labels.at("campaign"), "x");
  auto claimed = a->claim_next_run();
  ASSERT_TRUE(claimed);
  EXPECT_FALSE(b->claim_next_run());
  EXPECT_EQ(b->get_run("shared")->state, RunState::kRunning);
  // A writes; B's wait_for_change wakes on the NOTIFY of the commit, and B streams from seq 0 and resumes.
  auto w = a->begin_results("shared", {{"x", "m", "", 0}});
  ASSERT_TRUE(w);
  std::thread writer([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    const double v = 1.5;
    w->append_row(0.0, &v, 1);  // the first row is a chunk of its own (first_chunk_samples = 1)
  });
  const auto start = Clock::now();
  EXPECT_EQ(b->wait_for_change("shared", 0, start + std::chrono::seconds(10)), 1);
  EXPECT_LT(Clock::now() - start, std::chrono::seconds(5));
  writer.join();
  for (int i = 1; i <= 10; ++i) {
    const double v = i;
    w->append_row(0.1 * i, &v, 1);
  }
  w->flush(true);
  auto first = b->read_chunks("shared", 0, {}, 1 << 20);
  ASSERT_EQ(first.size(), 2u);
  EXPECT_EQ(first[0].v, std::vector<double>{1.5});
  auto resumed = b->read_chunks("shared", first[0].seq, {}, 1 << 20);
  ASSERT_EQ(resumed.size(), 1u);
  EXPECT_EQ(resumed[0].seq, 2);
  EXPECT_EQ(resumed[0].v.size(), 10u);
  // Cancelled through B: A's worker hears of it through its lease keeper (NOTIFY, then the heartbeat).
  RunRecord after;
  ASSERT_TRUE(b->request_cancel("shared", &after).ok());
  EXPECT_EQ(after.state, RunState::kCancelling);
  EXPECT_TRUE(stops.wait_for("shared", std::chrono::seconds(10)));
  ASSERT_TRUE(a->finish_run("shared", RunState::kCancelled, {1, "CANCELLED", "cancelled by request", {}}, "").ok());
  EXPECT_EQ(b->get_run("shared")->state, RunState::kCancelled);
}

TEST(StorePostgres, StartUpRequeuesOnlyRunsWhoseLeaseExpired) {
  PostgresTestDatabase db;
  auto a = open_on(db);
  ASSERT_TRUE(a);
  ASSERT_TRUE(a->insert_run(make_run("live"), nullptr).ok());
  ASSERT_TRUE(a->claim_next_run());
  // B starts while A is alive: A's run is not B's to requeue.
  auto b = open_on(db);
  EXPECT_TRUE(b->requeue_interrupted_runs().empty());
  EXPECT_EQ(b->get_run("live")->state, RunState::kRunning);
  // A closes (gives its leases up): now B's start-up requeues it.
  a->close();
  EXPECT_EQ(b->requeue_interrupted_runs(), std::vector<std::string>{"live"});
  EXPECT_EQ(b->get_run("live")->state, RunState::kQueued);
}

TEST(StorePostgres, DeadHolderIsRequeuedByLeaseExpiryAndRunsAgain) {
  PostgresTestDatabase db;
  {
    auto setup = open_on(db);
    ASSERT_TRUE(setup->insert_run(make_run("job"), nullptr).ok());
  }  // closed before the fork: no store threads in the parent when it forks
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    // The holder: claims, writes, and dies without closing anything (no destructor runs), as under SIGKILL.
    Status st;
    auto s = Store::open_url(db.url() + "&fsdyn_lease_ms=600", {}, &st);
    if (!s || !s->claim_next_run()) _exit(2);
    auto w = s->begin_results("job", {{"x", "", "", 0}});
    const double v = 7;
    w->append_row(0, &v, 1);
    w->flush(true);
    _exit(0);
  }
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << status;
  auto b = open_on(db, 600);
  ASSERT_EQ(b->get_run("job")->state, RunState::kRunning);  // the dead holder's lease has not expired yet
  // B's lease keeper requeues it once the lease (0.6 s) expired; nothing else did.
  const auto deadline = Clock::now() + std::chrono::seconds(20);
  while (b->get_run("job")->state == RunState::kRunning && Clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  auto run = b->get_run("job");
  ASSERT_EQ(run->state, RunState::kQueued);
  EXPECT_NE(run->note.find("lease"), std::string::npos) << run->note;
  EXPECT_EQ(b->read_chunks("job", 0, {}, 100).size(), 1u);  // kept until the next attempt starts
  auto again = b->claim_next_run();
  ASSERT_TRUE(again);
  EXPECT_EQ(again->attempt, 2);
  auto w = b->begin_results("job", {{"x", "", "", 0}});
  const double v = 8;
  w->append_row(0, &v, 1);
  w.reset();
  ASSERT_TRUE(b->finish_run("job", RunState::kSucceeded, {}, "").ok());
  auto chunks = b->read_chunks("job", 0, {}, 100);
  ASSERT_EQ(chunks.size(), 1u);
  EXPECT_EQ(chunks[0].seq, 2);  // seq numbers are never reused across attempts
  EXPECT_EQ(chunks[0].v, std::vector<double>{8});
}

TEST(StorePostgres, HolderThatLostItsLeaseCannotTouchTheNewAttempt) {
  PostgresTestDatabase db;
  auto a = open_on(db, 300), b = open_on(db, 300);
  StopLog stops;
  stops.attach(*a);
  ASSERT_TRUE(a->insert_run(make_run("r"), nullptr).ok());
  ASSERT_TRUE(a->claim_next_run());
  auto old_writer = a->begin_results("r", {{"x", "", "", 0}});
  // Another front-end requeued it (as after an expired lease) and B claimed attempt 2.
  db.exec("UPDATE runs SET state = 1, lease_owner = '', lease_expires = 0, writer_generation = 0 WHERE id = 'r'");
  auto b_claim = b->claim_next_run();
  ASSERT_TRUE(b_claim);
  EXPECT_EQ(b_claim->attempt, 2);
  auto new_writer = b->begin_results("r", {{"x", "", "", 0}});
  // A's writes are dropped, its finish is refused, and its worker is told to stop.
  const double v = 1;
  old_writer->append_row(0, &v, 1);
  old_writer->flush(true);
  EXPECT_EQ(b->get_run("r")->last_seq, 0);
  Status st = a->finish_run("r", RunState::kSucceeded, {}, "");
  EXPECT_EQ(st.code, Status::Code::kFailedPrecondition);
  EXPECT_NE(st.message.find("lost its lease"), std::string::npos) << st.message;
  EXPECT_TRUE(stops.wait_for("r", std::chrono::seconds(10)));
  EXPECT_EQ(b->get_run("r")->state, RunState::kRunning);
  ASSERT_TRUE(b->finish_run("r", RunState::kSucceeded, {}, "").ok());
}

TEST(StorePostgres, MigrationsAreNumberedAndANewerSchemaIsRefused) {
  PostgresTestDatabase db;
  { ASSERT_TRUE(open_on(db)); }
  EXPECT_EQ(db.query_int("SELECT max(version)::bigint FROM schema_migrations"), detail::pg_latest_schema_version());
  EXPECT_EQ(db.query_int("SELECT count(*) FROM schema_migrations"), detail::pg_latest_schema_version());
  { ASSERT_TRUE(open_on(db)); }  // reopening applies nothing twice
  EXPECT_EQ(db.query_int("SELECT count(*) FROM schema_migrations"), detail::pg_latest_schema_version());
  db.exec("INSERT INTO schema_migrations VALUES (99, 'from the future', 0)");
  Status st;
  EXPECT_FALSE(Store::open_url(db.url(), {}, &st));
  EXPECT_EQ(st.code, Status::Code::kFailedPrecondition);
  EXPECT_NE(st.message.find("schema version 99"), std::string::npos) << st.message;
}

TEST(StorePostgres, OpenUrlNamesBadParametersAndUnreachableServers) {
  Status st;
  EXPECT_FALSE(Store::open_url("postgresql://127.0.0.1:1/x?fsdyn_lease_ms=soon", {}, &st));
  EXPECT_EQ(st.code, Status::Code::kInvalidArgument);
  EXPECT_NE(st.message.find("fsdyn_lease_ms"), std::string::npos) << st.message;
  EXPECT_FALSE(Store::open_url("postgresql://127.0.0.1:1/x?fsdyn_colour=blue", {}, &st));
  EXPECT_NE(st.message.find("fsdyn_colour"), std::string::npos) << st.message;
  // Port 1 on loopback: nothing listens there.
  EXPECT_FALSE(Store::open_url("postgresql://127.0.0.1:1/x?connect_timeout=2", {}, &st));
  EXPECT_EQ(st.code, Status::Code::kUnavailable) << st.message;
}

}  // namespace
}  // namespace fsdyn::storage
