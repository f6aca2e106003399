#include "server/http_gateway.h"

#include <cmath>
#include <cstdio>
#include <sstream>

#include <google/protobuf/util/json_util.h>
#include <httplib.h>
#include <openssl/ssl.h>
#include <openssl/x509.h>
#include <sys/socket.h>

#include "server/http_compression.h"
#include "server/http_results_routes.h"
#include "server/http_task_queue.h"
#include "server/http_util.h"
#include "server/openapi_document.h"
#include "server/process_memory.h"
#include "server/web_routes.h"

namespace fsdyn::server {

namespace {

using google::protobuf::util::JsonParseOptions;

template <typename T>
void send(httplib::Response& res, const StatusOr<T>& r) {
  if (!r.ok()) return send_error(res, r.status());
  res.status = 200;
  res.set_content(to_json(r.value()), "application/json");
}

// Parses a JSON body into `m` (unknown fields are errors). An empty body is an empty message.
bool parse_body(const httplib::Request& req, google::protobuf::Message* m, httplib::Response& res) {
  if (req.body.empty()) return true;
  JsonParseOptions o;
  o.ignore_unknown_fields = false;
  auto st = google::protobuf::util::JsonStringToMessage(req.body, m, o);
  if (st.ok()) return true;
  send_error(res, api::invalid_argument("request body is not a valid " + m->GetDescriptor()->name() + ": " + std::string(st.message()),
                                             {{"body", std::string(st.message())}}));
  return false;
}

bool parse_int(const std::string& s, int64_t* out) {
  if (s.empty()) return false;
  char* end = nullptr;
  long long v = std::strtoll(s.c_str(), &end, 10);
  if (*end != '\0') return false;
  *out = v;
  return true;
}

bool parse_double(const std::string& s, double* out) {
  if (s.empty()) return false;
  char* end = nullptr;
  double v = std::strtod(s.c_str(), &end);
  if (*end != '\0' || !std::isfinite(v)) return false;
  *out = v;
  return true;
}

std::string format_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

// CSV of a time history: wide ("t,a,b") when every series shares one time axis, else long ("channel,t,value").
std::string history_csv(const fsdyn::v1::TimeHistory& h) {
  std::string out;
  bool shared = h.series_size() > 0;
  for (int i = 1; i < h.series_size() && shared; ++i)
    shared = h.series(i).t_size() == h.series(0).t_size() &&
             std::equal(h.series(i).t().begin(), h.series(i).t().end(), h.series(0).t().begin());
  if (shared) {
    out = "t";
    for (const auto& s : h.series()) out.append(",").append(s.channel());
    out += "\n";
    for (int k = 0; k < h.series(0).t_size(); ++k) {
      out += format_number(h.series(0).t(k));
      for (const auto& s : h.series()) out.append(",").append(format_number(s.values(k)));
      out += "\n";
    }
  } else {
    out = "channel,t,value\n";
    for (const auto& s : h.series())
      for (int k = 0; k < s.t_size(); ++k)
        out.append(s.channel()).append(",").append(format_number(s.t(k))).append(",").append(format_number(s.values(k))).append("\n");
  }
  return out;
}

// The subject CN of the client certificate TLS verified on this connection, or "" (no TLS, no certificate).
std::string verified_peer_common_name(const httplib::Request& req) {
  if (req.ssl == nullptr) return {};
  if (SSL_get_verify_result(req.ssl) != X509_V_OK) return {};
  X509* cert = SSL_get1_peer_certificate(req.ssl);
  if (cert == nullptr) return {};
  char cn[256] = {};
  const int n = X509_NAME_get_text_by_NID(X509_get_subject_name(cert), NID_commonName, cn, sizeof cn);
  X509_free(cert);
  return n > 0 ? std::string(cn, static_cast<size_t>(n)) : std::string();
}

// A body is JSON whatever its media type says only when it says JSON (or nothing): cpp-httplib parses an
// application/x-www-form-urlencoded body itself and refuses one over 8 KiB before any route runs.
bool json_content_type(const std::string& type) {
  if (type.empty()) return true;
  std::string media = type.substr(0, type.find(';'));
  while (!media.empty() && media.back() == ' ') media.pop_back();
  for (auto& c : media) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return media == "application/json" || (media.size() > 5 && media.compare(media.size() - 5, 5, "+json") == 0);
}

}  // namespace

namespace {
std::unique_ptr<httplib::Server> make_server(const HttpOptions& o) {
  if (o.tls_cert.empty() && o.tls_key.empty()) return std::make_unique<httplib::Server>();
  // Debian's cpp-httplib is built with CPPHTTPLIB_OPENSSL_SUPPORT (its pkg-config Cflags define it).
  return std::make_unique<httplib::SSLServer>(o.tls_cert.c_str(), o.tls_key.c_str(),
                                              o.tls_client_ca.empty() ? nullptr : o.tls_client_ca.c_str());
}
}  // namespace

HttpGateway::HttpGateway(RunService& service, const Executor& executor, HttpOptions options)
    : service_(service), executor_(executor), options_(std::move(options)), server_(make_server(options_)) {
  install_routes();
}

Status HttpGateway::valid() const {
  if (options_.tls_cert.empty() != options_.tls_key.empty())
    return Status::FailedPrecondition("HTTPS needs both --tls-cert and --tls-key");
  if (!server_->is_valid())
    return Status::FailedPrecondition("cannot load the TLS certificate " + options_.tls_cert + ", key " + options_.tls_key +
                                      (options_.tls_client_ca.empty() ? "" : " or client CA " + options_.tls_client_ca) +
                                      " for HTTPS");
  return Status::Ok();
}

HttpGateway::~HttpGateway() { stop(); }

int HttpGateway::bind() {
  if (options_.port == 0) return server_->bind_to_any_port(options_.host.c_str());
  return server_->bind_to_port(options_.host.c_str(), options_.port) ? options_.port : -1;
}

void HttpGateway::start() {
  thread_ = std::thread([this] { server_->listen_after_bind(); });
}

void HttpGateway::stop() {
  if (server_) server_->stop();
  if (thread_.joinable()) thread_.join();
}

void HttpGateway::install_routes() {
  auto& s = *server_;
  // A thread per open connection, grown on demand up to max_connections (server/http_task_queue.h): idle or
  // slow clients hold threads, never the ones /healthz and other callers need.
  const size_t min_threads = static_cast<size_t>(options_.threads), max_threads = static_cast<size_t>(options_.max_connections);
  s.new_task_queue = [min_threads, max_threads] { return new GrowingTaskQueue(min_threads, max_threads); };
  s.set_payload_max_length(options_.max_body_bytes);
  s.set_keep_alive_max_count(1000);
  s.set_read_timeout(options_.read_timeout_seconds, 0);
  s.set_keep_alive_timeout(options_.keep_alive_timeout_seconds);
  // SO_REUSEADDR only (a restart may bind while old connections linger in TIME_WAIT); cpp-httplib's default
  // adds SO_REUSEPORT, with which a second server on the same port would listen too and take half the calls.
  s.set_socket_options([](socket_t sock) {
    int yes = 1;
    setsockopt(sock, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
  });

  // Authentication: every request sets this thread's caller before any route runs (or clears it), so that
  // no caller of an earlier request on the same thread survives into this one.
  const std::shared_ptr<const TokenTable> tokens = options_.tokens;
  const size_t max_body = options_.max_body_bytes;
  s.set_pre_routing_handler([this, tokens](const httplib::Request& req, httplib::Response& res) {
    set_thread_caller(std::nullopt);
    drop_brotli_from_accept_encoding(req);  // server/http_compression.h
    if (req.path == "/healthz" || req.path == "/v1/openapi.json") return httplib::Server::HandlerResponse::Unhandled;
    if (req.method == "GET" && is_web_asset_path(req.path)) return httplib::Server::HandlerResponse::Unhandled;
    // Before the body is read: a form-encoded body would be parsed (and refused over 8 KiB) as a form.
    if ((req.method == "POST" || req.method == "PUT" || req.method == "PATCH") && !json_content_type(req.get_header_value("Content-Type"))) {
      Status e = api::invalid_argument("the request body must be JSON: send it with Content-Type: application/json (curl: -H 'Content-Type: application/json'), not " + req.get_header_value("Content-Type"),
                                              {{"Content-Type", "must be application/json"}});
      e.reason = "UNSUPPORTED_MEDIA_TYPE";  // HTTP 415 (server/status_mapping.h)
      res.set_header("Accept", "application/json");
      send_error(res, e);
      return httplib::Server::HandlerResponse::Handled;
    }
    if (!tokens || tokens->empty()) {
      set_thread_caller(Caller{kLocalUser, true, req.remote_addr});
      return httplib::Server::HandlerResponse::Unhandled;
    }
    const std::string authorization = req.get_header_value("Authorization");
    std::optional<Caller> caller;
    if (authorization.empty() && tokens->has_cert_users()) {
      // No token: a verified client certificate may name the user (server/cert_users.h).
      if (const std::string cn = verified_peer_common_name(req); !cn.empty()) caller = tokens->authenticate_certificate(cn);
    } else {
      caller = tokens->authenticate(authorization);
    }
    if (!caller) {
      ++service_.mutable_counters().calls_unauthenticated;
      res.set_header("WWW-Authenticate", "Bearer");
      send_error(res, api::unauthenticated());
      return httplib::Server::HandlerResponse::Handled;
    }
    if (req.path == "/metrics" && !caller->admin) {
      send_error(res, Status::PermissionDenied("/metrics needs an admin token").with_reason("ADMIN_ONLY"));
      return httplib::Server::HandlerResponse::Handled;
    }
    set_thread_caller(std::move(*caller));
    return httplib::Server::HandlerResponse::Unhandled;
  });
  s.set_error_handler([max_body](const httplib::Request& req, httplib::Response& res) {
    if (!res.body.empty()) return;
    const HttpError e = http_transport_error(res.status, req.method, req.path, max_body);
    res.status = e.status;
    res.set_content(e.body, "application/json");
  });
  s.set_exception_handler([](const httplib::Request&, httplib::Response& res, std::exception_ptr ep) {
    std::string what = "unknown";
    try {
      std::rethrow_exception(ep);
    } catch (const std::exception& ex) {
      what = ex.what();
    } catch (...) {
    }
    send_error(res, api::internal("internal error: " + what));
  });

  s.Post("/v1/runs", [this](const httplib::Request& req, httplib::Response& res) {
    fsdyn::v1::CreateRunRequest r;
    if (!parse_body(req, &r, res)) return;
    send(res, service_.create_run(r));
  });
  s.Get("/v1/runs", [this](const httplib::Request& req, httplib::Response& res) {
    fsdyn::v1::ListRunsRequest r;
    int64_t n = 0;
    if (req.has_param("page_size")) {
      if (!parse_int(req.get_param_value("page_size"), &n))
        return send_error(res, api::invalid_argument("page_size must be an integer", {{"page_size", "must be an integer"}}));
      r.set_page_size(static_cast<int32_t>(n));
    }
    r.set_page_token(req.get_param_value("page_token"));
    r.set_filter(req.get_param_value("filter"));
    r.set_order_by(req.get_param_value("order_by"));
    send(res, service_.list_runs(r));
  });
  s.Get(R"(/v1/runs/([^/:]+))", [this](const httplib::Request& req, httplib::Response& res) {
    fsdyn::v1::GetRunRequest r;
    r.set_id(req.matches[1]);
    send(res, service_.get_run(r));
  });
  s.Delete(R"(/v1/runs/([^/:]+))", [this](const httplib::Request& req, httplib::Response& res) {
    fsdyn::v1::DeleteRunRequest r;
    r.set_id(req.matches[1]);
    send(res, service_.delete_run(r));
  });
  s.Post(R"(/v1/runs/([^/:]+):cancel)", [this](const httplib::Request& req, httplib::Response& res) {
    fsdyn::v1::CancelRunRequest r;
    if (!parse_body(req, &r, res)) return;
    r.set_id(req.matches[1]);
    send(res, service_.cancel_run(r));
  });
  s.Post(R"(/v1/runs/([^/:]+):wait)", [this](const httplib::Request& req, httplib::Response& res) {
    fsdyn::v1::WaitRunRequest r;
    if (!parse_body(req, &r, res)) return;
    r.set_id(req.matches[1]);
    send(res, service_.wait_run(r, std::chrono::steady_clock::time_point::max()));
  });
  s.Get(R"(/v1/runs/([^/:]+)/results:stream)", [this](const httplib::Request& req, httplib::Response& res) {
    fsdyn::v1::StreamRunResultsRequest r;
    r.set_id(req.matches[1]);
    int64_t after = 0;
    const std::string last_event = req.get_header_value("Last-Event-ID");
    const std::string after_text = req.has_param("after_seq") ? req.get_param_value("after_seq") : last_event;
    if (!after_text.empty() && !parse_int(after_text, &after))
      return send_error(res, api::invalid_argument("after_seq must be an integer", {{"after_seq", "must be an integer"}}));
    r.set_after_seq(after);
    for (const auto& c : split_csv(req.get_param_value("channels"))) r.add_channels(c);
    const std::string format = req.has_param("format") ? req.get_param_value("format") : "sse";
    if (format != "sse" && format != "ndjson")
      return send_error(res, api::invalid_argument("format must be sse or ndjson", {{"format", "must be sse or ndjson"}}));
    // Check existence and channels before committing to a 200 stream.
    fsdyn::v1::GetRunRequest probe;
    probe.set_id(r.id());
    auto run = service_.get_run(probe);
    if (!run.ok()) return send_error(res, run.status());
    // The stream's slot is taken now, while a refusal can still be a 429 status line.
    auto lease = service_.acquire_stream_lease();
    if (!lease.ok()) return send_error(res, lease.status());
    const bool sse = format == "sse";
    res.set_header("Cache-Control", "no-cache");
    res.set_chunked_content_provider(sse ? "text/event-stream" : "application/x-ndjson",
                                     [this, r, sse, lease = lease.value()](size_t, httplib::DataSink& sink) {
                                       bool open = true;
                                       auto emit = [&](const fsdyn::v1::ResultChunk& chunk) {
                                         std::string line;
                                         if (sse) {
                                           line = "id: " + std::to_string(chunk.seq()) + "\n";
                                           line += chunk.has_run() ? "event: end\n" : (chunk.channel().empty() ? "event: heartbeat\n" : "");
                                           line += "data: " + to_json(chunk) + "\n\n";
                                         } else {
                                           line = "{\"result\":" + to_json(chunk) + "}\n";
                                         }
                                         open = sink.write(line.data(), line.size());
                                         return open;
                                       };
                                       auto err = service_.stream_results(r, emit, [&] { return !open || !sink.is_writable(); }, lease);
                                       if (err) {
                                         const std::string body = to_http_json(*err);
                                         const std::string line = sse ? "event: error\ndata: " + body + "\n\n" : body + "\n";
                                         sink.write(line.data(), line.size());
                                       }
                                       sink.done();
                                       return true;
                                     });
  });
  s.Get(R"(/v1/runs/([^/:]+)/history)", [this](const httplib::Request& req, httplib::Response& res) {
    fsdyn::v1::ReadTimeHistoryRequest r;
    r.set_id(req.matches[1]);
    for (const auto& c : split_csv(req.get_param_value("channels"))) r.add_channels(c);
    double x = 0;
    std::vector<FieldViolation> bad;
    if (req.has_param("t0")) {
      if (parse_double(req.get_param_value("t0"), &x)) r.set_t0(x);
      else bad.push_back({"t0", "must be a finite number"});
    }
    if (req.has_param("t1")) {
      if (parse_double(req.get_param_value("t1"), &x)) r.set_t1(x);
      else bad.push_back({"t1", "must be a finite number"});
    }
    int64_t n = 0;
    if (req.has_param("max_points")) {
      if (parse_int(req.get_param_value("max_points"), &n)) r.set_max_points(static_cast<int32_t>(n));
      else bad.push_back({"max_points", "must be an integer"});
    }
    const std::string format = req.has_param("format") ? req.get_param_value("format") : "json";
    if (format != "json" && format != "csv") bad.push_back({"format", "must be json or csv"});
    if (!bad.empty()) return send_error(res, api::invalid_argument("bad query parameters", bad));
    auto h = service_.read_time_history(r);
    if (!h.ok()) return send_error(res, h.status());
    if (format == "csv") {
      res.set_content(history_csv(h.value()), "text/csv");
    } else {
      send(res, h);
    }
  });
  install_results_routes(s, service_);  // plots and exports (issue 9, server/http_results_routes.h)
  install_web_routes(s);                // the web page (issue 19, server/web_routes.h)
  s.Get("/v1/examples", [this](const httplib::Request&, httplib::Response& res) {
    send(res, service_.list_examples(fsdyn::v1::ListExamplesRequest{}));
  });
  s.Post("/v1/rig:stability", [this](const httplib::Request& req, httplib::Response& res) {
    fsdyn::v1::AnalyzeRigStabilityRequest r;
    if (!parse_body(req, &r, res)) return;
    send(res, service_.analyze_rig_stability(r));
  });
  s.Get("/v1/openapi.json", [](const httplib::Request&, httplib::Response& res) {
    res.set_content(std::string(openapi_document()), "application/json");
  });
  s.Get("/healthz", [this](const httplib::Request&, httplib::Response& res) {
    const bool serving = !service_.draining();
    res.status = serving ? 200 : http_status_of(api::draining("draining"));  // 503
    res.set_content(serving ? R"({"status":"SERVING"})" : R"({"status":"NOT_SERVING"})", "application/json");
  });
  s.Get("/metrics", [this](const httplib::Request&, httplib::Response& res) {
    const auto& c = service_.counters();
    std::string m;
    // One metric in the Prometheus text format: its HELP and TYPE lines, then its value.
    auto add = [&m](const char* name, const char* type, const char* help, int64_t value) {
      m += std::string("# HELP ") + name + " " + help + "\n# TYPE " + name + " " + type + "\n";
      m += std::string(name) + " " + std::to_string(value) + "\n";
    };
    add("fsdyn_runs_created_total", "counter", "Runs accepted by CreateRun.", c.runs_created.load());
    add("fsdyn_runs_rejected_total", "counter", "CreateRun calls refused (invalid spec or limits).", c.runs_rejected.load());
    add("fsdyn_samples_streamed_total", "counter", "Samples sent on result streams.", c.samples_streamed.load());
    add("fsdyn_runs_running", "gauge", "Runs executing now.", executor_.running_count());
    add("fsdyn_workers", "gauge", "Worker threads.", executor_.worker_count());
    add("fsdyn_streams_open", "gauge", "Result streams open now.", service_.open_streams());
    add("fsdyn_limit_refusals_total", "counter", "Calls refused by a per-user or per-client limit.", c.limit_refusals.load());
    add("fsdyn_http_unauthenticated_total", "counter", "HTTP requests refused for a missing or unknown token.", c.calls_unauthenticated.load());
    const ProcessMemory mem = process_memory();
    add("fsdyn_resident_bytes", "gauge", "Resident set of the server process.", mem.resident_bytes);
    add("fsdyn_heap_in_use_bytes", "gauge", "Heap allocated and not freed (all malloc arenas).", mem.heap_in_use_bytes);
    add("fsdyn_heap_free_bytes", "gauge", "Heap freed but kept mapped by the allocator for reuse.", mem.heap_free_bytes);
    add("fsdyn_sqlite_memory_bytes", "gauge", "Heap held by SQLite (page caches, statements), part of heap in use.", storage::sqlite_memory_bytes());
    res.set_content(m, "text/plain; version=0.0.4");
  });
}

}  // namespace fsdyn::server
