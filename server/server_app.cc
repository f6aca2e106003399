#include "server/server_app.h"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include <grpcpp/ext/proto_server_reflection_plugin.h>
#include <grpcpp/grpcpp.h>
#include <grpcpp/health_check_service_interface.h>

#include "server/database_lock.h"
#include "server/grpc_service.h"
#include "server/log.h"
#include "server/token_file.h"
#include "storage/paths.h"

namespace fsdyn::server {

ServerApp::ServerApp(ServerConfig config) : config_(std::move(config)) {}

ServerApp::~ServerApp() { shutdown(); }

namespace {
std::string join_lines(const std::vector<std::string>& lines) {
  std::string out;
  for (const auto& l : lines) out += (out.empty() ? "" : "\n") + l;
  return out;
}

std::string read_file(const std::string& path, bool* ok) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  *ok = static_cast<bool>(in) || in.eof();
  return text.str();
}
// A store URL for logs and errors: the password of postgresql://user:password@host/... replaced by "***".
std::string redact_password(const std::string& url) {
  const size_t scheme = url.find("://"), at = url.find('@');
  if (scheme == std::string::npos || at == std::string::npos || at < scheme) return url;
  const size_t colon = url.find(':', scheme + 3);
  if (colon == std::string::npos || colon > at) return url;
  return url.substr(0, colon + 1) + "***" + url.substr(at);
}
}  // namespace

Status ServerApp::start() {
  auto tokens = std::make_shared<TokenTable>();
  tokens->add_admin_token(config_.token);
  if (!config_.token_file.empty()) {
    std::vector<std::string> errors, warnings;
    tokens->load_file(config_.token_file, &errors, &warnings);
    for (const auto& w : warnings) log_event(LogLevel::kWarn, "token_file_permissions", {{"warning", w}});
    if (!errors.empty()) {
      return Status::FailedPrecondition(join_lines(errors));
    }
  }
  if (!config_.cert_users.empty()) {
    if (config_.tls_client_ca.empty()) {
      return Status::FailedPrecondition("--cert-users needs --tls-client-ca (only a certificate that TLS verified may name a user)");
    }
    CertUserTable users;
    std::vector<std::string> errors;
    if (!users.load_file(config_.cert_users, &errors)) {
      return Status::FailedPrecondition(join_lines(errors));
    }
    tokens->set_cert_users(std::move(users));
  }
  if (!config_.token.empty() && config_.token.size() < 16)
    log_event(LogLevel::kWarn, "weak_token", {{"warning", "--token is shorter than 16 characters: easy to guess"}});
  const bool auth = !tokens->empty();
  const bool tls = !config_.tls_cert.empty() || !config_.tls_key.empty();
  if (tls && (config_.tls_cert.empty() || config_.tls_key.empty())) {
    return Status::FailedPrecondition("TLS needs both --tls-cert and --tls-key");
  }
  if (!config_.tls_client_ca.empty() && !tls) {
    return Status::FailedPrecondition("--tls-client-ca needs --tls-cert and --tls-key (client certificates are checked by TLS)");
  }
  if (auth && !tls && config_.host != "127.0.0.1" && config_.host != "localhost" && config_.host != "::1")
    log_event(LogLevel::kWarn, "tokens_in_clear",
              {{"warning", "bearer tokens are checked on " + config_.host + " without TLS: they cross the network in clear"}});
  std::shared_ptr<grpc::ServerCredentials> creds = grpc::InsecureServerCredentials();
  if (tls) {
    grpc::SslServerCredentialsOptions so(config_.tls_client_ca.empty()
                                             ? GRPC_SSL_DONT_REQUEST_CLIENT_CERTIFICATE
                                             : GRPC_SSL_REQUEST_AND_REQUIRE_CLIENT_CERTIFICATE_AND_VERIFY);
    bool ok_cert = false, ok_key = false, ok_ca = true;
    grpc::SslServerCredentialsOptions::PemKeyCertPair pair{read_file(config_.tls_key, &ok_key), read_file(config_.tls_cert, &ok_cert)};
    if (!config_.tls_client_ca.empty()) so.pem_root_certs = read_file(config_.tls_client_ca, &ok_ca);
    if (!ok_cert || !ok_key || !ok_ca || pair.cert_chain.empty() || pair.private_key.empty()) {
      return Status::FailedPrecondition("cannot read the TLS files (--tls-cert " + config_.tls_cert + ", --tls-key " + config_.tls_key +
               (config_.tls_client_ca.empty() ? "" : ", --tls-client-ca " + config_.tls_client_ca) + ")");
    }
    so.pem_key_cert_pairs.push_back(std::move(pair));
    creds = grpc::SslServerCredentials(so);
  }

  storage::Status st;
  // --store postgresql://...: several front-ends share one database (docs/storage.md "PostgreSQL"); db_path
  // then only places the default artifact folder.
  const bool by_url = !config_.store_url.empty();
  if (config_.db_path.empty()) {
    config_.db_path = storage::default_database_path(&st);
    if (!st.ok()) {
      return st;
    }
  }
  // One server per SQLite database (server/database_lock.h): taken before the store is opened, since opening
  // it requeues the runs it finds RUNNING, and those would be a live server's. A PostgreSQL store is shared
  // by several front-ends on purpose (runs are fenced by leases there), so it takes no lock.
  const bool sqlite_url = by_url && config_.store_url.rfind("sqlite:", 0) == 0;
  if (!by_url || sqlite_url) {
    auto lock = DatabaseLock::acquire(sqlite_url ? config_.store_url.substr(7) : config_.db_path);
    if (!lock) return lock.status();
    db_lock_ = std::move(*lock);
  }
  storage::StoreOptions so;
  so.max_bytes = config_.db_max_bytes;
  store_ = by_url ? storage::Store::open_url(config_.store_url, so, &st) : storage::Store::open(config_.db_path, so, &st);
  if (!store_) {
    return Status(st.code, "cannot open " + (by_url ? "store " + redact_password(config_.store_url) : "database " + config_.db_path) + ": " + st.message);
  }
  std::vector<std::string> cancelled_at_start;
  for (const auto& id : store_->requeue_interrupted_runs(&cancelled_at_start))
    log_event(LogLevel::kWarn, "run_requeued", {{"run", id}, {"reason", "found RUNNING at start-up (previous process ended mid-run)"}});
  for (const auto& id : cancelled_at_start)
    log_event(LogLevel::kWarn, "run_cancelled", {{"run", id}, {"reason", "found CANCELLING at start-up: cancelled, not rerun"}});

  ExecutorOptions eo;
  eo.workers = config_.workers > 0 ? config_.workers : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  eo.default_wall_time = config_.default_wall_time;
  eo.max_wall_time = config_.limits.max_wall_time;
  eo.max_running_per_user = config_.limits.max_running_per_user;
  eo.artifact_root = config_.artifact_dir.empty()
                         ? (std::filesystem::path(config_.db_path).parent_path() / "fsdyn-artifacts").string()
                         : config_.artifact_dir;
  if (config_.executor == "slurm") {
    SlurmOptions so_slurm = config_.slurm;
    // The workers open the same store: the --store URL as given (the nodes must reach that server, as its
    // host names it), else the SQLite file by absolute path. Job logs default beside the SQLite file's place.
    so_slurm.db_path = by_url ? config_.store_url : std::filesystem::absolute(config_.db_path).string();
    if (by_url && so_slurm.log_dir.empty())
      so_slurm.log_dir = (std::filesystem::absolute(config_.db_path).parent_path() / "fsdyn-slurm-logs").string();
    eo.artifact_root = std::filesystem::absolute(eo.artifact_root).string();
    executor_ = std::make_unique<SlurmExecutor>(*store_, eo, so_slurm);
  } else if (config_.executor == "local") {
    executor_ = std::make_unique<LocalExecutor>(*store_, eo);
  } else {
    return Status::InvalidArgument("--executor must be local or slurm, got '" + config_.executor + "'");
  }
  // A cancel made through another front-end (or a lost lease) reaches this one's worker via the store.
  store_->set_stop_listener([exec = executor_.get()](const std::string& id) { exec->cancel(id); });
  service_ = std::make_unique<RunService>(*store_, *executor_, config_.limits, auth);

  grpc::EnableDefaultHealthCheckService(true);
  grpc::reflection::InitProtoReflectionServerBuilderPlugin();
  grpc::ServerBuilder builder;
  builder.AddListeningPort(config_.host + ":" + std::to_string(config_.grpc_port), creds, &grpc_port_);
  builder.SetMaxReceiveMessageSize(static_cast<int>(config_.max_message_bytes));
  builder.SetMaxSendMessageSize(-1);  // ReadTimeHistory answers may exceed 4 MiB; bounded by max_history_points
  builder.AddChannelArgument(GRPC_ARG_HTTP2_MIN_RECV_PING_INTERVAL_WITHOUT_DATA_MS, 10000);
  builder.AddChannelArgument(GRPC_ARG_KEEPALIVE_PERMIT_WITHOUT_CALLS, 1);
  // gRPC sets SO_REUSEPORT by default: a second server on a taken port would then listen too and take half
  // the calls. Without it, binding a taken port fails and start() says so.
  builder.AddChannelArgument(GRPC_ARG_ALLOW_REUSEPORT, 0);
  grpc_services_.push_back(std::make_unique<GrpcRunsService>(*service_, tokens));
  grpc_services_.push_back(std::make_unique<GrpcAnalysisService>(*service_, tokens));
  for (auto& s : grpc_services_) builder.RegisterService(s.get());
  grpc_server_ = builder.BuildAndStart();
  if (!grpc_server_ || grpc_port_ <= 0) {
    return Status::FailedPrecondition("cannot listen for gRPC on " + config_.host + ":" + std::to_string(config_.grpc_port) +
             " (--grpc-port " + std::to_string(config_.grpc_port) + " is in use by another process, or the address is not this machine's)");
  }
  // Health by service name as well as for the whole server ("") (grpc doc/health-checking.md).
  for (const char* name : {"fsdyn.v1.Runs", "fsdyn.v1.Analysis"}) grpc_server_->GetHealthCheckService()->SetServingStatus(name, true);
  if (config_.http_port >= 0) {
    HttpOptions ho;
    ho.host = config_.host;
    ho.port = config_.http_port;
    ho.tokens = tokens;
    ho.max_body_bytes = config_.max_message_bytes;
    ho.tls_cert = config_.tls_cert;
    ho.tls_key = config_.tls_key;
    ho.tls_client_ca = config_.tls_client_ca;
    http_ = std::make_unique<HttpGateway>(*service_, *executor_, ho);
    if (Status valid = http_->valid(); !valid.ok()) return valid;
    http_port_ = http_->bind();
    if (http_port_ <= 0) {
      return Status::FailedPrecondition("cannot listen for HTTP on " + config_.host + ":" + std::to_string(config_.http_port) +
               " (--http-port " + std::to_string(config_.http_port) + " is in use by another process, or the address is not this machine's)");
    }
    http_->start();
  }
  executor_->start();
  executor_->wake();  // runs left in the queue by an earlier process
  log_event(LogLevel::kInfo, "server_started",
            {{"db", by_url ? redact_password(config_.store_url) : config_.db_path}, {"grpc_port", grpc_port_}, {"http_port", http_port_}, {"workers", eo.workers}, {"executor", config_.executor},
             {"auth", auth ? "tokens" : "off"}, {"users", static_cast<int64_t>(tokens->size())},
             {"tls", tls ? (config_.tls_client_ca.empty() ? "on" : "mtls") : "off"}});
  return Status::Ok();
}

void ServerApp::shutdown() {
  if (stopped_) return;
  stopped_ = true;
  log_event(LogLevel::kInfo, "server_draining");
  if (grpc_server_) grpc_server_->GetHealthCheckService()->SetServingStatus(false);
  if (service_) service_->set_draining(true);
  if (executor_) executor_->shutdown();  // running solvers stop at their next step and are requeued
  if (grpc_server_) grpc_server_->Shutdown(std::chrono::system_clock::now() + std::chrono::seconds(2));
  if (http_) http_->stop();
  if (store_) store_->close();
  db_lock_.reset();  // after the store is closed: the next owner finds every write committed
  log_event(LogLevel::kInfo, "server_stopped");
}

}  // namespace fsdyn::server
