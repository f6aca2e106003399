// The gRPC transport of the Runs and Analysis services: each method authenticates the call's bearer token
// (TokenTable), serves it as that caller (CallerScope), calls RunService and maps its Status to a
// grpc::Status with google.rpc details (server/status_mapping.h). Nothing else lives here.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "fsdyn/v1/runs.grpc.pb.h"
#include "server/run_service.h"
#include "server/token_file.h"

namespace fsdyn::server {

class GrpcRunsService final : public fsdyn::v1::Runs::Service {
 public:
  // tokens: null or empty = no authentication (every call is the local admin).
  GrpcRunsService(RunService& service, std::shared_ptr<const TokenTable> tokens) : service_(service), token_(std::move(tokens)) {}

  grpc::Status CreateRun(grpc::ServerContext*, const fsdyn::v1::CreateRunRequest*, fsdyn::v1::Run*) override;
  grpc::Status GetRun(grpc::ServerContext*, const fsdyn::v1::GetRunRequest*, fsdyn::v1::Run*) override;
  grpc::Status ListRuns(grpc::ServerContext*, const fsdyn::v1::ListRunsRequest*, fsdyn::v1::ListRunsResponse*) override;
  grpc::Status CancelRun(grpc::ServerContext*, const fsdyn::v1::CancelRunRequest*, fsdyn::v1::Run*) override;
  grpc::Status DeleteRun(grpc::ServerContext*, const fsdyn::v1::DeleteRunRequest*, fsdyn::v1::DeleteRunResponse*) override;
  grpc::Status WaitRun(grpc::ServerContext*, const fsdyn::v1::WaitRunRequest*, fsdyn::v1::Run*) override;
  grpc::Status StreamRunResults(grpc::ServerContext*, const fsdyn::v1::StreamRunResultsRequest*,
                                grpc::ServerWriter<fsdyn::v1::ResultChunk>*) override;
  grpc::Status ReadTimeHistory(grpc::ServerContext*, const fsdyn::v1::ReadTimeHistoryRequest*, fsdyn::v1::TimeHistory*) override;
  grpc::Status ListExamples(grpc::ServerContext*, const fsdyn::v1::ListExamplesRequest*, fsdyn::v1::ListExamplesResponse*) override;
  grpc::Status ListRunArtifacts(grpc::ServerContext*, const fsdyn::v1::ListRunArtifactsRequest*, fsdyn::v1::ListRunArtifactsResponse*) override;
  grpc::Status ReadRunArtifact(grpc::ServerContext*, const fsdyn::v1::ReadRunArtifactRequest*, fsdyn::v1::RunArtifact*) override;

 private:
  RunService& service_;
  std::shared_ptr<const TokenTable> token_;  // the tokens every handler checks (answer(c, token_, ...))
};

class GrpcAnalysisService final : public fsdyn::v1::Analysis::Service {
 public:
  GrpcAnalysisService(RunService& service, std::shared_ptr<const TokenTable> tokens) : service_(service), token_(std::move(tokens)) {}
  grpc::Status AnalyzeRigStability(grpc::ServerContext*, const fsdyn::v1::AnalyzeRigStabilityRequest*,
                                   fsdyn::v1::RigStabilityReport*) override;

 private:
  RunService& service_;
  std::shared_ptr<const TokenTable> token_;  // the tokens every handler checks (answer(c, token_, ...))
};

// The caller of a call: with no tokens, the local admin; else the user of the call's
// "authorization: Bearer <token>", or nullopt when it carries none or an unknown one. The client key is the
// user, or with no tokens the peer's address without its port.
std::optional<Caller> authenticate_call(const grpc::ServerContext& context, const TokenTable* tokens);

// "ipv4:127.0.0.1:5555" -> "127.0.0.1", "ipv6:[::1]:5555" -> "[::1]".
std::string peer_host(const std::string& peer);

}  // namespace fsdyn::server
