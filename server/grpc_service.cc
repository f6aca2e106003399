#include "server/grpc_service.h"

#include <grpc/grpc_security_constants.h>

#include "server/status_mapping.h"

namespace fsdyn::server {

std::string peer_host(const std::string& peer) {
  std::string host = peer;
  if (auto colon = host.find(':'); colon != std::string::npos && host.rfind("ip", 0) == 0) host = host.substr(colon + 1);
  if (auto port = host.rfind(':'); port != std::string::npos && (host.front() != '[' || host[port - 1] == ']')) host.resize(port);
  return host;
}

std::optional<Caller> authenticate_call(const grpc::ServerContext& context, const TokenTable* tokens) {
  if (tokens == nullptr || tokens->empty()) return Caller{kLocalUser, true, peer_host(context.peer())};
  const auto& md = context.client_metadata();
  auto it = md.find("authorization");
  if (it == md.end()) {
    // No token: a client certificate that TLS verified may name the user (server/cert_users.h). gRPC sets
    // x509_common_name only for a verified peer certificate.
    if (!tokens->has_cert_users() || !context.auth_context()) return std::nullopt;
    const auto cn = context.auth_context()->FindPropertyValues(GRPC_X509_CN_PROPERTY_NAME);
    if (cn.empty()) return std::nullopt;
    return tokens->authenticate_certificate(std::string_view(cn.front().data(), cn.front().size()));
  }
  return tokens->authenticate(std::string_view(it->second.data(), it->second.size()));
}

namespace {
// Runs `call` as the call's authenticated caller and copies its value into *out.
template <typename T, typename Call>
grpc::Status answer(const grpc::ServerContext* ctx, const std::shared_ptr<const TokenTable>& tokens, T* out, Call&& call) {
  auto caller = authenticate_call(*ctx, tokens.get());
  if (!caller) return to_grpc_status(api::unauthenticated());
  CallerScope scope(std::move(*caller));
  auto result = call();
  if (!result.ok()) return to_grpc_status(result.status());
  *out = std::move(result.value());
  return grpc::Status::OK;
}
}  // namespace

grpc::Status GrpcRunsService::CreateRun(grpc::ServerContext* c, const fsdyn::v1::CreateRunRequest* r, fsdyn::v1::Run* o) {
  return answer(c, token_, o, [&] { return service_.create_run(*r); });
}
grpc::Status GrpcRunsService::GetRun(grpc::ServerContext* c, const fsdyn::v1::GetRunRequest* r, fsdyn::v1::Run* o) {
  return answer(c, token_, o, [&] { return service_.get_run(*r); });
}
grpc::Status GrpcRunsService::ListRuns(grpc::ServerContext* c, const fsdyn::v1::ListRunsRequest* r, fsdyn::v1::ListRunsResponse* o) {
  return answer(c, token_, o, [&] { return service_.list_runs(*r); });
}
grpc::Status GrpcRunsService::CancelRun(grpc::ServerContext* c, const fsdyn::v1::CancelRunRequest* r, fsdyn::v1::Run* o) {
  return answer(c, token_, o, [&] { return service_.cancel_run(*r); });
}
grpc::Status GrpcRunsService::DeleteRun(grpc::ServerContext* c, const fsdyn::v1::DeleteRunRequest* r, fsdyn::v1::DeleteRunResponse* o) {
  return answer(c, token_, o, [&] { return service_.delete_run(*r); });
}
grpc::Status GrpcRunsService::WaitRun(grpc::ServerContext* c, const fsdyn::v1::WaitRunRequest* r, fsdyn::v1::Run* o) {
  // WaitRun's timeout is clamped to the call deadline (docs/reference/service-conventions.md 2.2).
  const auto deadline = std::chrono::steady_clock::now() +
                        std::chrono::duration_cast<std::chrono::steady_clock::duration>(c->deadline() - std::chrono::system_clock::now());
  const auto clamped = c->deadline() == std::chrono::system_clock::time_point::max() ? std::chrono::steady_clock::time_point::max() : deadline;
  return answer(c, token_, o, [&] { return service_.wait_run(*r, clamped); });
}
grpc::Status GrpcRunsService::StreamRunResults(grpc::ServerContext* c, const fsdyn::v1::StreamRunResultsRequest* r,
                                               grpc::ServerWriter<fsdyn::v1::ResultChunk>* writer) {
  auto caller = authenticate_call(*c, token_.get());
  if (!caller) return to_grpc_status(api::unauthenticated());
  CallerScope scope(std::move(*caller));
  auto err = service_.stream_results(
      *r, [&](const fsdyn::v1::ResultChunk& chunk) { return writer->Write(chunk); }, [&] { return c->IsCancelled(); });
  if (err) return to_grpc_status(*err);
  if (service_.draining()) return to_grpc_status(Status::Unavailable("server is draining; resume with after_seq elsewhere or later"));
  return grpc::Status::OK;
}
grpc::Status GrpcRunsService::ReadTimeHistory(grpc::ServerContext* c, const fsdyn::v1::ReadTimeHistoryRequest* r, fsdyn::v1::TimeHistory* o) {
  return answer(c, token_, o, [&] { return service_.read_time_history(*r); });
}
grpc::Status GrpcRunsService::ListExamples(grpc::ServerContext* c, const fsdyn::v1::ListExamplesRequest* r, fsdyn::v1::ListExamplesResponse* o) {
  return answer(c, token_, o, [&] { return service_.list_examples(*r); });
}
grpc::Status GrpcRunsService::ListRunArtifacts(grpc::ServerContext* c, const fsdyn::v1::ListRunArtifactsRequest* r,
                                               fsdyn::v1::ListRunArtifactsResponse* o) {
  return answer(c, token_, o, [&] { return service_.list_run_artifacts(*r); });
}
grpc::Status GrpcRunsService::ReadRunArtifact(grpc::ServerContext* c, const fsdyn::v1::ReadRunArtifactRequest* r,
                                              fsdyn::v1::RunArtifact* o) {
  return answer(c, token_, o, [&] { return service_.read_run_artifact(*r); });
}
grpc::Status GrpcAnalysisService::AnalyzeRigStability(grpc::ServerContext* c, const fsdyn::v1::AnalyzeRigStabilityRequest* r,
                                                      fsdyn::v1::RigStabilityReport* o) {
  return answer(c, token_, o, [&] { return service_.analyze_rig_stability(*r); });
}

}  // namespace fsdyn::server
