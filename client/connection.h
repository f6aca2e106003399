// A Connection is the client's channel to one fsdynd: the gRPC channel, the Runs and Analysis stubs, and the
// per-call settings every call shares (bearer token, default deadline). The channel is TLS when a CA file
// or a client certificate is given (docs/operations.md "TLS"), plaintext otherwise.
//
// Invariants: the stubs share one channel, created in the constructor; the address is "host:port".
// Thread safety: stubs and channel are thread-safe (gRPC); context() may be called from any thread.
#pragma once

#include <grpcpp/grpcpp.h>

#include <chrono>
#include <memory>
#include <string>

#include "fsdyn/v1/runs.grpc.pb.h"

namespace fsdyn::client {

// Default address when neither --addr nor FSDYN_ADDR is given (docs/cli.md).
inline constexpr const char* kDefaultAddress = "127.0.0.1:7450";

struct ConnectionOptions {
  std::string address = kDefaultAddress;
  std::string token;                              // sent as "authorization: Bearer <token>" when non-empty
  std::chrono::milliseconds call_timeout{10000};  // deadline of unary calls
  std::string ca_file;                            // PEM CA certificates the server's certificate must chain to
  std::string cert_file, key_file;                // PEM client certificate and key (mTLS)
  bool tls() const { return !ca_file.empty() || !cert_file.empty(); }
};

// Resolves address and token from flags, falling back to FSDYN_ADDR / FSDYN_TOKEN, then to the default; the
// TLS files from FSDYN_CA_FILE, FSDYN_CERT and FSDYN_KEY (the CLI's --ca-file, --cert and --key set them).
// A flag value that is empty counts as unset.
ConnectionOptions resolve_options(const std::string& addr_flag, const std::string& token_flag);

// Reads a whole file (PEM); throws std::runtime_error naming it when it cannot.
std::string read_pem_file(const std::string& path);

class Connection {
 public:
  // Throws std::runtime_error when a TLS file cannot be read, or a certificate is given without its key.
  explicit Connection(ConnectionOptions options);

  fsdyn::v1::Runs::Stub& runs() { return *runs_; }
  fsdyn::v1::Analysis::Stub& analysis() { return *analysis_; }
  const std::shared_ptr<grpc::Channel>& channel() const { return channel_; }
  const ConnectionOptions& options() const { return options_; }

  // A fresh context carrying the token; its deadline is `timeout` from now (call_timeout when zero; none
  // when negative, for streams that run as long as a run does).
  std::unique_ptr<grpc::ClientContext> context(std::chrono::milliseconds timeout = std::chrono::milliseconds(0)) const;

 private:
  ConnectionOptions options_;
  std::shared_ptr<grpc::Channel> channel_;
  std::unique_ptr<fsdyn::v1::Runs::Stub> runs_;
  std::unique_ptr<fsdyn::v1::Analysis::Stub> analysis_;
};

}  // namespace fsdyn::client
