// Several fsdynd front-ends on one PostgreSQL database (docs/storage.md "PostgreSQL"): real fsdynd processes
// started with --store postgresql://... (a schema of its own in the test cluster of the CTest fixture
// "postgres"). (1) A run created and running on front-end A is read, listed, streamed (and resumed by
// sequence number) and cancelled through front-end B; the stream and A's ReadTimeHistory agree exactly.
// (2) SIGKILL of A while it runs a run loses nothing: B requeues it when A's lease (2 s here) expires, runs
// it as attempt 2 and it completes with a clean history. References: the API contracts of
// proto/fsdyn/v1/runs.proto and the lease rules of docs/storage.md; times are generous bounds.
#include <gtest/gtest.h>

#include <cstdio>
#include <thread>

#include "tests/integration/harness.h"
#include "tests/storage/backend.h"

namespace fsdyn::integration {
namespace {

using RunMsg = fsdyn::v1::Run;
using Clock = std::chrono::steady_clock;

std::vector<std::string> store_flags(const storage::testing::PostgresTestDatabase& db) {
  return {"--store", db.url() + "&fsdyn_lease_ms=2000"};
}

RunMsg wait_for_samples(Harness& h, const std::string& id) {
  RunMsg r;
  for (int i = 0; i < 1500; ++i) {
    r = h.get(id);
    if ((r.state() == RunMsg::RUNNING && r.last_seq() > 0) || is_terminal(r.state())) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return r;
}

// Data chunks of a stream from after_seq, until `want` of them arrived (or the stream ends).
std::vector<fsdyn::v1::ResultChunk> stream(Harness& h, const std::string& id, int64_t after_seq, size_t want) {
  fsdyn::v1::StreamRunResultsRequest req;
  req.set_id(id);
  req.set_after_seq(after_seq);
  auto ctx = h.conn().context(std::chrono::milliseconds(60000));
  auto reader = h.conn().runs().StreamRunResults(ctx.get(), req);
  std::vector<fsdyn::v1::ResultChunk> out;
  fsdyn::v1::ResultChunk c;
  while (out.size() < want && reader->Read(&c)) {
    if (!c.channel().empty()) out.push_back(c);
  }
  ctx->TryCancel();
  reader->Finish();
  return out;
}

fsdyn::v1::TimeHistory history(Harness& h, const std::string& id) {
  fsdyn::v1::ReadTimeHistoryRequest req;
  req.set_id(id);
  fsdyn::v1::TimeHistory out;
  auto ctx = h.conn().context(std::chrono::milliseconds(30000));
  const grpc::Status s = h.conn().runs().ReadTimeHistory(ctx.get(), req, &out);
  EXPECT_TRUE(s.ok()) << s.error_message();
  return out;
}

TEST(PostgresFrontEnds, RunOnOneIsServedStreamedAndCancelledThroughAnother) {
  storage::testing::PostgresTestDatabase db;
  Harness a(store_flags(db), 1);
  ASSERT_TRUE(a.start());
  FSDYN_REQUIRE_KIND(a, "rig", ex);
  fsdyn::v1::CreateRunRequest req;
  // long_spec scales by a nominal run whose wall time is mostly fixed costs, so a rig run asked for N s lasts
  // about N / 15 s here: this one about 40 s, far longer than the test needs it to run.
  *req.mutable_spec() = a.long_spec(ex, 600);
  const RunMsg created = a.create(req);
  ASSERT_EQ(wait_for_samples(a, created.id()).state(), RunMsg::RUNNING);
  // B starts while A runs the run: B must not requeue it (A's lease is live) and serves it as A does.
  Harness b(store_flags(db), 1);
  ASSERT_TRUE(b.start());
  const RunMsg seen = b.get(created.id());
  EXPECT_EQ(seen.state(), RunMsg::RUNNING);
  EXPECT_EQ(seen.attempt(), 1);
  fsdyn::v1::ListRunsRequest list;
  fsdyn::v1::ListRunsResponse listed;
  auto lctx = b.conn().context();
  ASSERT_TRUE(b.conn().runs().ListRuns(lctx.get(), list, &listed).ok());
  ASSERT_EQ(listed.runs_size(), 2);  // the nominal run long_spec measured, and this one
  // Streamed through B from the start, then resumed after the last seq seen.
  const auto first = stream(b, created.id(), 0, 3);
  ASSERT_EQ(first.size(), 3u);
  for (size_t i = 1; i < first.size(); ++i) EXPECT_GT(first[i].seq(), first[i - 1].seq());
  const auto resumed = stream(b, created.id(), first.back().seq(), 1);
  ASSERT_EQ(resumed.size(), 1u);
  EXPECT_GT(resumed[0].seq(), first.back().seq());
  // Cancelled through B: A's worker stops (the cancel reaches it through the database) long before the run
  // would have ended by itself.
  const auto cancel_time = Clock::now();
  fsdyn::v1::CancelRunRequest cancel;
  cancel.set_id(created.id());
  RunMsg after;
  auto cctx = b.conn().context();
  ASSERT_TRUE(b.conn().runs().CancelRun(cctx.get(), cancel, &after).ok());
  const RunMsg done = b.wait_terminal(created.id(), 60);
  EXPECT_EQ(done.state(), RunMsg::CANCELLED) << "front-end A's log: " << a.server().log_tail();
  const double cancel_s = std::chrono::duration<double>(Clock::now() - cancel_time).count();
  EXPECT_LT(cancel_s, 15.0);
  std::printf("[ figure  ] CancelRun on B -> CANCELLED (run held by A): %.2f s\n", cancel_s);
  EXPECT_EQ(a.get(created.id()).state(), RunMsg::CANCELLED);
  // What it recorded is the same through both front-ends, and the stream's first chunk is in it.
  const auto ha = history(a, created.id()), hb = history(b, created.id());
  ASSERT_GT(ha.series_size(), 0);
  ASSERT_EQ(ha.series_size(), hb.series_size());
  for (int s = 0; s < ha.series_size(); ++s) {
    EXPECT_EQ(ha.series(s).t_size(), hb.series(s).t_size());
    EXPECT_TRUE(std::equal(ha.series(s).values().begin(), ha.series(s).values().end(), hb.series(s).values().begin()));
    if (ha.series(s).channel() == first[0].channel() && ha.series(s).t_size() > 0) {
      EXPECT_EQ(ha.series(s).t(0), first[0].t(0));
      EXPECT_EQ(ha.series(s).values(0), first[0].values(0));
    }
  }
}

TEST(PostgresFrontEnds, SigkillOfAFrontEndLosesNothing) {
  storage::testing::PostgresTestDatabase db;
  Harness a(store_flags(db), 1);
  ASSERT_TRUE(a.start());
  FSDYN_REQUIRE_KIND(a, "rig", ex);
  fsdyn::v1::CreateRunRequest req;
  *req.mutable_spec() = a.long_spec(ex, 120);  // about 8 s (see the test above)
  const RunMsg created = a.create(req);
  ASSERT_EQ(wait_for_samples(a, created.id()).state(), RunMsg::RUNNING);
  Harness b(store_flags(db), 1);
  ASSERT_TRUE(b.start());
  ASSERT_EQ(b.get(created.id()).state(), RunMsg::RUNNING) << "the run ended before A could be killed";
  a.server().kill_hard();
  // B requeues it once A's lease expires, claims it as attempt 2 and runs it to the end.
  const RunMsg done = b.wait_terminal(created.id(), 180);
  EXPECT_EQ(done.state(), RunMsg::SUCCEEDED) << done.error().message();
  EXPECT_EQ(done.attempt(), 2) << "the killed front-end's run is requeued by lease expiry (attempt grows)";
  const auto hist = history(b, created.id());
  ASSERT_GT(hist.series_size(), 0);
  for (const auto& s : hist.series()) {
    ASSERT_EQ(s.t_size(), s.values_size());
    ASSERT_GT(s.t_size(), 1);
    for (int i = 1; i < s.t_size(); ++i) ASSERT_LT(s.t(i - 1), s.t(i)) << s.channel() << " sample " << i;
    for (const auto& c : done.channels()) {
      if (c.name() == s.channel()) {
        EXPECT_EQ(c.samples(), s.t_size()) << s.channel();
      }
    }
  }
}

}  // namespace
}  // namespace fsdyn::integration
