// HttpGateway serves the Runs and Analysis API as HTTP/JSON on its own port: the same RunService, the same
// messages in the protobuf JSON mapping (responses in lowerCamelCase; requests accept lowerCamelCase and
// proto names), errors as {"error": {code, status, message, details}} with the matching HTTP status, result
// streams as server-sent events (id = sequence number; Last-Event-ID resumes) or NDJSON, the OpenAPI
// document at /v1/openapi.json, /healthz and Prometheus /metrics. Routes: docs/api.md.
//
// Every request but /healthz, /v1/openapi.json and the web page's files (server/web_routes.h) is
// authenticated first (pre-routing: 401 without a known bearer token when tokens are configured) and served
// as its caller (server/caller.h); /metrics needs an admin token when tokens are configured. With tls_cert
// and tls_key it serves HTTPS only; with tls_client_ca it also requires a client certificate signed by that
// CA (mTLS). docs/operations.md.
#pragma once

#include <memory>
#include <string>
#include <thread>

#include "server/run_service.h"
#include "server/token_file.h"

namespace httplib {
class Server;
}

namespace fsdyn::server {

struct HttpOptions {
  std::string host = "127.0.0.1";
  int port = 0;                         // 0 = any free port
  std::shared_ptr<const TokenTable> tokens;  // null or empty = no auth
  size_t max_body_bytes = 8 << 20;      // larger request bodies get 413
  std::string tls_cert, tls_key;        // PEM files; both set = HTTPS
  std::string tls_client_ca;            // PEM file; set = client certificates required (mTLS)
  int threads = 16;                     // threads kept for connections (each open connection holds one)
  int max_connections = 1024;           // threads at most; connections beyond wait for one (http_task_queue.h)
  int read_timeout_seconds = 5;         // a client silent this long mid-request is dropped
  int keep_alive_timeout_seconds = 5;   // an idle keep-alive connection is closed after this long
};

class HttpGateway {
 public:
  HttpGateway(RunService& service, const Executor& executor, HttpOptions options);
  ~HttpGateway();

  // FailedPrecondition naming the files when the TLS files cannot be loaded; check before bind().
  Status valid() const;

  // Binds the port; returns the port taken, or -1 on failure.
  int bind();
  // Serves on a background thread until stop().
  void start();
  void stop();

 private:
  void install_routes();

  RunService& service_;
  const Executor& executor_;
  HttpOptions options_;
  std::unique_ptr<httplib::Server> server_;
  std::thread thread_;
};

}  // namespace fsdyn::server
