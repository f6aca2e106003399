// Faults through a real fsdynd (issue 8 "Tests: Faults"; docs/operations.md
// "Crashes" and "Full disk"):
//  - SIGKILL during heavy ingestion (two workers writing 1 kHz histories): on
//  restart SQLite's
//    PRAGMA integrity_check answers "ok"
//    (https://sqlite.org/pragma.html#pragma_integrity_check), every run that
//    had SUCCEEDED before the kill has every sample it had then, and no run is
//    left stuck: the interrupted ones are requeued and complete.
//  - a size-capped database (--db-max-bytes): the run that fills it ends FAILED
//  with reason DISK_FULL, the
//    server keeps serving (health, reads, lists), and after the failed run is
//    deleted new runs succeed.
//  - a solver whose state blows up (a spinning beam driven above its first
//  chordwise frequency, as
//    tests/flex/rig_test.cc does in-process) ends its run FAILED with reason
//    SOLVER_DIVERGED, the step and the time, keeping the history it computed; a
//    run beside it on the other worker succeeds.
//  - clients that disconnect mid-stream (gRPC cancel, HTTP close) leave no
//  stream open on the server
//    (/metrics fsdyn_streams_open returns to 0) and the server keeps serving.
#include <gtest/gtest.h>
#include <httplib.h>
#include <sqlite3.h>

#include <map>
#include <thread>

#include "tests/integration/harness.h"
#include "tests/integration/integrity_check.h"
#include "tests/security/run_error.h"
#include "tests/security/secure_server.h"

namespace fsdyn::security {
namespace {

using fsdyn::integration::Harness;
using fsdyn::integration::integrity_check;
using fsdyn::integration::is_terminal;
using RunMsg = fsdyn::v1::Run;

// The ErrorInfo metadata entry `key` of a finished run ("" if absent).
std::string error_metadata(const RunMsg& run, const std::string& key) {
  for (const auto& any : run.error().details()) {
    google::rpc::ErrorInfo info;
    if (any.UnpackTo(&info) && info.metadata().count(key)) return info.metadata().at(key);
  }
  return "";
}

// Samples per channel of a run as ReadTimeHistory returns them.
std::map<std::string, int64_t> sample_counts(Harness& h, const std::string& id) {
  fsdyn::v1::ReadTimeHistoryRequest req;
  req.set_id(id);
  fsdyn::v1::TimeHistory out;
  auto ctx = h.conn().context(std::chrono::milliseconds(30000));
  const grpc::Status s = h.conn().runs().ReadTimeHistory(ctx.get(), req, &out);
  EXPECT_TRUE(s.ok()) << s.error_message();
  std::map<std::string, int64_t> counts;
  for (const auto& series : out.series()) counts[series.channel()] = series.t_size();
  return counts;
}

// The example at `rate` samples per second, running for about `wall_seconds`.
fsdyn::v1::RunSpec heavy(Harness& h, const fsdyn::v1::Example& ex, double wall_seconds, double rate) {
  fsdyn::v1::RunSpec spec = h.long_spec(ex, wall_seconds);
  spec.mutable_rig()->set_sample_rate(rate);
  return spec;
}

std::string create(Harness& h, const fsdyn::v1::RunSpec& spec) {
  fsdyn::v1::CreateRunRequest r;
  *r.mutable_spec() = spec;
  return h.create(r).id();
}

int64_t metric(Harness& h, const std::string& name) {
  const auto all = read_metrics(h.server().http_port());
  const auto it = all.find(name);
  return it == all.end() ? -1 : it->second;
}

TEST(FaultTest, SigkillDuringHeavyIngestionLosesNoCommittedSampleAndLeavesNoRunStuck) {
  Harness h({"--token", kAdminToken}, 2);
  ASSERT_TRUE(h.start());
  FSDYN_REQUIRE_KIND(h, "rig", ex);
  // Three short runs finish (their samples are committed), then two long ones
  // are killed mid-write.
  std::vector<std::string> ids;
  std::map<std::string, std::map<std::string, int64_t>> committed;
  const fsdyn::v1::RunSpec short_spec = heavy(h, ex, 0.3, 1000), long_spec = heavy(h, ex, 3.0, 1000);
  for (int i = 0; i < 3; ++i) ids.push_back(create(h, short_spec));
  for (const auto& id : ids) ASSERT_EQ(h.wait_terminal(id, 60).state(), RunMsg::SUCCEEDED);
  for (const auto& id : ids) committed[id] = sample_counts(h, id);
  const std::string l1 = create(h, long_spec), l2 = create(h, long_spec);
  ids.push_back(l1);
  ids.push_back(l2);
  for (int i = 0; i < 1000; ++i) {
    const RunMsg a = h.get(l1), b = h.get(l2);
    if (a.state() == RunMsg::RUNNING && a.last_seq() > 0 && b.state() == RunMsg::RUNNING && b.last_seq() > 0) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  ASSERT_EQ(h.get(l1).state(), RunMsg::RUNNING) << "the long runs must be mid-write at the kill";
  ASSERT_EQ(h.get(l2).state(), RunMsg::RUNNING);
  h.server().kill_hard();

  EXPECT_EQ(integrity_check(h.db_path()), "ok");
  ASSERT_TRUE(h.start());
  for (const auto& [id, counts] : committed) {
    const auto after = sample_counts(h, id);
    EXPECT_EQ(after, counts) << "run " << id << " lost samples it had committed";
    for (const auto& [channel, n] : counts) EXPECT_GT(n, 0) << channel;
  }
  int requeued = 0;
  for (const auto& id : ids) {
    const RunMsg r = h.wait_terminal(id, 120);
    EXPECT_EQ(r.state(), RunMsg::SUCCEEDED) << id << ": " << r.error().message();
    requeued += r.attempt() > 1;
  }
  EXPECT_EQ(requeued,
            2);  // the two runs killed mid-write ran again, the finished ones did not
  EXPECT_EQ(integrity_check(h.db_path()), "ok");
}

// One aluminium-like beam clamped to the hub, spun up to 8 rad/s with the
// collar: the angular acceleration seeds its chordwise mode, which then grows
// without bound (seed R4), so the solver must report divergence.
fsdyn::v1::RunSpec diverging_flex_spec() {
  fsdyn::v1::RunSpec spec;
  spec.set_title("diverging beam");
  auto* f = spec.mutable_flex();
  auto* beam = f->add_beams();
  beam->set_name("beam");
  beam->mutable_axis()->set_x(1);
  beam->mutable_y_axis()->set_y(1);
  beam->set_length(10);
  beam->set_elements(4);
  auto* section = beam->mutable_section();
  section->set_youngs_modulus(7e10);
  section->set_density(3000);
  section->set_area(4e-4);
  section->set_iyy(2e-7);
  section->set_izz(2e-7);
  auto* joint = f->add_joints();
  joint->set_type(fsdyn::v1::FlexJoint::CLAMP);
  joint->set_child("beam");
  joint->add_parents("hub");
  f->set_no_gravity(true);
  f->set_collar(true);
  f->mutable_spin()->set_kind(fsdyn::v1::FlexSpinProfile::COSINE_RAMP);
  f->mutable_spin()->set_rate(8.0);
  f->mutable_spin()->set_ramp_time(1.0);
  f->mutable_integrator()->set_dt(0.01);
  f->set_end_time(200);
  return spec;
}

TEST(FaultTest, ADivergingSolverFailsOnlyItsOwnRunAndKeepsItsHistory) {
  Harness h({"--token", kAdminToken}, 2);
  ASSERT_TRUE(h.start());
  FSDYN_REQUIRE_KIND(h, "flex", flex_example);  // the flex kind is built (its example is not used)
  (void)flex_example;
  FSDYN_REQUIRE_KIND(h, "rig", rig_example);
  const std::string diverging = create(h, diverging_flex_spec());
  fsdyn::v1::CreateRunRequest nominal;
  nominal.set_example(rig_example.name());
  const std::string beside = h.create(nominal).id();

  const RunMsg failed = h.wait_terminal(diverging, 120);
  ASSERT_EQ(failed.state(), RunMsg::FAILED) << failed.error().message();
  EXPECT_EQ(error_reason(failed), "SOLVER_DIVERGED");
  const std::string step = error_metadata(failed, "step"), time = error_metadata(failed, "time");
  ASSERT_FALSE(step.empty());
  ASSERT_FALSE(time.empty());
  EXPECT_GT(std::stoll(step), 0);
  EXPECT_NEAR(std::stod(time), std::stoll(step) * 0.01,
              1e-6);                  // time = step x dt
  EXPECT_LT(std::stod(time), 200.0);  // it ended before end_time
  // What was computed up to the blow-up is stored and readable: the tip
  // velocity left the physical range.
  fsdyn::v1::ReadTimeHistoryRequest req;
  req.set_id(diverging);
  req.add_channels("beam.tip_v");
  fsdyn::v1::TimeHistory history;
  auto ctx = h.conn().context(std::chrono::milliseconds(30000));
  ASSERT_TRUE(h.conn().runs().ReadTimeHistory(ctx.get(), req, &history).ok());
  ASSERT_EQ(history.series_size(), 1);
  const auto& tip = history.series(0);
  ASSERT_GT(tip.t_size(), 10);
  EXPECT_LE(tip.t(tip.t_size() - 1), std::stod(time) + 1e-9);
  EXPECT_GT(std::abs(tip.values(tip.values_size() - 1)), 100.0);

  const RunMsg ok = h.wait_terminal(beside, 120);
  EXPECT_EQ(ok.state(), RunMsg::SUCCEEDED) << ok.error().message();
  EXPECT_EQ(integrity_check(h.db_path()), "ok");
}

TEST(FaultTest, FullDatabaseFailsTheRunCleanlyAndTheServerKeepsServing) {
  Harness h({"--token", kAdminToken, "--db-max-bytes", "2000000"}, 1);
  ASSERT_TRUE(h.start());
  FSDYN_REQUIRE_KIND(h, "rig", ex);
  // ~ 40 channels x 16 bytes x 1 kHz: the 2 MB cap fills within a second or two
  // of simulated writing.
  const std::string big = create(h, heavy(h, ex, 4.0, 1000));
  const RunMsg failed = h.wait_terminal(big, 120);
  ASSERT_EQ(failed.state(), RunMsg::FAILED);
  EXPECT_EQ(error_reason(failed), "DISK_FULL");
  EXPECT_NE(failed.error().message().find("full"), std::string::npos) << failed.error().message();
  EXPECT_GT(failed.last_seq(), 0);  // what fitted was kept

  // Still serving: health, reads of the failed run, lists.
  httplib::Client http("127.0.0.1", h.server().http_port());
  EXPECT_EQ(http.Get("/healthz")->status, 200);
  EXPECT_FALSE(sample_counts(h, big).empty());
  fsdyn::v1::ListRunsResponse list;
  auto lctx = h.conn().context();
  EXPECT_TRUE(h.conn().runs().ListRuns(lctx.get(), {}, &list).ok());
  // Deleting the failed run frees its pages: a nominal run then fits and
  // succeeds.
  fsdyn::v1::DeleteRunRequest d;
  d.set_id(big);
  fsdyn::v1::DeleteRunResponse dr;
  auto dctx = h.conn().context();
  ASSERT_TRUE(h.conn().runs().DeleteRun(dctx.get(), d, &dr).ok());
  fsdyn::v1::CreateRunRequest nominal;
  nominal.set_example(ex.name());
  const RunMsg ok = h.wait_terminal(h.create(nominal).id(), 60);
  EXPECT_EQ(ok.state(), RunMsg::SUCCEEDED) << ok.error().message();
  EXPECT_EQ(integrity_check(h.db_path()), "ok");
}

TEST(FaultTest, ClientsThatDisconnectMidStreamLeakNoStream) {
  Harness h({"--token", kAdminToken}, 1);
  ASSERT_TRUE(h.start());
  FSDYN_REQUIRE_KIND(h, "rig", ex);
  const std::string id = create(h, h.long_spec(ex, 60.0));
  h.wait_state(id, RunMsg::RUNNING, 20);
  ASSERT_EQ(metric(h, "fsdyn_streams_open"), 0);
  fsdyn::v1::StreamRunResultsRequest sr;
  sr.set_id(id);
  std::vector<std::unique_ptr<grpc::ClientContext>> ctxs;
  std::vector<std::unique_ptr<grpc::ClientReader<fsdyn::v1::ResultChunk>>> readers;
  for (int i = 0; i < 20; ++i) {
    ctxs.push_back(h.conn().context(std::chrono::milliseconds(-1)));
    readers.push_back(h.conn().runs().StreamRunResults(ctxs.back().get(), sr));
    fsdyn::v1::ResultChunk c;
    ASSERT_TRUE(readers.back()->Read(&c));
  }
  std::vector<std::thread> http_clients;
  std::atomic<int> http_started{0};
  for (int i = 0; i < 10; ++i) {
    http_clients.emplace_back([&] {
      httplib::Client http("127.0.0.1", h.server().http_port());
      http.Get("/v1/runs/" + id + "/results:stream", {{"Authorization", std::string("Bearer ") + kAdminToken}},
               [&](const char*, size_t) {
                 ++http_started;
                 return false;
               });  // hang up after the first bytes
    });
  }
  for (auto& t : http_clients) t.join();
  EXPECT_EQ(http_started.load(), 10);
  EXPECT_GE(metric(h, "fsdyn_streams_open"),
            20);  // the gRPC ones are still open
  for (auto& c : ctxs) c->TryCancel();
  readers.clear();
  ctxs.clear();
  int64_t open = -1;
  for (int i = 0; i < 100 && open != 0; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    open = metric(h, "fsdyn_streams_open");
  }
  EXPECT_EQ(open, 0) << "streams left open on the server after their clients went away";
  EXPECT_EQ(h.get(id).state(), RunMsg::RUNNING);  // the run itself is untouched
  fsdyn::v1::CancelRunRequest c;
  c.set_id(id);
  RunMsg run;
  auto cctx = h.conn().context();
  EXPECT_TRUE(h.conn().runs().CancelRun(cctx.get(), c, &run).ok());
  EXPECT_EQ(h.wait_terminal(id, 30).state(), RunMsg::CANCELLED);
}

}  // namespace
}  // namespace fsdyn::security
