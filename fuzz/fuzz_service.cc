#include "fuzz/fuzz_service.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>

#include <google/protobuf/util/json_util.h>

#include "client/case_file.h"
#include "server/caller.h"
#include "server/http_gateway.h"
#include "server/run_service.h"

namespace fsdyn::fuzz {

namespace {

struct FuzzServer {
  FuzzServer() {
    char tmpl[] = "/tmp/fsdyn_fuzz_XXXXXX";
    dir = ::mkdtemp(tmpl) ? tmpl : "/tmp";
    storage::Status st;
    storage::StoreOptions so;
    so.open_check = storage::StoreOptions::OpenCheck::kNone;
    store = storage::Store::open(dir + "/fuzz.db", so, &st);
    if (!store) std::abort();
    executor = std::make_unique<server::LocalExecutor>(*store, server::ExecutorOptions{});  // never started: nothing runs
    service = std::make_unique<server::RunService>(*store, *executor, server::ServerLimits{}, true);
    auto tokens = std::make_shared<server::TokenTable>();
    std::vector<std::string> errors;
    tokens->parse(std::string(kFuzzToken) + " fuzz user\n", "fuzz", &errors);
    server::HttpOptions ho;
    ho.port = 0;
    ho.tokens = tokens;
    ho.threads = 4;
    http = std::make_unique<server::HttpGateway>(*service, *executor, ho);
    port = http->bind();
    if (port <= 0) std::abort();
    http->start();
  }
  std::string dir;
  std::unique_ptr<storage::Store> store;
  std::unique_ptr<server::LocalExecutor> executor;
  std::unique_ptr<server::RunService> service;
  std::unique_ptr<server::HttpGateway> http;
  int port = 0;
};

FuzzServer& fuzz_server() {
  static FuzzServer* s = new FuzzServer();  // kept for the process's life: the fuzzer never returns
  return *s;
}

void validate(const fsdyn::v1::CreateRunRequest& request) {
  server::CallerScope as(server::Caller{"fuzz", false, "fuzz"});
  fsdyn::v1::CreateRunRequest r = request;
  r.set_validate_only(true);
  (void)fuzz_server().service->create_run(r);
}

}  // namespace

// With FSDYN_FUZZ_TOLERATE_KNOWN set (make fuzz), the open findings of fuzz/regressions/known_open.txt are
// let through, so that the fuzzer goes on looking for others instead of stopping at the same bug; the
// regression test does not set it and checks that they still fail.
bool tolerate_known(const std::exception& e) {
  static const bool tolerate = std::getenv("FSDYN_FUZZ_TOLERATE_KNOWN") != nullptr;
  return tolerate && std::string_view(e.what()).find("out_of_range.406") != std::string_view::npos;
}

void one_case_file(const uint8_t* data, size_t size) {
  fsdyn::v1::RunSpec spec;
  std::vector<client::FieldViolation> violations;
  try {
    violations = client::parse_strict_json(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.json", spec);
  } catch (const std::exception& e) {
    if (!tolerate_known(e)) throw;
    return;
  }
  if (!violations.empty()) return;
  fsdyn::v1::CreateRunRequest r;
  *r.mutable_spec() = std::move(spec);
  validate(r);
}

void one_spec_json(const uint8_t* data, size_t size) {
  fsdyn::v1::CreateRunRequest request;
  google::protobuf::util::JsonParseOptions options;
  options.ignore_unknown_fields = false;
  const std::string body(reinterpret_cast<const char*>(data), size);
  if (!google::protobuf::util::JsonStringToMessage(body, &request, options).ok()) return;
  validate(request);
}

void one_http_request(const uint8_t* data, size_t size) {
  const int port = fuzz_server().port;
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  if (fd < 0) return;
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(static_cast<uint16_t>(port));
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (::connect(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) == 0) {
    size_t sent = 0;
    while (sent < size) {
      const ssize_t n = ::send(fd, data + sent, size - sent, MSG_NOSIGNAL);
      if (n <= 0) break;
      sent += static_cast<size_t>(n);
    }
    ::shutdown(fd, SHUT_WR);
    // Read the answer, or until the server hangs up, so that the request is fully processed.
    char buf[4096];
    pollfd p{fd, POLLIN, 0};
    while (::poll(&p, 1, 2000) > 0 && ::recv(fd, buf, sizeof buf, 0) > 0) {
    }
  }
  ::close(fd);
}

}  // namespace fsdyn::fuzz
