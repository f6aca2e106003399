// RunService is the Runs and Analysis API without a transport: every method takes and returns the API's
// messages (runs.proto) or an ApiError. The gRPC service (grpc_service.h) and the HTTP/JSON gateway
// (http_gateway.h) are thin adapters over it, so both transports behave identically (STYLE.md section 4).
//
// Thread-safe: methods are called concurrently from transport threads.
#pragma once

#include <atomic>
#include <chrono>
#include <functional>
#include <string>

#include "fsdyn/v1/runs.pb.h"
#include "server/api_error.h"
#include "server/executor.h"
#include "storage/store.h"

namespace fsdyn::server {

// Limits enforced before a run is queued (RESOURCE_EXHAUSTED naming the limit) and on responses.
struct ServerLimits {
  int64_t max_queued = 10000;            // runs waiting; over it CreateRun gets 429
  double max_cells = 5e7;                // grid cells or degrees of freedom of one run
  double max_steps = 1e9;                // time steps or analysis points of one run
  double max_samples = 2e9;              // stored samples (rows x channels) of one run
  double max_memory_bytes = 8e9;         // estimated solver memory of one run
  int64_t max_history_points = 50000000; // samples in one ReadTimeHistory response
  std::chrono::milliseconds max_wall_time{std::chrono::hours(24)};
};

class RunService {
 public:
  RunService(storage::Store& store, LocalExecutor& executor, ServerLimits limits);

  ApiResult<fsdyn::v1::Run> create_run(const fsdyn::v1::CreateRunRequest& request);
  ApiResult<fsdyn::v1::Run> get_run(const fsdyn::v1::GetRunRequest& request);
  ApiResult<fsdyn::v1::ListRunsResponse> list_runs(const fsdyn::v1::ListRunsRequest& request);
  ApiResult<fsdyn::v1::Run> cancel_run(const fsdyn::v1::CancelRunRequest& request);
  ApiResult<fsdyn::v1::DeleteRunResponse> delete_run(const fsdyn::v1::DeleteRunRequest& request);
  // Waits until the run is terminal, the request's timeout passes, or `deadline` (the call's) passes.
  ApiResult<fsdyn::v1::Run> wait_run(const fsdyn::v1::WaitRunRequest& request,
                                     std::chrono::steady_clock::time_point deadline);
  // Streams stored chunks after request.after_seq, then live ones, heartbeats at least every second while
  // the run is live, and a last message with the terminal run. emit returns false when the client is gone;
  // the stream also ends when `cancelled()` turns true or the server drains. Returns the error, if any,
  // that ended it before it began (not found, bad channel).
  std::optional<ApiError> stream_results(const fsdyn::v1::StreamRunResultsRequest& request,
                                         const std::function<bool(const fsdyn::v1::ResultChunk&)>& emit,
                                         const std::function<bool()>& cancelled);
  ApiResult<fsdyn::v1::TimeHistory> read_time_history(const fsdyn::v1::ReadTimeHistoryRequest& request);
  ApiResult<fsdyn::v1::ListExamplesResponse> list_examples(const fsdyn::v1::ListExamplesRequest& request);
  ApiResult<fsdyn::v1::RigStabilityReport> analyze_rig_stability(const fsdyn::v1::AnalyzeRigStabilityRequest& request);

  // While draining, CreateRun is refused (UNAVAILABLE) and streams end.
  void set_draining(bool draining) { draining_ = draining; }
  bool draining() const { return draining_; }

  // Counters for /metrics.
  struct Counters {
    std::atomic<int64_t> runs_created{0};
    std::atomic<int64_t> runs_rejected{0};
    std::atomic<int64_t> samples_streamed{0};
  };
  const Counters& counters() const { return counters_; }

 private:
  std::optional<ApiError> validate_spec(const fsdyn::v1::RunSpec& spec, std::vector<FieldViolation>* violations,
                                        const fsdyn::v1::CreateRunRequest& request);

  storage::Store& store_;
  LocalExecutor& executor_;
  ServerLimits limits_;
  std::atomic<bool> draining_{false};
  Counters counters_;
};

// "runs/ID" or "ID" -> "ID".
std::string run_id_of(const std::string& name);

}  // namespace fsdyn::server
