#include "server/server_app.h"

#include <filesystem>
#include <thread>

#include <grpcpp/ext/proto_server_reflection_plugin.h>
#include <grpcpp/grpcpp.h>
#include <grpcpp/health_check_service_interface.h>

#include "server/grpc_service.h"
#include "server/log.h"
#include "storage/paths.h"

namespace fsdyn::server {

ServerApp::ServerApp(ServerConfig config) : config_(std::move(config)) {}

ServerApp::~ServerApp() { shutdown(); }

bool ServerApp::start(std::string* error) {
  storage::Status st;
  if (config_.db_path.empty()) {
    config_.db_path = storage::default_database_path(&st);
    if (!st.ok()) {
      *error = st.message;
      return false;
    }
  }
  store_ = storage::Store::open(config_.db_path, storage::StoreOptions{}, &st);
  if (!store_) {
    *error = "cannot open database " + config_.db_path + ": " + st.message;
    return false;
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
  eo.artifact_root = config_.artifact_dir.empty()
                         ? (std::filesystem::path(config_.db_path).parent_path() / "fsdyn-artifacts").string()
                         : config_.artifact_dir;
  executor_ = std::make_unique<LocalExecutor>(*store_, eo);
  service_ = std::make_unique<RunService>(*store_, *executor_, config_.limits);

  grpc::EnableDefaultHealthCheckService(true);
  grpc::reflection::InitProtoReflectionServerBuilderPlugin();
  grpc::ServerBuilder builder;
  builder.AddListeningPort(config_.host + ":" + std::to_string(config_.grpc_port), grpc::InsecureServerCredentials(), &grpc_port_);
  builder.SetMaxReceiveMessageSize(static_cast<int>(config_.max_message_bytes));
  builder.SetMaxSendMessageSize(-1);  // ReadTimeHistory answers may exceed 4 MiB; bounded by max_history_points
  builder.AddChannelArgument(GRPC_ARG_HTTP2_MIN_RECV_PING_INTERVAL_WITHOUT_DATA_MS, 10000);
  builder.AddChannelArgument(GRPC_ARG_KEEPALIVE_PERMIT_WITHOUT_CALLS, 1);
  grpc_services_.push_back(std::make_unique<GrpcRunsService>(*service_, config_.token));
  grpc_services_.push_back(std::make_unique<GrpcAnalysisService>(*service_, config_.token));
  for (auto& s : grpc_services_) builder.RegisterService(s.get());
  grpc_server_ = builder.BuildAndStart();
  if (!grpc_server_ || grpc_port_ <= 0) {
    *error = "cannot listen for gRPC on " + config_.host + ":" + std::to_string(config_.grpc_port);
    return false;
  }
  // Health by service name as well as for the whole server ("") (grpc doc/health-checking.md).
  for (const char* name : {"fsdyn.v1.Runs", "fsdyn.v1.Analysis"}) grpc_server_->GetHealthCheckService()->SetServingStatus(name, true);
  if (config_.http_port >= 0) {
    HttpOptions ho;
    ho.host = config_.host;
    ho.port = config_.http_port;
    ho.token = config_.token;
    http_ = std::make_unique<HttpGateway>(*service_, *executor_, ho);
    http_port_ = http_->bind();
    if (http_port_ <= 0) {
      *error = "cannot listen for HTTP on " + config_.host + ":" + std::to_string(config_.http_port);
      return false;
    }
    http_->start();
  }
  executor_->start();
  executor_->wake();  // runs left in the queue by an earlier process
  log_event(LogLevel::kInfo, "server_started",
            {{"db", config_.db_path}, {"grpc_port", grpc_port_}, {"http_port", http_port_}, {"workers", eo.workers}});
  return true;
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
  log_event(LogLevel::kInfo, "server_stopped");
}

}  // namespace fsdyn::server
