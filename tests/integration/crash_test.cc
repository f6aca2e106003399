// Durability (issue 2, Tests): SIGKILL fsdynd in the middle of a run, restart it on the same database, and
// check that (1) SQLite's `PRAGMA integrity_check` answers "ok" (https://sqlite.org/pragma.html#pragma_integrity_check),
// (2) the samples committed before the kill are readable, and (3) the run is requeued (attempt 2) and
// completes with a clean history (strictly increasing times, one sample per stored row). Also: SIGTERM
// drains and exits 0, and the unfinished run is requeued and completes after the restart.
#include <gtest/gtest.h>
#include <sqlite3.h>

#include <thread>

#include "tests/integration/harness.h"
#include "tests/integration/integrity_check.h"

namespace fsdyn::integration {
namespace {

using RunMsg = fsdyn::v1::Run;

fsdyn::v1::TimeHistory history(Harness& h, const std::string& id, grpc::Status* status = nullptr) {
  fsdyn::v1::ReadTimeHistoryRequest req;
  req.set_id(id);
  fsdyn::v1::TimeHistory out;
  auto ctx = h.conn().context(std::chrono::milliseconds(30000));
  const grpc::Status s = h.conn().runs().ReadTimeHistory(ctx.get(), req, &out);
  if (status) *status = s;
  return out;
}

// Waits until the run has stored some samples (last_seq > 0) while still running.
RunMsg wait_for_samples(Harness& h, const std::string& id) {
  RunMsg r;
  for (int i = 0; i < 600; ++i) {
    r = h.get(id);
    if ((r.state() == RunMsg::RUNNING && r.last_seq() > 0) || is_terminal(r.state())) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return r;
}

void expect_clean_history(const fsdyn::v1::TimeHistory& hist, const RunMsg& run) {
  ASSERT_GT(hist.series_size(), 0);
  for (const auto& s : hist.series()) {
    ASSERT_EQ(s.t_size(), s.values_size());
    for (int i = 1; i < s.t_size(); ++i) ASSERT_LT(s.t(i - 1), s.t(i)) << s.channel() << " sample " << i;
    for (const auto& c : run.channels()) {
      if (c.name() == s.channel()) { EXPECT_EQ(c.samples(), s.t_size()) << s.channel(); }
    }
  }
}

TEST(CrashTest, SigkillMidRunThenRestartRequeuesAndCompletes) {
  Harness h({}, 1);
  ASSERT_TRUE(h.start());
  FSDYN_REQUIRE_KIND(h, "rig", ex);
  fsdyn::v1::CreateRunRequest req;
  *req.mutable_spec() = h.long_spec(ex, 8);
  const RunMsg created = h.create(req);
  const RunMsg mid = wait_for_samples(h, created.id());
  ASSERT_EQ(mid.state(), RunMsg::RUNNING) << "the run ended before it could be killed";
  const fsdyn::v1::TimeHistory before = history(h, created.id());
  size_t committed = 0;
  for (const auto& s : before.series()) committed += s.t_size();
  ASSERT_GT(committed, 0u);

  h.server().kill_hard();
  EXPECT_EQ(integrity_check(h.db_path()), "ok");

  ASSERT_TRUE(h.start());
  EXPECT_EQ(integrity_check(h.db_path()), "ok");  // also with the live server holding it
  const RunMsg after = h.get(created.id());
  EXPECT_TRUE(after.state() == RunMsg::QUEUED || after.state() == RunMsg::RUNNING || after.state() == RunMsg::SUCCEEDED)
      << RunMsg::State_Name(after.state());
  grpc::Status s;
  history(h, created.id(), &s);
  EXPECT_TRUE(s.ok()) << "committed samples unreadable after the restart: " << s.error_message();

  const RunMsg done = h.wait_terminal(created.id(), 180);
  EXPECT_EQ(done.state(), RunMsg::SUCCEEDED);
  EXPECT_EQ(done.attempt(), 2) << "a run found RUNNING at start-up is requeued (attempt grows)";
  const fsdyn::v1::TimeHistory final_hist = history(h, created.id());
  expect_clean_history(final_hist, done);
  size_t final_samples = 0;
  for (const auto& fs : final_hist.series()) final_samples += fs.t_size();
  EXPECT_GE(final_samples, committed);
  EXPECT_EQ(integrity_check(h.db_path()), "ok");
}

TEST(CrashTest, SigtermDrainsAndRequeues) {
  Harness h({}, 1);
  ASSERT_TRUE(h.start());
  FSDYN_REQUIRE_KIND(h, "rig", ex);
  fsdyn::v1::CreateRunRequest req;
  *req.mutable_spec() = h.long_spec(ex, 8);
  const RunMsg created = h.create(req);
  ASSERT_EQ(wait_for_samples(h, created.id()).state(), RunMsg::RUNNING);
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_EQ(h.server().stop(), 0) << "SIGTERM must drain and exit 0";
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 10.0);
  EXPECT_EQ(integrity_check(h.db_path()), "ok");
  ASSERT_TRUE(h.start());
  const RunMsg done = h.wait_terminal(created.id(), 180);
  EXPECT_EQ(done.state(), RunMsg::SUCCEEDED);
  EXPECT_GE(done.attempt(), 2);
  expect_clean_history(history(h, created.id()), done);
}

}  // namespace
}  // namespace fsdyn::integration
