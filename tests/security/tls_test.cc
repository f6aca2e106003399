// TLS and mTLS on both ports of a real fsdynd (docs/operations.md "TLS"), with a throwaway CA and
// certificates made by the openssl CLI in the test's temporary directory. Checks: a client that trusts the
// CA is served, over gRPC (grpc::SslCredentials), HTTPS (httplib::SSLClient) and the CLI (--ca-file); a
// plaintext client or one trusting another CA is refused at the handshake; the bearer token is still
// required over TLS; with --tls-client-ca only clients presenting a certificate from that CA get in.
#include <gtest/gtest.h>
#include <csignal>
#include <fstream>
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
    // A TLS 1.3 client finishes its handshake before the server has checked its certificate: a refused one
    // learns it when its request's write finds the socket closed (EPIPE), which must fail the request, not
    // kill the test process (OpenSSL writes without MSG_NOSIGNAL).
    std::signal(SIGPIPE, SIG_IGN);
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

// Issue 14 part 6: with --cert-users a verified client certificate names the user, so a cluster needs no
// bearer tokens (main let only the token decide: a certificate alone was UNAUTHENTICATED). The client
// certificate's CN is "alice" (make_pki); the map makes it user "alice-cert", the owner of what it creates,
// over gRPC and HTTPS alike.
TEST_F(TlsTest, VerifiedClientCertificatesMapToUsersWithoutTokens) {
  const std::string users = dir_.path() + "/cert-users";
  std::ofstream(users) << "# CN user role\nalice alice-cert user\n";
  auto server = std::make_unique<ServerProcess>(dir_.path() + "/fsdyn.db",
                                                std::vector<std::string>{"--tls-cert", pki_.server_cert, "--tls-key", pki_.server_key,
                                                                         "--tls-client-ca", pki_.ca, "--cert-users", users},
                                                1);
  ASSERT_TRUE(server->start()) << server->error();
  auto conn = connect(*server, "", pki_.ca, pki_.client_cert, pki_.client_key);
  EXPECT_EQ(list_code(*conn), grpc::StatusCode::OK);
  const std::string id = create_example(*conn);
  fsdyn::v1::GetRunRequest g;
  g.set_id(id);
  fsdyn::v1::Run run;
  auto ctx = conn->context(std::chrono::milliseconds(5000));
  ASSERT_TRUE(conn->runs().GetRun(ctx.get(), g, &run).ok());
  EXPECT_EQ(run.owner(), "alice-cert");

  httplib::SSLClient https("127.0.0.1", server->http_port(), pki_.client_cert, pki_.client_key);
  https.set_ca_cert_path(pki_.ca.c_str());
  https.enable_server_certificate_verification(true);
  auto res = https.Get(("/v1/runs/" + id).c_str());
  ASSERT_TRUE(res) << httplib::to_string(res.error());
  EXPECT_EQ(res->status, 200) << res->body;
  EXPECT_NE(res->body.find("alice-cert"), std::string::npos);
  // A bearer token, when sent, decides instead: an unknown one is refused even with a mapped certificate.
  res = https.Get("/v1/runs", {{"Authorization", "Bearer not-a-known-token-000000"}});
  ASSERT_TRUE(res);
  EXPECT_EQ(res->status, 401);
  // --cert-users without mTLS is a start-up error naming the flag.
  auto plain = fsdyn::integration::run_command({fsdyn::integration::fsdynd_path(), "--db", dir_.path() + "/other.db",
                                                "--grpc-port", "0", "--http-port", "0", "--cert-users", users});
  EXPECT_NE(plain.exit_code, 0);
  EXPECT_NE(plain.err.find("--cert-users needs --tls-client-ca"), std::string::npos) << plain.err;
}

TEST_F(TlsTest, MissingTlsFilesStopTheServerWithAClearError) {
  ServerProcess server(dir_.path() + "/fsdyn.db", {"--tls-cert", dir_.path() + "/nope.pem", "--tls-key", pki_.server_key}, 1);
  EXPECT_FALSE(server.start(std::chrono::milliseconds(10000)));
  EXPECT_NE(server.log_tail().find("cannot read the TLS files"), std::string::npos) << server.log_tail();
}

}  // namespace
}  // namespace fsdyn::security
