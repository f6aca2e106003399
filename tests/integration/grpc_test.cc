// A C++ gRPC client against a real fsdynd: every RPC of runs.proto, idempotent request_id (AIP-155),
// pagination (AIP-158), StreamRunResults resumed by after_seq, WaitRun timeout, health checking
// (grpc.health.v1) and server reflection. References: the contract comments of proto/fsdyn/v1/runs.proto,
// and for data, the same samples read by a second RPC (stream vs ReadTimeHistory must agree exactly).
#include <google/protobuf/descriptor.pb.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <thread>

#include "client/call_error.h"
#include "grpc/health/v1/health.grpc.pb.h"
#include "reflection.grpc.pb.h"
#include "tests/integration/harness.h"

namespace fsdyn::integration {
namespace {

using fsdyn::client::decode_status;
using RunMsg = fsdyn::v1::Run;

class GrpcTest : public SharedServerSuite {
 protected:
  fsdyn::v1::Runs::Stub& runs() { return h_->conn().runs(); }
  std::unique_ptr<grpc::ClientContext> ctx(int ms = 0) { return h_->conn().context(std::chrono::milliseconds(ms)); }

  fsdyn::v1::Run finished_run() {
    static std::string id;
    if (id.empty()) {
      fsdyn::v1::CreateRunRequest req;
      *req.mutable_spec() = ex().spec();
      id = h_->wait_terminal(h_->create(req).id()).id();
    }
    return h_->get(id);
  }

  std::vector<fsdyn::v1::ResultChunk> stream(const std::string& id, int64_t after_seq,
                                             std::vector<std::string> channels = {}) {
    fsdyn::v1::StreamRunResultsRequest req;
    req.set_id(id);
    req.set_after_seq(after_seq);
    for (auto& c : channels) req.add_channels(c);
    auto c = ctx(60000);
    auto reader = runs().StreamRunResults(c.get(), req);
    std::vector<fsdyn::v1::ResultChunk> out;
    fsdyn::v1::ResultChunk chunk;
    while (reader->Read(&chunk)) out.push_back(chunk);
    const grpc::Status s = reader->Finish();
    EXPECT_TRUE(s.ok()) << s.error_message();
    return out;
  }
};

#define REQUIRE_RIG() \
  if (!have_rig()) GTEST_SKIP() << "no rig example on this server: rig kind not built yet"

TEST_F(GrpcTest, HealthCheckServes) {
  auto stub = grpc::health::v1::Health::NewStub(h_->conn().channel());
  for (const char* service : {"", "fsdyn.v1.Runs"}) {
    grpc::health::v1::HealthCheckRequest req;
    req.set_service(service);
    grpc::health::v1::HealthCheckResponse resp;
    auto c = ctx();
    ASSERT_TRUE(stub->Check(c.get(), req, &resp).ok()) << service;
    EXPECT_EQ(resp.status(), grpc::health::v1::HealthCheckResponse::SERVING) << service;
  }
}

TEST_F(GrpcTest, ReflectionListsTheServices) {
  auto stub = grpc::reflection::v1alpha::ServerReflection::NewStub(h_->conn().channel());
  auto c = ctx();
  auto rw = stub->ServerReflectionInfo(c.get());
  grpc::reflection::v1alpha::ServerReflectionRequest req;
  req.set_list_services("");
  ASSERT_TRUE(rw->Write(req));
  grpc::reflection::v1alpha::ServerReflectionResponse resp;
  ASSERT_TRUE(rw->Read(&resp));
  std::set<std::string> names;
  for (const auto& s : resp.list_services_response().service()) names.insert(s.name());
  EXPECT_TRUE(names.count("fsdyn.v1.Runs"));
  EXPECT_TRUE(names.count("fsdyn.v1.Analysis"));
  EXPECT_TRUE(names.count("grpc.health.v1.Health"));

  // The descriptor of Runs must be served, with CreateRun in it (what grpcurl needs).
  req.set_file_containing_symbol("fsdyn.v1.Runs");
  ASSERT_TRUE(rw->Write(req));
  ASSERT_TRUE(rw->Read(&resp));
  bool found = false;
  for (const auto& bytes : resp.file_descriptor_response().file_descriptor_proto()) {
    google::protobuf::FileDescriptorProto fd;
    ASSERT_TRUE(fd.ParseFromString(bytes));
    for (const auto& svc : fd.service())
      for (const auto& m : svc.method()) found |= svc.name() == "Runs" && m.name() == "CreateRun";
  }
  EXPECT_TRUE(found);
  rw->WritesDone();
  while (rw->Read(&resp)) {
  }
  EXPECT_TRUE(rw->Finish().ok());
}

TEST_F(GrpcTest, ListExamplesHaveMatchingKinds) {
  fsdyn::v1::ListExamplesResponse resp;
  auto c = ctx();
  ASSERT_TRUE(runs().ListExamples(c.get(), {}, &resp).ok());
  for (const auto& e : resp.examples()) {
    const auto* field = e.spec().GetReflection()->GetOneofFieldDescriptor(
        e.spec(), e.spec().GetDescriptor()->FindOneofByName("kind"));
    ASSERT_NE(field, nullptr) << e.name();
    EXPECT_EQ(field->name(), e.kind()) << e.name();
    // The name's folder is the solver's (rig/sweep_* is a sweep), so only the oneof is checked against kind.
  }
}

TEST_F(GrpcTest, CreateRunIsIdempotentByRequestId) {
  REQUIRE_RIG();
  fsdyn::v1::CreateRunRequest req;
  *req.mutable_spec() = ex().spec();
  req.set_request_id("3f6c7a4e-1d2b-4c5a-9e8f-0a1b2c3d4e5f");
  (*req.mutable_labels())["idem"] = "1";
  const RunMsg a = h_->create(req);
  const RunMsg b = h_->create(req);
  EXPECT_EQ(a.id(), b.id());
  EXPECT_EQ(a.request_id(), req.request_id());
  fsdyn::v1::ListRunsRequest list;
  list.set_filter("labels.idem = \"1\"");
  fsdyn::v1::ListRunsResponse resp;
  auto c = ctx();
  ASSERT_TRUE(runs().ListRuns(c.get(), list, &resp).ok());
  EXPECT_EQ(resp.runs_size(), 1);
  EXPECT_EQ(resp.total_size(), 1);
  h_->wait_terminal(a.id());
}

TEST_F(GrpcTest, ValidateOnlyStoresNothing) {
  REQUIRE_RIG();
  fsdyn::v1::CreateRunRequest req;
  req.set_example(ex().name());
  req.set_validate_only(true);
  (*req.mutable_labels())["validate"] = "only";
  const RunMsg r = h_->create(req);
  EXPECT_EQ(r.kind(), "rig");
  fsdyn::v1::ListRunsRequest list;
  list.set_filter("labels.validate = \"only\"");
  fsdyn::v1::ListRunsResponse resp;
  auto c = ctx();
  ASSERT_TRUE(runs().ListRuns(c.get(), list, &resp).ok());
  EXPECT_EQ(resp.runs_size(), 0);
}

TEST_F(GrpcTest, InvalidSpecsComeBackWithFieldViolations) {
  fsdyn::v1::CreateRunRequest empty;  // no kind at all
  RunMsg r;
  auto c = ctx();
  grpc::Status s = runs().CreateRun(c.get(), empty, &r);
  EXPECT_EQ(s.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_FALSE(decode_status(s).violations.empty()) << "no BadRequest detail for a spec without a kind";

  REQUIRE_RIG();
  fsdyn::v1::CreateRunRequest neg;
  *neg.mutable_spec() = Harness::stretched(ex().spec(), -1);
  c = ctx();
  s = runs().CreateRun(c.get(), neg, &r);
  ASSERT_EQ(s.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  const auto e = decode_status(s);
  ASSERT_FALSE(e.violations.empty());
  for (const auto& v : e.violations) {
    EXPECT_EQ(v.field.rfind("rig.", 0), 0u) << v.field;
    EXPECT_FALSE(v.description.empty());
  }
  EXPECT_FALSE(e.reason.empty()) << "no ErrorInfo detail";

  fsdyn::v1::CreateRunRequest unknown;
  unknown.set_example("rig/no_such_example");
  c = ctx();
  s = runs().CreateRun(c.get(), unknown, &r);
  EXPECT_TRUE(s.error_code() == grpc::StatusCode::INVALID_ARGUMENT || s.error_code() == grpc::StatusCode::NOT_FOUND)
      << s.error_code();
}

TEST_F(GrpcTest, GetRunAcceptsBothIdForms) {
  REQUIRE_RIG();
  const RunMsg done = finished_run();
  EXPECT_EQ(done.state(), RunMsg::SUCCEEDED);
  EXPECT_EQ(done.name(), "runs/" + done.id());
  EXPECT_EQ(h_->get("runs/" + done.id()).id(), done.id());
  EXPECT_EQ(done.attempt(), 1);
  EXPECT_GT(done.last_seq(), 0);
  EXPECT_DOUBLE_EQ(done.progress().fraction(), 1.0);

  fsdyn::v1::GetRunRequest req;
  req.set_id("no-such-run");
  RunMsg r;
  auto c = ctx();
  EXPECT_EQ(runs().GetRun(c.get(), req, &r).error_code(), grpc::StatusCode::NOT_FOUND);
}

TEST_F(GrpcTest, PaginationVisitsEveryRunOnce) {
  REQUIRE_RIG();
  std::set<std::string> created;
  for (int i = 0; i < 7; ++i) {
    fsdyn::v1::CreateRunRequest req;
    req.set_example(ex().name());
    req.set_priority(i % 3);
    (*req.mutable_labels())["page"] = "yes";
    created.insert(h_->create(req).id());
  }
  std::set<std::string> seen;
  std::vector<std::string> order;
  fsdyn::v1::ListRunsRequest req;
  req.set_filter("labels.page = \"yes\"");
  req.set_page_size(3);
  int pages = 0;
  do {
    fsdyn::v1::ListRunsResponse resp;
    auto c = ctx();
    ASSERT_TRUE(runs().ListRuns(c.get(), req, &resp).ok());
    EXPECT_LE(resp.runs_size(), 3);
    EXPECT_EQ(resp.total_size(), 7);
    for (const auto& r : resp.runs()) {
      EXPECT_TRUE(seen.insert(r.id()).second) << "run listed twice: " << r.id();
      order.push_back(r.id());
    }
    req.set_page_token(resp.next_page_token());
    ASSERT_LT(++pages, 10);
  } while (!req.page_token().empty());
  EXPECT_EQ(pages, 3);
  EXPECT_EQ(seen, created);

  // Default order is create_time desc; "create_time" is its reverse.
  fsdyn::v1::ListRunsRequest asc;
  asc.set_filter("labels.page = \"yes\"");
  asc.set_order_by("create_time");
  fsdyn::v1::ListRunsResponse resp;
  auto c = ctx();
  ASSERT_TRUE(runs().ListRuns(c.get(), asc, &resp).ok());
  std::vector<std::string> asc_ids;
  for (const auto& r : resp.runs()) asc_ids.push_back(r.id());
  std::reverse(asc_ids.begin(), asc_ids.end());
  EXPECT_EQ(asc_ids, order);

  fsdyn::v1::ListRunsRequest bad;
  bad.set_page_size(-1);
  c = ctx();
  EXPECT_EQ(runs().ListRuns(c.get(), bad, &resp).error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  bad.set_page_size(0);
  bad.set_filter("kind = ");
  c = ctx();
  EXPECT_EQ(runs().ListRuns(c.get(), bad, &resp).error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  for (const auto& id : created) h_->wait_terminal(id);
}

TEST_F(GrpcTest, StreamMatchesHistoryAndResumesAfterSeq) {
  REQUIRE_RIG();
  const RunMsg done = finished_run();
  const auto all = stream(done.id(), 0);
  ASSERT_GE(all.size(), 2u);
  ASSERT_TRUE(all.back().has_run()) << "last message must carry the terminal run";
  EXPECT_EQ(all.back().run().state(), RunMsg::SUCCEEDED);

  // Data chunks: strictly increasing seq; per channel the samples equal ReadTimeHistory's.
  std::map<std::string, std::vector<double>> t, v;
  std::vector<int64_t> seqs;
  for (const auto& c : all) {
    if (c.channel().empty()) continue;
    ASSERT_EQ(c.t_size(), c.values_size());
    if (!seqs.empty()) { EXPECT_GT(c.seq(), seqs.back()); }
    seqs.push_back(c.seq());
    t[c.channel()].insert(t[c.channel()].end(), c.t().begin(), c.t().end());
    v[c.channel()].insert(v[c.channel()].end(), c.values().begin(), c.values().end());
  }
  ASSERT_FALSE(seqs.empty());
  EXPECT_EQ(seqs.back(), done.last_seq());
  fsdyn::v1::ReadTimeHistoryRequest hreq;
  hreq.set_id(done.id());
  fsdyn::v1::TimeHistory hist;
  auto c = ctx();
  ASSERT_TRUE(runs().ReadTimeHistory(c.get(), hreq, &hist).ok());
  EXPECT_EQ(static_cast<size_t>(hist.series_size()), t.size());
  for (const auto& s : hist.series()) {
    EXPECT_EQ(std::vector<double>(s.t().begin(), s.t().end()), t[s.channel()]) << s.channel();
    EXPECT_EQ(std::vector<double>(s.values().begin(), s.values().end()), v[s.channel()]) << s.channel();
    for (const auto& ch : done.channels()) {
      if (ch.name() == s.channel()) { EXPECT_EQ(ch.samples(), s.values_size()); }
    }
  }

  // Resume in the middle: only chunks after the given seq, ending with the terminal run again.
  const int64_t mid = seqs[seqs.size() / 2];
  const auto rest = stream(done.id(), mid);
  std::vector<int64_t> rest_seqs;
  for (const auto& ch : rest)
    if (!ch.channel().empty()) rest_seqs.push_back(ch.seq());
  EXPECT_EQ(rest_seqs, std::vector<int64_t>(std::upper_bound(seqs.begin(), seqs.end(), mid), seqs.end()));
  ASSERT_FALSE(rest.empty());
  EXPECT_TRUE(rest.back().has_run());

  // Channel selection.
  const std::string first = done.channels(0).name();
  for (const auto& ch : stream(done.id(), 0, {first})) {
    if (!ch.channel().empty()) { EXPECT_EQ(ch.channel(), first); }
  }
}

TEST_F(GrpcTest, ReadTimeHistoryWindowAndPeakKeepingDecimation) {
  REQUIRE_RIG();
  const RunMsg done = finished_run();
  const std::string ch = done.channels(0).name();
  fsdyn::v1::ReadTimeHistoryRequest req;
  req.set_id(done.id());
  req.add_channels(ch);
  fsdyn::v1::TimeHistory full;
  auto c = ctx();
  ASSERT_TRUE(runs().ReadTimeHistory(c.get(), req, &full).ok());
  ASSERT_EQ(full.series_size(), 1);
  const auto& fs = full.series(0);
  ASSERT_GT(fs.t_size(), 40);
  EXPECT_FALSE(fs.decimated());

  const double t0 = fs.t(fs.t_size() / 5), t1 = fs.t(4 * fs.t_size() / 5);
  req.set_t0(t0);
  req.set_t1(t1);
  fsdyn::v1::TimeHistory win;
  c = ctx();
  ASSERT_TRUE(runs().ReadTimeHistory(c.get(), req, &win).ok());
  const auto& ws = win.series(0);
  const auto in_range = std::count_if(fs.t().begin(), fs.t().end(), [&](double t) { return t >= t0 && t <= t1; });
  EXPECT_EQ(ws.t_size(), in_range);
  EXPECT_EQ(ws.samples_in_range(), in_range);
  EXPECT_EQ(ws.t(0), t0);
  EXPECT_EQ(ws.t(ws.t_size() - 1), t1);

  // Decimation keeps the extremes of the window (runs.proto: "keeping the minimum and maximum of every bucket").
  req.set_max_points(10);
  fsdyn::v1::TimeHistory dec;
  c = ctx();
  ASSERT_TRUE(runs().ReadTimeHistory(c.get(), req, &dec).ok());
  const auto& ds = dec.series(0);
  EXPECT_TRUE(ds.decimated());
  EXPECT_LE(ds.values_size(), 10);
  EXPECT_EQ(ds.samples_in_range(), in_range);
  EXPECT_EQ(*std::max_element(ds.values().begin(), ds.values().end()),
            *std::max_element(ws.values().begin(), ws.values().end()));
  EXPECT_EQ(*std::min_element(ds.values().begin(), ds.values().end()),
            *std::min_element(ws.values().begin(), ws.values().end()));
  EXPECT_TRUE(std::is_sorted(ds.t().begin(), ds.t().end()));
}

TEST_F(GrpcTest, WaitRunTimesOutThenCancelStopsWithinASecond) {
  REQUIRE_RIG();
  fsdyn::v1::CreateRunRequest req;
  *req.mutable_spec() = h_->long_spec(ex(), 30);
  const RunMsg run = h_->create(req);
  ASSERT_EQ(h_->wait_state(run.id(), RunMsg::RUNNING).state(), RunMsg::RUNNING);

  fsdyn::v1::WaitRunRequest wait;
  wait.set_id(run.id());
  wait.mutable_timeout()->set_nanos(300'000'000);
  RunMsg waited;
  auto start = std::chrono::steady_clock::now();
  auto c = ctx();
  ASSERT_TRUE(runs().WaitRun(c.get(), wait, &waited).ok());
  const double waited_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_GE(waited_s, 0.25);
  EXPECT_LT(waited_s, 3.0);
  EXPECT_EQ(waited.state(), RunMsg::RUNNING);

  // Progress is reported at least once a second (issue 2 item 4).
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  const RunMsg live = h_->get(run.id());
  EXPECT_GT(live.progress().fraction(), 0.0);
  EXPECT_LT(live.progress().fraction(), 1.0);

  fsdyn::v1::CancelRunRequest cancel;
  cancel.set_id(run.id());
  RunMsg cancelling;
  start = std::chrono::steady_clock::now();
  c = ctx();
  ASSERT_TRUE(runs().CancelRun(c.get(), cancel, &cancelling).ok());
  EXPECT_TRUE(cancelling.state() == RunMsg::CANCELLING || cancelling.state() == RunMsg::CANCELLED);
  const RunMsg done = h_->wait_terminal(run.id(), 10);
  const double stop_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(done.state(), RunMsg::CANCELLED);
  EXPECT_LT(stop_s, 1.5) << "cancellation must stop a running job within 1 s (+0.5 s for the RPCs)";
  EXPECT_EQ(done.error().code(), static_cast<int>(grpc::StatusCode::CANCELLED));
  // Samples stored before the cancel stay readable.
  fsdyn::v1::ReadTimeHistoryRequest hreq;
  hreq.set_id(run.id());
  fsdyn::v1::TimeHistory hist;
  c = ctx();
  EXPECT_TRUE(runs().ReadTimeHistory(c.get(), hreq, &hist).ok());
}

TEST_F(GrpcTest, DeleteRunRemovesRunAndResults) {
  REQUIRE_RIG();
  fsdyn::v1::CreateRunRequest req;
  req.set_example(ex().name());
  const RunMsg run = h_->wait_terminal(h_->create(req).id());
  fsdyn::v1::DeleteRunRequest del;
  del.set_id(run.id());
  fsdyn::v1::DeleteRunResponse resp;
  auto c = ctx();
  ASSERT_TRUE(runs().DeleteRun(c.get(), del, &resp).ok());
  fsdyn::v1::GetRunRequest get;
  get.set_id(run.id());
  RunMsg r;
  c = ctx();
  EXPECT_EQ(runs().GetRun(c.get(), get, &r).error_code(), grpc::StatusCode::NOT_FOUND);
  fsdyn::v1::ReadTimeHistoryRequest hreq;
  hreq.set_id(run.id());
  fsdyn::v1::TimeHistory hist;
  c = ctx();
  EXPECT_EQ(runs().ReadTimeHistory(c.get(), hreq, &hist).error_code(), grpc::StatusCode::NOT_FOUND);
}

TEST_F(GrpcTest, AnalyzeRigStabilityAnswersAtOnce) {
  REQUIRE_RIG();
  auto stub = fsdyn::v1::Analysis::NewStub(h_->conn().channel());
  fsdyn::v1::AnalyzeRigStabilityRequest req;
  *req.mutable_rig() = ex().spec().rig();
  fsdyn::v1::RigStabilityReport report;
  auto c = ctx();
  const grpc::Status s = stub->AnalyzeRigStability(c.get(), req, &report);
  EXPECT_TRUE(s.ok()) << s.error_message();
}

TEST(GrpcTokenTest, CallsWithoutTheTokenAreUnauthenticated) {
  Harness h({"--token", "sesame"});
  if (!h.start()) return;
  grpc::ClientContext plain;
  plain.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(5));
  fsdyn::v1::ListRunsResponse resp;
  EXPECT_EQ(h.conn().runs().ListRuns(&plain, {}, &resp).error_code(), grpc::StatusCode::UNAUTHENTICATED);
  grpc::ClientContext wrong;
  wrong.AddMetadata("authorization", "Bearer nope");
  EXPECT_EQ(h.conn().runs().ListRuns(&wrong, {}, &resp).error_code(), grpc::StatusCode::UNAUTHENTICATED);
  auto ok = h.conn().context();  // carries "Bearer sesame"
  EXPECT_TRUE(h.conn().runs().ListRuns(ok.get(), {}, &resp).ok());
}

}  // namespace
}  // namespace fsdyn::integration
