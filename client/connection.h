// A Connection is the client's channel to one fsdynd: the gRPC channel, the Runs and Analysis stubs, and the
// per-call settings every call shares (bearer token, default deadline).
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
};

// Resolves address and token from flags, falling back to FSDYN_ADDR / FSDYN_TOKEN, then to the default.
// A flag value that is empty counts as unset.
ConnectionOptions resolve_options(const std::string& addr_flag, const std::string& token_flag);

class Connection {
 public:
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
