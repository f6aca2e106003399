// Limits through a real fsdynd (docs/operations.md "Limits"): per-user running runs (the rest wait queued,
// other users are not held up), concurrent streams per client, and the request size, each refusal a
// RESOURCE_EXHAUSTED (HTTP 429 or 413) whose google.rpc.QuotaFailure names the limit, with its value in the
// message.
#include <gtest/gtest.h>
#include <httplib.h>

#include "google/rpc/error_details.pb.h"
#include "google/rpc/status.pb.h"
#include "tests/integration/harness.h"
#include "tests/security/secure_server.h"

namespace fsdyn::security {
namespace {

using fsdyn::integration::Harness;
using fsdyn::integration::TempDir;

// The subject of the QuotaFailure in a gRPC error's details ("" when there is none).
std::string quota_subject(const grpc::Status& s) {
  google::rpc::Status st;
  if (!st.ParseFromString(s.error_details())) return "";
  for (const auto& any : st.details()) {
    google::rpc::QuotaFailure q;
    if (any.UnpackTo(&q) && q.violations_size() > 0) return q.violations(0).subject();
  }
  return "";
}

fsdyn::v1::Run get(fsdyn::client::Connection& c, const std::string& id) {
  fsdyn::v1::GetRunRequest g;
  g.set_id(id);
  fsdyn::v1::Run run;
  auto ctx = c.context();
  EXPECT_TRUE(c.runs().GetRun(ctx.get(), g, &run).ok());
  return run;
}

std::string create(fsdyn::client::Connection& c, const fsdyn::v1::RunSpec& spec, const std::string& request_id = "") {
  fsdyn::v1::CreateRunRequest r;
  *r.mutable_spec() = spec;
  r.set_request_id(request_id);
  fsdyn::v1::Run run;
  auto ctx = c.context();
  const grpc::Status s = c.runs().CreateRun(ctx.get(), r, &run);
  EXPECT_TRUE(s.ok()) << s.error_message();
  return run.id();
}

void cancel(fsdyn::client::Connection& c, const std::string& id) {
  fsdyn::v1::CancelRunRequest r;
  r.set_id(id);
  fsdyn::v1::Run run;
  auto ctx = c.context();
  (void)c.runs().CancelRun(ctx.get(), r, &run);
}

constexpr const char* kHarnessToken = "harness-admin-token-0123456789";

class LimitsTest : public ::testing::Test {
 protected:
  void start(std::vector<std::string> flags, int workers) {
    // The harness's own connection uses --token: a second admin token, apart from the file's.
    flags.insert(flags.end(), {"--token-file", write_token_file(tokens_dir_.path()), "--token", kHarnessToken});
    h_ = std::make_unique<Harness>(flags, workers);  // h_->conn() is the admin's
    ASSERT_TRUE(h_->start());
    alice_ = connect(h_->server(), kAliceToken);
    bob_ = connect(h_->server(), kBobToken);
  }
  TempDir tokens_dir_;
  std::unique_ptr<Harness> h_;
  std::unique_ptr<fsdyn::client::Connection> alice_, bob_;
};

TEST_F(LimitsTest, RunningRunsPerUserWaitQueuedWithoutHoldingUpOthers) {
  start({"--max-running-per-user", "1"}, 3);
  FSDYN_REQUIRE_KIND(*h_, "rig", ex);
  const fsdyn::v1::RunSpec slow = h_->long_spec(ex, 10.0);
  const std::string a1 = create(*alice_, slow), a2 = create(*alice_, slow), b1 = create(*bob_, slow);
  ASSERT_EQ(h_->wait_state(a1, fsdyn::v1::Run::RUNNING, 20).state(), fsdyn::v1::Run::RUNNING);
  ASSERT_EQ(h_->wait_state(b1, fsdyn::v1::Run::RUNNING, 20).state(), fsdyn::v1::Run::RUNNING);
  // Three workers, a free one: alice's second run still waits, for her first.
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  const fsdyn::v1::Run first = get(*alice_, a1);
  ASSERT_EQ(first.state(), fsdyn::v1::Run::RUNNING) << "alice's first run ended too soon for the check";
  EXPECT_EQ(get(*alice_, a2).state(), fsdyn::v1::Run::QUEUED);
  cancel(*alice_, a1);
  EXPECT_EQ(h_->wait_state(a2, fsdyn::v1::Run::RUNNING, 20).state(), fsdyn::v1::Run::RUNNING);
  cancel(*alice_, a2);
  cancel(*bob_, b1);
  for (const auto& id : {a1, a2, b1}) EXPECT_TRUE(fsdyn::integration::is_terminal(h_->wait_terminal(id, 30).state()));
}

TEST_F(LimitsTest, StreamsPerClientAreLimitedOverGrpcAndHttp) {
  start({"--max-streams-per-client", "2"}, 1);
  FSDYN_REQUIRE_KIND(*h_, "rig", ex);
  const std::string id = create(*alice_, h_->long_spec(ex, 10.0));
  ASSERT_FALSE(id.empty());
  fsdyn::v1::StreamRunResultsRequest sr;
  sr.set_id(id);
  std::vector<std::unique_ptr<grpc::ClientContext>> ctxs;
  std::vector<std::unique_ptr<grpc::ClientReader<fsdyn::v1::ResultChunk>>> open;
  for (int i = 0; i < 2; ++i) {
    ctxs.push_back(alice_->context(std::chrono::milliseconds(-1)));
    open.push_back(alice_->runs().StreamRunResults(ctxs.back().get(), sr));
    fsdyn::v1::ResultChunk c;
    ASSERT_TRUE(open.back()->Read(&c));  // the stream is being served: it holds its slot
  }
  {
    auto ctx = alice_->context(std::chrono::milliseconds(5000));
    auto third = alice_->runs().StreamRunResults(ctx.get(), sr);
    fsdyn::v1::ResultChunk c;
    EXPECT_FALSE(third->Read(&c));
    const grpc::Status s = third->Finish();
    EXPECT_EQ(s.error_code(), grpc::StatusCode::RESOURCE_EXHAUSTED);
    EXPECT_EQ(quota_subject(s), "max_streams_per_client");
    EXPECT_NE(s.error_message().find("max_streams_per_client = 2"), std::string::npos) << s.error_message();
  }
  httplib::Client http("127.0.0.1", h_->server().http_port());
  auto res = http.Get("/v1/runs/" + id + "/results:stream", {{"Authorization", std::string("Bearer ") + kAliceToken}});
  ASSERT_TRUE(res);
  EXPECT_EQ(res->status, 429);
  EXPECT_NE(res->body.find("max_streams_per_client"), std::string::npos);
  // Another client (the admin) is not held up by alice's streams.
  fsdyn::v1::StreamRunResultsRequest other = sr;
  auto actx = h_->conn().context(std::chrono::milliseconds(5000));
  auto admin_stream = h_->conn().runs().StreamRunResults(actx.get(), other);
  fsdyn::v1::ResultChunk c;
  EXPECT_TRUE(admin_stream->Read(&c));
  actx->TryCancel();
  for (auto& ctx : ctxs) ctx->TryCancel();
  cancel(*alice_, id);
}

TEST_F(LimitsTest, OversizedRequestsAreRefusedNamingTheLimit) {
  start({"--max-request-bytes", "65536"}, 1);
  const std::string big(100000, 'x');
  httplib::Client http("127.0.0.1", h_->server().http_port());
  auto res = http.Post("/v1/runs", {{"Authorization", std::string("Bearer ") + kAliceToken}},
                       "{\"example\":\"rig/seed_nominal\",\"labels\":{\"a\":\"" + big + "\"}}", "application/json");
  ASSERT_TRUE(res);
  EXPECT_EQ(res->status, 413);
  EXPECT_NE(res->body.find("max_request_bytes = 65536"), std::string::npos) << res->body;
  fsdyn::v1::CreateRunRequest r;
  r.set_example("rig/seed_nominal");
  (*r.mutable_labels())["a"] = big;
  fsdyn::v1::Run run;
  auto ctx = alice_->context();
  const grpc::Status s = alice_->runs().CreateRun(ctx.get(), r, &run);
  EXPECT_EQ(s.error_code(), grpc::StatusCode::RESOURCE_EXHAUSTED);
  EXPECT_NE(s.error_message().find("65536"), std::string::npos) << s.error_message();  // gRPC's own message
}

TEST_F(LimitsTest, QueuedRunsPerUserOverGrpcCarryAQuotaFailure) {
  start({"--max-queued-per-user", "1", "--max-running-per-user", "1"}, 1);
  FSDYN_REQUIRE_KIND(*h_, "rig", ex);
  const fsdyn::v1::RunSpec slow = h_->long_spec(ex, 10.0);
  const std::string a1 = create(*alice_, slow);
  ASSERT_EQ(h_->wait_state(a1, fsdyn::v1::Run::RUNNING, 20).state(), fsdyn::v1::Run::RUNNING);
  const std::string a2 = create(*alice_, slow, "alice-a2");  // queued: alice's one allowed
  fsdyn::v1::CreateRunRequest r;
  *r.mutable_spec() = slow;
  fsdyn::v1::Run run;
  auto ctx = alice_->context();
  const grpc::Status s = alice_->runs().CreateRun(ctx.get(), r, &run);
  EXPECT_EQ(s.error_code(), grpc::StatusCode::RESOURCE_EXHAUSTED);
  EXPECT_EQ(quota_subject(s), "max_queued_per_user");
  httplib::Client http("127.0.0.1", h_->server().http_port());
  auto res = http.Post("/v1/runs", {{"Authorization", std::string("Bearer ") + kAliceToken}},
                       "{\"example\":\"rig/seed_nominal\"}", "application/json");
  ASSERT_TRUE(res);
  EXPECT_EQ(res->status, 429);
  EXPECT_FALSE(create(*bob_, slow).empty());  // bob's queue is his own
  // A retry of a2 (its request_id) creates nothing, so the limit does not refuse it: it gets a2 back.
  EXPECT_EQ(create(*alice_, slow, "alice-a2"), a2);
  // Bob reusing alice's request_id is refused as in use, not given her run, whatever his queue holds.
  {
    fsdyn::v1::CreateRunRequest reuse;
    *reuse.mutable_spec() = slow;
    reuse.set_request_id("alice-a2");
    fsdyn::v1::Run got;
    auto bctx = bob_->context();
    EXPECT_EQ(bob_->runs().CreateRun(bctx.get(), reuse, &got).error_code(), grpc::StatusCode::ALREADY_EXISTS);
    EXPECT_TRUE(got.id().empty());
  }
  cancel(*alice_, a1);
  cancel(*alice_, a2);
}

}  // namespace
}  // namespace fsdyn::security
