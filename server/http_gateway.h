// HttpGateway serves the Runs and Analysis API as HTTP/JSON on its own port: the same RunService, the same
// messages in the protobuf JSON mapping (responses in lowerCamelCase; requests accept lowerCamelCase and
// proto names), errors as {"error": {code, status, message, details}} with the matching HTTP status, result
// streams as server-sent events (id = sequence number; Last-Event-ID resumes) or NDJSON, the OpenAPI
// document at /v1/openapi.json, /healthz and Prometheus /metrics. Routes: docs/api.md.
#pragma once

#include <memory>
#include <string>
#include <thread>

#include "server/run_service.h"

namespace httplib {
class Server;
}

namespace fsdyn::server {

struct HttpOptions {
  std::string host = "127.0.0.1";
  int port = 0;                         // 0 = any free port
  std::string token;                    // empty = no auth
  size_t max_body_bytes = 8 << 20;      // larger request bodies get 413
  int threads = 64;                     // concurrent requests (long-lived streams hold one each)
};

class HttpGateway {
 public:
  HttpGateway(RunService& service, const LocalExecutor& executor, HttpOptions options);
  ~HttpGateway();

  // Binds the port; returns the port taken, or -1 on failure.
  int bind();
  // Serves on a background thread until stop().
  void start();
  void stop();

 private:
  void install_routes();

  RunService& service_;
  const LocalExecutor& executor_;
  HttpOptions options_;
  std::unique_ptr<httplib::Server> server_;
  std::thread thread_;
};

}  // namespace fsdyn::server
