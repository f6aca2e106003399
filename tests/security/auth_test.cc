// Authentication and per-user isolation through a real fsdynd (docs/operations.md "Authentication"):
// --token-file users over gRPC and HTTP, 401/UNAUTHENTICATED without a known token, a user's view limited to
// their own runs (another's is NOT_FOUND, never FORBIDDEN), the admin role seeing all, the unauthenticated
// health endpoints, /metrics for admins only, and the single --token kept as an admin token.
#include <gtest/gtest.h>
#include <httplib.h>
#include <nlohmann/json.hpp>

#include "grpc/health/v1/health.grpc.pb.h"
#include "tests/integration/process.h"
#include "tests/security/secure_server.h"

namespace fsdyn::security {
namespace {

using fsdyn::integration::ServerProcess;
using fsdyn::integration::TempDir;

class AuthTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir();
    server_ = new ServerProcess(dir_->path() + "/fsdyn.db", {"--token-file", write_token_file(dir_->path())}, 2);
    if (!server_->start()) ADD_FAILURE() << server_->error();
  }
  static void TearDownTestSuite() {
    delete server_;
    delete dir_;
  }
  void SetUp() override {
    if (!server_->running()) GTEST_SKIP() << "fsdynd did not start";
  }
  static httplib::Headers bearer(const char* token) { return {{"Authorization", std::string("Bearer ") + token}}; }
  httplib::Client http() const { return httplib::Client("127.0.0.1", server_->http_port()); }

  inline static TempDir* dir_ = nullptr;
  inline static ServerProcess* server_ = nullptr;
};

TEST_F(AuthTest, CallsWithoutAKnownTokenAreUnauthenticated) {
  for (const std::string token : {"", "not-a-token-of-this-server", "alice-token-0123456789abcde"}) {
    auto conn = connect(*server_, token);
    fsdyn::v1::ListRunsResponse resp;
    auto ctx = conn->context();
    const grpc::Status s = conn->runs().ListRuns(ctx.get(), {}, &resp);
    EXPECT_EQ(s.error_code(), grpc::StatusCode::UNAUTHENTICATED) << "token '" << token << "'";
  }
  auto res = http().Get("/v1/runs");
  ASSERT_TRUE(res);
  EXPECT_EQ(res->status, 401);
  EXPECT_EQ(res->get_header_value("WWW-Authenticate"), "Bearer");
  const auto body = nlohmann::json::parse(res->body);
  EXPECT_EQ(body["error"]["status"], "UNAUTHENTICATED");
  res = http().Get("/v1/runs", bearer("wrong-token-0123456789abcdef"));
  ASSERT_TRUE(res);
  EXPECT_EQ(res->status, 401);
}

TEST_F(AuthTest, HealthAndOpenApiNeedNoToken) {
  EXPECT_EQ(http().Get("/healthz")->status, 200);
  EXPECT_EQ(http().Get("/v1/openapi.json")->status, 200);
  auto conn = connect(*server_, "");
  auto stub = grpc::health::v1::Health::NewStub(conn->channel());
  grpc::health::v1::HealthCheckRequest req;
  req.set_service("fsdyn.v1.Runs");
  grpc::health::v1::HealthCheckResponse resp;
  grpc::ClientContext ctx;
  ctx.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(5));
  ASSERT_TRUE(stub->Check(&ctx, req, &resp).ok());
  EXPECT_EQ(resp.status(), grpc::health::v1::HealthCheckResponse::SERVING);
}

TEST_F(AuthTest, MetricsAreForAdmins) {
  EXPECT_EQ(http().Get("/metrics")->status, 401);
  EXPECT_EQ(http().Get("/metrics", bearer(kAliceToken))->status, 403);
  auto res = http().Get("/metrics", bearer(kAdminToken));
  ASSERT_TRUE(res);
  EXPECT_EQ(res->status, 200);
  EXPECT_NE(res->body.find("fsdyn_streams_open"), std::string::npos);
}

TEST_F(AuthTest, UsersSeeOnlyTheirOwnRunsAndAdminsSeeAll) {
  auto alice = connect(*server_, kAliceToken), bob = connect(*server_, kBobToken), root = connect(*server_, kAdminToken);
  const std::string a = create_example(*alice), b = create_example(*bob);
  ASSERT_FALSE(a.empty());
  ASSERT_FALSE(b.empty());

  fsdyn::v1::Run run;
  {
    fsdyn::v1::GetRunRequest g;
    g.set_id(a);
    auto ctx = alice->context();
    ASSERT_TRUE(alice->runs().GetRun(ctx.get(), g, &run).ok());
    EXPECT_EQ(run.owner(), "alice");
  }
  // bob, on every per-run method: NOT_FOUND, as for an id that does not exist.
  {
    fsdyn::v1::GetRunRequest g;
    g.set_id(a);
    auto ctx = bob->context();
    EXPECT_EQ(bob->runs().GetRun(ctx.get(), g, &run).error_code(), grpc::StatusCode::NOT_FOUND);
    fsdyn::v1::CancelRunRequest c;
    c.set_id(a);
    auto cctx = bob->context();
    EXPECT_EQ(bob->runs().CancelRun(cctx.get(), c, &run).error_code(), grpc::StatusCode::NOT_FOUND);
    fsdyn::v1::DeleteRunRequest d;
    d.set_id(a);
    fsdyn::v1::DeleteRunResponse dr;
    auto dctx = bob->context();
    EXPECT_EQ(bob->runs().DeleteRun(dctx.get(), d, &dr).error_code(), grpc::StatusCode::NOT_FOUND);
    fsdyn::v1::ReadTimeHistoryRequest h;
    h.set_id(a);
    fsdyn::v1::TimeHistory th;
    auto hctx = bob->context();
    EXPECT_EQ(bob->runs().ReadTimeHistory(hctx.get(), h, &th).error_code(), grpc::StatusCode::NOT_FOUND);
    fsdyn::v1::StreamRunResultsRequest sr;
    sr.set_id(a);
    auto sctx = bob->context();
    auto reader = bob->runs().StreamRunResults(sctx.get(), sr);
    fsdyn::v1::ResultChunk chunk;
    EXPECT_FALSE(reader->Read(&chunk));
    EXPECT_EQ(reader->Finish().error_code(), grpc::StatusCode::NOT_FOUND);
  }
  auto list = [](fsdyn::client::Connection& c) {
    fsdyn::v1::ListRunsResponse resp;
    auto ctx = c.context();
    EXPECT_TRUE(c.runs().ListRuns(ctx.get(), {}, &resp).ok());
    std::set<std::string> ids;
    for (const auto& r : resp.runs()) ids.insert(r.id());
    return ids;
  };
  const auto seen_by_bob = list(*bob), seen_by_root = list(*root);
  EXPECT_EQ(seen_by_bob.count(a), 0u);
  EXPECT_EQ(seen_by_bob.count(b), 1u);
  EXPECT_EQ(seen_by_root.count(a), 1u);
  EXPECT_EQ(seen_by_root.count(b), 1u);

  // The same over HTTP.
  EXPECT_EQ(http().Get("/v1/runs/" + a, bearer(kAliceToken))->status, 200);
  EXPECT_EQ(http().Get("/v1/runs/" + a, bearer(kBobToken))->status, 404);
  EXPECT_EQ(http().Get("/v1/runs/" + a + "/history", bearer(kBobToken))->status, 404);
  EXPECT_EQ(http().Get("/v1/runs/" + a + "/results:stream", bearer(kBobToken))->status, 404);
  EXPECT_EQ(http().Delete("/v1/runs/" + a, bearer(kBobToken))->status, 404);
  EXPECT_EQ(http().Get("/v1/runs/" + a, bearer(kAdminToken))->status, 200);
  auto mine = http().Get("/v1/runs", bearer(kBobToken));
  ASSERT_TRUE(mine);
  const auto listed = nlohmann::json::parse(mine->body);  // named: a range-for over a temporary's member dangles
  ASSERT_FALSE(listed["runs"].empty());
  for (const auto& r : listed["runs"]) EXPECT_EQ(r["owner"], "bob");
}

TEST(AuthSingleToken, TheSingleTokenIsAnAdminToken) {
  TempDir dir;
  ServerProcess server(dir.path() + "/fsdyn.db", {"--token", "one-shared-secret"}, 1);
  ASSERT_TRUE(server.start()) << server.error();
  auto ok = connect(server, "one-shared-secret"), no = connect(server, "");
  const std::string id = create_example(*ok);
  fsdyn::v1::GetRunRequest g;
  g.set_id(id);
  fsdyn::v1::Run run;
  auto ctx = ok->context();
  ASSERT_TRUE(ok->runs().GetRun(ctx.get(), g, &run).ok());
  EXPECT_EQ(run.owner(), "admin");
  auto nctx = no->context();
  EXPECT_EQ(no->runs().GetRun(nctx.get(), g, &run).error_code(), grpc::StatusCode::UNAUTHENTICATED);
}

TEST(AuthTokenFile, ABadTokenFileStopsTheServerWithEveryProblem) {
  TempDir dir;
  const std::string path = dir.path() + "/tokens";
  std::ofstream(path) << "short alice user\nalice-token-0123456789abcdef alice root\n";
  ServerProcess server(dir.path() + "/fsdyn.db", {"--token-file", path}, 1);
  EXPECT_FALSE(server.start(std::chrono::milliseconds(10000)));
  const std::string log = server.log_tail();
  EXPECT_NE(log.find(path + ":1: token"), std::string::npos) << log;
  EXPECT_NE(log.find(path + ":2: role 'root'"), std::string::npos) << log;
}

}  // namespace
}  // namespace fsdyn::security
