#include "client/connection.h"

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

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
  o.ca_file = env_or("FSDYN_CA_FILE", "");
  o.cert_file = env_or("FSDYN_CERT", "");
  o.key_file = env_or("FSDYN_KEY", "");
  return o;
}

std::string read_pem_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

Connection::Connection(ConnectionOptions options) : options_(std::move(options)) {
  grpc::ChannelArguments args;
  // Result chunks are small, but a ReadTimeHistory answer may be large (1 M samples is 16 MB with times).
  args.SetMaxReceiveMessageSize(256 * 1024 * 1024);
  std::shared_ptr<grpc::ChannelCredentials> creds = grpc::InsecureChannelCredentials();
  if (options_.tls()) {
    if (options_.cert_file.empty() != options_.key_file.empty())
      throw std::runtime_error("a client certificate needs both --cert and --key");
    grpc::SslCredentialsOptions so;
    if (!options_.ca_file.empty()) so.pem_root_certs = read_pem_file(options_.ca_file);  // else the system's roots
    if (!options_.cert_file.empty()) {
      so.pem_cert_chain = read_pem_file(options_.cert_file);
      so.pem_private_key = read_pem_file(options_.key_file);
    }
    creds = grpc::SslCredentials(so);
  }
  channel_ = grpc::CreateCustomChannel(options_.address, creds, args);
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
