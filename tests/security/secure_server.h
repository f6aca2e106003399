// Helpers of the security integration tests: a token file of three users, a throwaway certificate authority
// with server and client certificates made by the openssl CLI in the test's temporary directory (never
// committed), and gRPC connections as a given user.
//
// Thread safety: one instance per test.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string>

#include "client/connection.h"
#include "tests/integration/process.h"

namespace fsdyn::security {

// Tokens of the token file written by write_token_file (>= 16 characters, as the file's rules ask).
inline constexpr const char* kAliceToken = "alice-token-0123456789abcdef";
inline constexpr const char* kBobToken = "bob-token-0123456789abcdef00";
inline constexpr const char* kAdminToken = "admin-token-0123456789abcdef";

// Writes <dir>/tokens (mode 0600): alice and bob with role user, root with role admin. Returns its path.
std::string write_token_file(const std::string& dir);

// PEM files of a throwaway PKI under <dir>/pki: ca.pem signs server.pem (SAN 127.0.0.1, localhost) and
// client.pem (CN alice); other_ca.pem signs other_client.pem, which the server must refuse under mTLS.
struct Pki {
  std::string ca, server_cert, server_key, client_cert, client_key, other_ca, other_client_cert, other_client_key;
};
// Runs openssl; false with *error when it fails (the test then fails, naming the command).
bool make_pki(const std::string& dir, Pki* pki, std::string* error);

// A gRPC connection to the server as the holder of `token` (empty = none), optionally over TLS.
std::unique_ptr<fsdyn::client::Connection> connect(const fsdyn::integration::ServerProcess& server, const std::string& token,
                                                   const std::string& ca_file = "", const std::string& cert = "",
                                                   const std::string& key = "");

// The Run of a CreateRun of a built-in example as `conn`'s user; fails the test on error.
std::string create_example(fsdyn::client::Connection& conn, const std::string& example = "rig/seed_nominal");

// The server's /metrics (read with the admin token) as name -> value; empty when it cannot be read.
std::map<std::string, int64_t> read_metrics(int http_port);

}  // namespace fsdyn::security
