#include "client/connection.h"

#include <cstdlib>

namespace fsdyn::client {

namespace {
std::string env_or(const char* name, const std::string& fallback) {
  const char* v = std::getenv(name);
  return (v != nullptr && *v != '\0') ? std::string(v) : fallback;
}
}  // namespace

ConnectionOptions resolve_options(const std::string& addr_flag, const std::string& token_flag) {
  ConnectionOptions o;
  o.address = !addr_flag.empty() ? addr_flag : env_or("FSDYN_ADDR", kDefaultAddress);
  o.token = !token_flag.empty() ? token_flag : env_or("FSDYN_TOKEN", "");
  return o;
}

Connection::Connection(ConnectionOptions options) : options_(std::move(options)) {
  grpc::ChannelArguments args;
  // Result chunks are small, but a ReadTimeHistory answer may be large (1 M samples is 16 MB with times).
  args.SetMaxReceiveMessageSize(256 * 1024 * 1024);
  channel_ = grpc::CreateCustomChannel(options_.address, grpc::InsecureChannelCredentials(), args);
  runs_ = fsdyn::v1::Runs::NewStub(channel_);
  analysis_ = fsdyn::v1::Analysis::NewStub(channel_);
}

std::unique_ptr<grpc::ClientContext> Connection::context(std::chrono::milliseconds timeout) const {
  auto ctx = std::make_unique<grpc::ClientContext>();
  if (!options_.token.empty()) ctx->AddMetadata("authorization", "Bearer " + options_.token);
  if (timeout.count() == 0) timeout = options_.call_timeout;
  if (timeout.count() > 0) ctx->set_deadline(std::chrono::system_clock::now() + timeout);
  return ctx;
}

}  // namespace fsdyn::client
