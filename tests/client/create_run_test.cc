// CreateRun retries and error decoding (client/create_run.h, client/call_error.h) against an in-process fake
// Runs service, so the client library is tested without fsdynd. References: AIP-155 (a retry carries the
// same request_id), AIP-193 / google.rpc.Status details (BadRequest, ErrorInfo), RFC 4122 section 4.4 (UUID4).
#include <grpcpp/grpcpp.h>
#include <gtest/gtest.h>

#include <mutex>
#include <regex>
#include <set>

#include "client/create_run.h"
#include "google/rpc/error_details.pb.h"
#include "google/rpc/status.pb.h"

namespace fsdyn::client {
namespace {

// Fails the first `failures` CreateRun calls with `code`, then succeeds; refuses any spec titled "bad"
// with two field violations.
class FakeRuns final : public fsdyn::v1::Runs::Service {
 public:
  grpc::StatusCode code = grpc::StatusCode::UNAVAILABLE;
  int failures = 0;
  std::mutex mu;
  std::vector<std::string> request_ids, tokens;

  grpc::Status CreateRun(grpc::ServerContext* ctx, const fsdyn::v1::CreateRunRequest* req,
                         fsdyn::v1::Run* run) override {
    std::lock_guard lock(mu);
    request_ids.push_back(req->request_id());
    auto it = ctx->client_metadata().find("authorization");
    tokens.push_back(it == ctx->client_metadata().end() ? "" : std::string(it->second.data(), it->second.size()));
    if (failures > 0) {
      --failures;
      return grpc::Status(code, "try again");
    }
    if (req->spec().title() == "bad") {
      google::rpc::Status st;
      st.set_code(grpc::StatusCode::INVALID_ARGUMENT);
      st.set_message("invalid spec");
      google::rpc::BadRequest bad;
      auto* v = bad.add_field_violations();
      v->set_field("rig.end_time");
      v->set_description("must be > 0");
      v = bad.add_field_violations();
      v->set_field("rig.p");
      v->set_description("must be finite");
      st.add_details()->PackFrom(bad);
      google::rpc::ErrorInfo info;
      info.set_reason("SPEC_INVALID");
      (*info.mutable_metadata())["violations"] = "2";
      st.add_details()->PackFrom(info);
      return grpc::Status(grpc::StatusCode::INVALID_ARGUMENT, "invalid spec", st.SerializeAsString());
    }
    run->set_id("r1");
    run->set_request_id(req->request_id());
    return grpc::Status::OK;
  }
};

class CreateRunTest : public ::testing::Test {
 protected:
  void SetUp() override {
    grpc::ServerBuilder b;
    b.AddListeningPort("127.0.0.1:0", grpc::InsecureServerCredentials(), &port_);
    b.RegisterService(&fake_);
    server_ = b.BuildAndStart();
    ASSERT_GT(port_, 0);
  }
  void TearDown() override { server_->Shutdown(); }

  Connection connect(const std::string& token = "") {
    ConnectionOptions o;
    o.address = "127.0.0.1:" + std::to_string(port_);
    o.token = token;
    return Connection(o);
  }

  FakeRuns fake_;
  int port_ = 0;
  std::unique_ptr<grpc::Server> server_;
};

const RetryPolicy kFast{5, std::chrono::milliseconds(1), std::chrono::milliseconds(4)};

TEST_F(CreateRunTest, RetriesTransientFailuresWithTheSameRequestId) {
  fake_.failures = 2;
  Connection c = connect("s3cret");
  CreateRunResult r = create_run(c, {}, kFast);
  ASSERT_TRUE(r.error.ok()) << r.error.message;
  EXPECT_EQ(r.attempts, 3);
  ASSERT_EQ(fake_.request_ids.size(), 3u);
  EXPECT_EQ(std::set<std::string>(fake_.request_ids.begin(), fake_.request_ids.end()).size(), 1u);
  EXPECT_EQ(r.run.request_id(), fake_.request_ids[0]);
  for (const auto& t : fake_.tokens) EXPECT_EQ(t, "Bearer s3cret");
}

TEST_F(CreateRunTest, KeepsTheCallersRequestId) {
  fsdyn::v1::CreateRunRequest req;
  req.set_request_id("mine");
  Connection c = connect();
  EXPECT_EQ(create_run(c, req, kFast).run.request_id(), "mine");
  EXPECT_EQ(fake_.tokens.at(0), "");
}

TEST_F(CreateRunTest, GivesUpAfterMaxAttempts) {
  fake_.failures = 100;
  Connection c = connect();
  CreateRunResult r = create_run(c, {}, kFast);
  EXPECT_EQ(r.attempts, 5);
  EXPECT_EQ(r.error.code, grpc::StatusCode::UNAVAILABLE);
  EXPECT_EQ(exit_code_for(r.error), 3);
}

TEST_F(CreateRunTest, DoesNotRetryLimits) {
  fake_.failures = 1;
  fake_.code = grpc::StatusCode::RESOURCE_EXHAUSTED;
  Connection c = connect();
  CreateRunResult r = create_run(c, {}, kFast);
  EXPECT_EQ(r.attempts, 1);
  EXPECT_EQ(r.error.code, grpc::StatusCode::RESOURCE_EXHAUSTED);
  EXPECT_EQ(exit_code_for(r.error), 2);
}

TEST_F(CreateRunTest, DecodesFieldViolationsAndErrorInfo) {
  fsdyn::v1::CreateRunRequest req;
  req.mutable_spec()->set_title("bad");
  Connection c = connect();
  CreateRunResult r = create_run(c, req, kFast);
  EXPECT_EQ(r.attempts, 1);
  ASSERT_EQ(r.error.violations.size(), 2u);
  EXPECT_EQ(r.error.violations[0].field, "rig.end_time");
  EXPECT_EQ(r.error.violations[1].description, "must be finite");
  EXPECT_EQ(r.error.reason, "SPEC_INVALID");
  EXPECT_EQ(r.error.metadata.at("violations"), "2");
  EXPECT_EQ(exit_code_for(r.error), 2);
  const std::string text = format_error(r.error);
  EXPECT_NE(text.find("rig.end_time: must be > 0\n"), std::string::npos);
  EXPECT_NE(text.find("rig.p: must be finite\n"), std::string::npos);
}

TEST(CallError, UnreachableServerIsExitCode3) {
  ConnectionOptions o;
  o.address = "127.0.0.1:1";  // nothing listens on port 1
  o.call_timeout = std::chrono::milliseconds(2000);
  Connection c(o);
  CreateRunResult r = create_run(c, {}, RetryPolicy{1, {}, {}});
  EXPECT_EQ(exit_code_for(r.error), 3);
}

TEST(CallError, GarbageDetailsKeepCodeAndMessage) {
  CallError e = decode_status(grpc::Status(grpc::StatusCode::NOT_FOUND, "no run x", "\xff\xff not a proto"));
  EXPECT_EQ(e.code, grpc::StatusCode::NOT_FOUND);
  EXPECT_EQ(e.message, "no run x");
  EXPECT_TRUE(e.violations.empty());
}

TEST(RequestId, IsAFreshVersion4Uuid) {
  const std::regex uuid4("^[0-9a-f]{8}-[0-9a-f]{4}-4[0-9a-f]{3}-[89ab][0-9a-f]{3}-[0-9a-f]{12}$");
  std::set<std::string> seen;
  for (int i = 0; i < 1000; ++i) {
    const std::string id = new_request_id();
    ASSERT_TRUE(std::regex_match(id, uuid4)) << id;
    seen.insert(id);
  }
  EXPECT_EQ(seen.size(), 1000u);
}

TEST(ResolveOptions, FlagsThenEnvironmentThenDefault) {
  ::unsetenv("FSDYN_ADDR");
  ::unsetenv("FSDYN_TOKEN");
  EXPECT_EQ(resolve_options("", "").address, kDefaultAddress);
  ::setenv("FSDYN_ADDR", "10.0.0.1:9", 1);
  ::setenv("FSDYN_TOKEN", "envtok", 1);
  EXPECT_EQ(resolve_options("", "").address, "10.0.0.1:9");
  EXPECT_EQ(resolve_options("", "").token, "envtok");
  EXPECT_EQ(resolve_options("h:1", "t").address, "h:1");
  EXPECT_EQ(resolve_options("h:1", "t").token, "t");
  ::unsetenv("FSDYN_ADDR");
  ::unsetenv("FSDYN_TOKEN");
}

}  // namespace
}  // namespace fsdyn::client
