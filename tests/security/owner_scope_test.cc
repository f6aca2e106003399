// Per-user isolation in-process (docs/operations.md "Authentication"): RunService with require_caller, a real
// SQLite store and the rig solver. A user sees, streams, reads, waits on, cancels and deletes only their own
// runs, and another user's run answers exactly as a run that does not exist (same code, same message shape);
// an admin sees all; a call without a caller is refused. Also the per-user queue limit and the per-client
// stream limit, each refused as RESOURCE_EXHAUSTED naming the limit and its value.
#include <filesystem>

#include <gtest/gtest.h>

#include "server/caller.h"
#include "server/run_service.h"
#include "server/status_mapping.h"

namespace fsdyn::server {
namespace {

const Caller kAlice{"alice", false, "alice"};
const Caller kBob{"bob", false, "bob"};
const Caller kAdmin{"root", true, "root"};

class OwnerScopeTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::path(::testing::TempDir()) /
           ("fsdyn_scope_" + std::to_string(::getpid()) + "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
    storage::Status st;
    store_ = storage::Store::open((dir_ / "runs.db").string(), storage::StoreOptions{}, &st);
    ASSERT_TRUE(store_) << st.message;
    ExecutorOptions eo;
    eo.workers = 1;
    executor_ = std::make_unique<LocalExecutor>(*store_, eo);
  }
  void TearDown() override {
    service_.reset();
    executor_->shutdown();
    store_->close();
    std::filesystem::remove_all(dir_);
  }
  void make_service(ServerLimits limits, bool run_workers) {
    service_ = std::make_unique<RunService>(*store_, *executor_, limits, /*require_caller=*/true);
    if (run_workers) executor_->start();
  }
  std::string create_as(const Caller& who, const std::string& request_id = "") {
    CallerScope scope(who);
    fsdyn::v1::CreateRunRequest r;
    r.set_example("rig/seed_nominal");
    r.set_request_id(request_id);
    auto run = service_->create_run(r);
    EXPECT_TRUE(run.ok()) << (run.ok() ? "" : run.status().message);
    return run.ok() ? run.value().id() : "";
  }
  fsdyn::v1::Run wait_as(const Caller& who, const std::string& id) {
    CallerScope scope(who);
    fsdyn::v1::WaitRunRequest w;
    w.set_id(id);
    w.mutable_timeout()->set_seconds(60);
    auto r = service_->wait_run(w, std::chrono::steady_clock::time_point::max());
    EXPECT_TRUE(r.ok());
    return r.ok() ? r.value() : fsdyn::v1::Run{};
  }

  std::filesystem::path dir_;
  std::unique_ptr<storage::Store> store_;
  std::unique_ptr<LocalExecutor> executor_;
  std::unique_ptr<RunService> service_;
};

TEST_F(OwnerScopeTest, AnotherUsersRunLooksAbsentOnEveryMethod) {
  make_service(ServerLimits{}, true);
  const std::string id = create_as(kAlice);
  ASSERT_FALSE(id.empty());
  const fsdyn::v1::Run done = wait_as(kAlice, id);
  ASSERT_EQ(done.state(), fsdyn::v1::Run::SUCCEEDED);
  EXPECT_EQ(done.owner(), "alice");

  CallerScope bob(kBob);
  const std::string absent = "zzzzzzzzzzzzzzzz";
  auto expect_like_absent = [&](auto call, const char* what) {
    auto mine = call(id);
    auto none = call(absent);
    ASSERT_FALSE(mine.ok()) << what << ": bob reached alice's run";
    ASSERT_FALSE(none.ok());
    EXPECT_EQ(mine.status().code, Status::Code::kNotFound) << what;
    EXPECT_EQ(none.status().code, Status::Code::kNotFound) << what;
    // The same answer but for the id itself: nothing tells that the id is taken.
    std::string m = mine.status().message, n = none.status().message;
    m.replace(m.find(id), id.size(), "ID");
    n.replace(n.find(absent), absent.size(), "ID");
    EXPECT_EQ(m, n) << what;
  };
  expect_like_absent([&](const std::string& x) { fsdyn::v1::GetRunRequest r; r.set_id(x); return service_->get_run(r); }, "GetRun");
  expect_like_absent([&](const std::string& x) { fsdyn::v1::CancelRunRequest r; r.set_id(x); return service_->cancel_run(r); }, "CancelRun");
  expect_like_absent([&](const std::string& x) { fsdyn::v1::DeleteRunRequest r; r.set_id(x); return service_->delete_run(r); }, "DeleteRun");
  expect_like_absent([&](const std::string& x) {
    fsdyn::v1::WaitRunRequest r;
    r.set_id(x);
    return service_->wait_run(r, std::chrono::steady_clock::now() + std::chrono::seconds(1));
  }, "WaitRun");
  expect_like_absent([&](const std::string& x) { fsdyn::v1::ReadTimeHistoryRequest r; r.set_id(x); return service_->read_time_history(r); }, "ReadTimeHistory");
  int chunks = 0;
  fsdyn::v1::StreamRunResultsRequest sr;
  sr.set_id(id);
  auto err = service_->stream_results(sr, [&](const fsdyn::v1::ResultChunk&) { return ++chunks, true; }, [] { return false; });
  ASSERT_TRUE(err);
  EXPECT_EQ(err->code, Status::Code::kNotFound);
  EXPECT_EQ(chunks, 0);
  fsdyn::v1::ListRunsRequest all;
  EXPECT_EQ(service_->list_runs(all).value().total_size(), 0);
}

TEST_F(OwnerScopeTest, OwnerAndAdminSeeTheRunAndListsAreScoped) {
  make_service(ServerLimits{}, true);
  const std::string a = create_as(kAlice), b = create_as(kBob);
  wait_as(kAlice, a);
  wait_as(kBob, b);
  {
    CallerScope s(kAlice);
    auto page = service_->list_runs({}).value();
    ASSERT_EQ(page.total_size(), 1);
    EXPECT_EQ(page.runs(0).id(), a);
    fsdyn::v1::ReadTimeHistoryRequest h;
    h.set_id(a);
    auto hist = service_->read_time_history(h);
    ASSERT_TRUE(hist.ok());
    EXPECT_GT(hist.value().series_size(), 0);
    EXPECT_GT(hist.value().series(0).t_size(), 0);
  }
  {
    CallerScope s(kAdmin);
    EXPECT_EQ(service_->list_runs({}).value().total_size(), 2);
    fsdyn::v1::GetRunRequest g;
    g.set_id(b);
    auto run = service_->get_run(g);
    ASSERT_TRUE(run.ok());
    EXPECT_EQ(run.value().owner(), "bob");
    fsdyn::v1::DeleteRunRequest d;
    d.set_id(b);
    EXPECT_TRUE(service_->delete_run(d).ok());  // an admin manages every run
  }
}

TEST_F(OwnerScopeTest, NoCallerIsRefusedAndSeesNothing) {
  make_service(ServerLimits{}, false);
  const std::string id = create_as(kAlice);
  fsdyn::v1::CreateRunRequest r;
  r.set_example("rig/seed_nominal");
  auto created = service_->create_run(r);
  ASSERT_FALSE(created.ok());
  EXPECT_EQ(created.status().code, Status::Code::kUnauthenticated);
  fsdyn::v1::GetRunRequest g;
  g.set_id(id);
  EXPECT_EQ(service_->get_run(g).status().code, Status::Code::kNotFound);
  EXPECT_EQ(service_->list_runs({}).value().total_size(), 0);
}

TEST_F(OwnerScopeTest, RequestIdOfAnotherUserDoesNotHandBackTheirRun) {
  make_service(ServerLimits{}, false);
  const std::string id = create_as(kAlice, "req-1");
  CallerScope bob(kBob);
  fsdyn::v1::CreateRunRequest r;
  r.set_example("rig/seed_nominal");
  r.set_request_id("req-1");
  auto again = service_->create_run(r);
  ASSERT_FALSE(again.ok());
  EXPECT_EQ(again.status().code, Status::Code::kAlreadyExists);
  EXPECT_EQ(again.status().message.find(id), std::string::npos);
}

TEST_F(OwnerScopeTest, PerUserQueueLimitNamesItsValue) {
  ServerLimits limits;
  limits.max_queued_per_user = 2;
  make_service(limits, /*run_workers=*/false);  // nothing starts: every run stays QUEUED
  create_as(kAlice);
  create_as(kAlice);
  CallerScope alice(kAlice);
  fsdyn::v1::CreateRunRequest r;
  r.set_example("rig/seed_nominal");
  auto third = service_->create_run(r);
  ASSERT_FALSE(third.ok());
  EXPECT_EQ(third.status().code, Status::Code::kResourceExhausted);
  EXPECT_EQ(third.status().quota_subject, "max_queued_per_user");
  EXPECT_EQ(http_status_of(third.status()), 429);
  EXPECT_NE(third.status().message.find("max_queued_per_user = 2"), std::string::npos) << third.status().message;
  CallerScope bob(kBob);
  EXPECT_TRUE(service_->create_run(r).ok());  // bob's own queue is empty
}

TEST_F(OwnerScopeTest, StreamSlotsPerClientAreCountedAndGivenBack) {
  ServerLimits limits;
  limits.max_streams_per_client = 2;
  make_service(limits, false);
  CallerScope alice(kAlice);
  auto a = service_->acquire_stream_lease();
  auto b = service_->acquire_stream_lease();
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_EQ(service_->open_streams(), 2);
  auto c = service_->acquire_stream_lease();
  ASSERT_FALSE(c.ok());
  EXPECT_EQ(c.status().quota_subject, "max_streams_per_client");
  EXPECT_NE(c.status().message.find("max_streams_per_client = 2"), std::string::npos);
  {
    CallerScope bob(kBob);
    EXPECT_TRUE(service_->acquire_stream_lease().ok());  // another client; released at once
  }
  a.value().reset();
  EXPECT_EQ(service_->open_streams(), 1);
  EXPECT_TRUE(service_->acquire_stream_lease().ok());
}

}  // namespace
}  // namespace fsdyn::server
