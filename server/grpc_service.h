// The gRPC transport of the Runs and Analysis services: each method checks the bearer token, calls
// RunService and maps an ApiError to a grpc::Status with google.rpc details. Nothing else lives here.
#pragma once

#include <string>

#include "fsdyn/v1/runs.grpc.pb.h"
#include "server/run_service.h"

namespace fsdyn::server {

class GrpcRunsService final : public fsdyn::v1::Runs::Service {
 public:
  GrpcRunsService(RunService& service, std::string token) : service_(service), token_(std::move(token)) {}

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

 private:
  RunService& service_;
  std::string token_;
};

class GrpcAnalysisService final : public fsdyn::v1::Analysis::Service {
 public:
  GrpcAnalysisService(RunService& service, std::string token) : service_(service), token_(std::move(token)) {}
  grpc::Status AnalyzeRigStability(grpc::ServerContext*, const fsdyn::v1::AnalyzeRigStabilityRequest*,
                                   fsdyn::v1::RigStabilityReport*) override;

 private:
  RunService& service_;
  std::string token_;
};

// True when no token is configured or the call carries "authorization: Bearer <token>".
bool authorized(const grpc::ServerContext& context, const std::string& token);

}  // namespace fsdyn::server
