// TLS and mTLS on both ports of a real fsdynd (docs/operations.md "TLS"), with a throwaway CA and
// certificates made by the openssl CLI in the test's temporary directory. Checks: a client that trusts the
// CA is served, over gRPC (grpc::SslCredentials), HTTPS (httplib::SSLClient) and the CLI (--ca-file); a
// plaintext client or one trusting another CA is refused at the handshake; the bearer token is still
// required over TLS; with --tls-client-ca only clients presenting a certificate from that CA get in.
#include <gtest/gtest.h>
#include <httplib.h>

#include "tests/integration/process.h"
#include "tests/security/secure_server.h"

namespace fsdyn::security {
namespace {

using fsdyn::integration::ServerProcess;
using fsdyn::integration::TempDir;

grpc::StatusCode list_code(fsdyn::client::Connection& conn) {
  fsdyn::v1::ListRunsResponse resp;
  auto ctx = conn.context(std::chrono::milliseconds(5000));
  return conn.runs().ListRuns(ctx.get(), {}, &resp).error_code();
}

class TlsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string error;
    ASSERT_TRUE(make_pki(dir_.path(), &pki_, &error)) << error;
    tokens_ = write_token_file(dir_.path());
  }
  std::unique_ptr<ServerProcess> start(bool mtls) {
    std::vector<std::string> flags{"--token-file", tokens_, "--tls-cert", pki_.server_cert, "--tls-key", pki_.server_key};
    if (mtls) flags.insert(flags.end(), {"--tls-client-ca", pki_.ca});
    auto s = std::make_unique<ServerProcess>(dir_.path() + "/fsdyn.db", flags, 1);
    EXPECT_TRUE(s->start()) << s->error();
    return s;
  }
  TempDir dir_;
  Pki pki_;
  std::string tokens_;
};

TEST_F(TlsTest, ServesClientsThatTrustTheCaAndStillChecksTokens) {
  auto server = start(false);
  ASSERT_TRUE(server->running());
  EXPECT_EQ(list_code(*connect(*server, kAliceToken, pki_.ca)), grpc::StatusCode::OK);
  EXPECT_EQ(list_code(*connect(*server, "", pki_.ca)), grpc::StatusCode::UNAUTHENTICATED);
  EXPECT_EQ(list_code(*connect(*server, kAliceToken)), grpc::StatusCode::UNAVAILABLE);  // plaintext to a TLS port
  EXPECT_EQ(list_code(*connect(*server, kAliceToken, pki_.other_ca)), grpc::StatusCode::UNAVAILABLE);

  httplib::SSLClient https("127.0.0.1", server->http_port());
  https.set_ca_cert_path(pki_.ca.c_str());
  https.enable_server_certificate_verification(true);
  auto res = https.Get("/v1/runs", {{"Authorization", std::string("Bearer ") + kAliceToken}});
  ASSERT_TRUE(res) << httplib::to_string(res.error());
  EXPECT_EQ(res->status, 200);
  res = https.Get("/v1/runs");
  ASSERT_TRUE(res);
  EXPECT_EQ(res->status, 401);
  httplib::Client plain("127.0.0.1", server->http_port());
  plain.set_connection_timeout(std::chrono::seconds(3));
  plain.set_read_timeout(std::chrono::seconds(3));
  auto p = plain.Get("/healthz");
  EXPECT_TRUE(!p || p->status != 200);  // no plaintext answer from the HTTPS port

  auto cli = fsdyn::integration::run_command({fsdyn::integration::fsdyn_cli_path(), "--addr", server->grpc_address(),
                                              "--ca-file", pki_.ca, "--token", kAliceToken, "list", "-o", "json"});
  EXPECT_EQ(cli.exit_code, 0) << cli.err;
}

TEST_F(TlsTest, MutualTlsAdmitsOnlyCertificatesOfTheClientCa) {
  auto server = start(true);
  ASSERT_TRUE(server->running());
  EXPECT_EQ(list_code(*connect(*server, kAliceToken, pki_.ca, pki_.client_cert, pki_.client_key)), grpc::StatusCode::OK);
  EXPECT_EQ(list_code(*connect(*server, kAliceToken, pki_.ca)), grpc::StatusCode::UNAVAILABLE);  // no certificate
  EXPECT_EQ(list_code(*connect(*server, kAliceToken, pki_.ca, pki_.other_client_cert, pki_.other_client_key)),
            grpc::StatusCode::UNAVAILABLE);

  httplib::SSLClient with_cert("127.0.0.1", server->http_port(), pki_.client_cert, pki_.client_key);
  with_cert.set_ca_cert_path(pki_.ca.c_str());
  with_cert.enable_server_certificate_verification(true);
  auto res = with_cert.Get("/v1/runs", {{"Authorization", std::string("Bearer ") + kAliceToken}});
  ASSERT_TRUE(res) << httplib::to_string(res.error());
  EXPECT_EQ(res->status, 200);
  httplib::SSLClient without("127.0.0.1", server->http_port());
  without.set_ca_cert_path(pki_.ca.c_str());
  without.enable_server_certificate_verification(true);
  auto refused = without.Get("/v1/runs", {{"Authorization", std::string("Bearer ") + kAliceToken}});
  EXPECT_FALSE(refused && refused->status == 200);

  auto cli = fsdyn::integration::run_command({fsdyn::integration::fsdyn_cli_path(), "--addr", server->grpc_address(),
                                              "--ca-file", pki_.ca, "--cert", pki_.client_cert, "--key", pki_.client_key,
                                              "--token", kAliceToken, "list", "-o", "json"});
  EXPECT_EQ(cli.exit_code, 0) << cli.err;
  auto cli_no_cert = fsdyn::integration::run_command({fsdyn::integration::fsdyn_cli_path(), "--addr", server->grpc_address(),
                                                      "--ca-file", pki_.ca, "--token", kAliceToken, "list"});
  EXPECT_EQ(cli_no_cert.exit_code, 3) << cli_no_cert.err;  // "server unreachable" (docs/cli.md exit codes)
}

TEST_F(TlsTest, MissingTlsFilesStopTheServerWithAClearError) {
  ServerProcess server(dir_.path() + "/fsdyn.db", {"--tls-cert", dir_.path() + "/nope.pem", "--tls-key", pki_.server_key}, 1);
  EXPECT_FALSE(server.start(std::chrono::milliseconds(10000)));
  EXPECT_NE(server.log_tail().find("cannot read the TLS files"), std::string::npos) << server.log_tail();
}

}  // namespace
}  // namespace fsdyn::security
