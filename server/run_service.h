// RunService is the Runs and Analysis API without a transport: every method takes and returns the API's
// messages (runs.proto) or a Status. The gRPC service (grpc_service.h) and the HTTP/JSON gateway
// (http_gateway.h) are thin adapters over it, so both transports behave identically (docs/design.md "How the code should read").
//
// Thread-safe: methods are called concurrently from transport threads.
#pragma once

#include <atomic>
#include <chrono>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>

#include "fsdyn/v1/runs.pb.h"
#include "base/status_or.h"
#include "server/api_status.h"
#include "server/executor.h"
#include "server/owner_scoped_store.h"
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
  int64_t max_artifact_bytes = 256 << 20; // one ReadRunArtifact answer
  std::chrono::milliseconds max_wall_time{std::chrono::hours(24)};
  // Per user and per client (docs/operations.md "Limits"); 0 = no limit.
  int64_t max_queued_per_user = 0;       // a user's QUEUED runs; over it CreateRun gets 429
  int64_t max_running_per_user = 0;      // a user's RUNNING runs (the worker pool leaves the rest queued)
  int64_t max_streams_per_client = 0;    // concurrent StreamRunResults of one client; over it 429
  // How long a request_id keeps answering with its run (docs/api.md "Retries"); older ones are forgotten,
  // so the id table does not grow forever. 0 = forever.
  std::chrono::milliseconds request_id_retention{std::chrono::hours(24)};
};

// A slot of one client's concurrent result streams (ServerLimits::max_streams_per_client), released when the
// last copy of the shared_ptr that holds it goes.
class StreamLease {
 public:
  virtual ~StreamLease() = default;
};

class RunService {
 public:
  // require_caller: authentication is on, so every call must carry a caller (server/caller.h); runs are
  // then scoped to their owner (OwnerScopedStore). Without it a call with no caller acts as the local admin.
  RunService(storage::Store& store, Executor& executor, ServerLimits limits, bool require_caller = false);

  StatusOr<fsdyn::v1::Run> create_run(const fsdyn::v1::CreateRunRequest& request);
  StatusOr<fsdyn::v1::Run> get_run(const fsdyn::v1::GetRunRequest& request);
  StatusOr<fsdyn::v1::ListRunsResponse> list_runs(const fsdyn::v1::ListRunsRequest& request);
  StatusOr<fsdyn::v1::Run> cancel_run(const fsdyn::v1::CancelRunRequest& request);
  StatusOr<fsdyn::v1::DeleteRunResponse> delete_run(const fsdyn::v1::DeleteRunRequest& request);
  // Waits until the run is terminal, the request's timeout passes, or `deadline` (the call's) passes.
  StatusOr<fsdyn::v1::Run> wait_run(const fsdyn::v1::WaitRunRequest& request,
                                     std::chrono::steady_clock::time_point deadline);
  // Streams stored chunks after request.after_seq, then live ones, heartbeats at least every second while
  // the run is live, and a last message with the terminal run. emit returns false when the client is gone;
  // the stream also ends when `cancelled()` turns true or the server drains. Returns the error, if any,
  // that ended it before it began (not found, bad channel).
  // The stream holds a slot of the caller's client (`lease`, or one taken here when null: RESOURCE_EXHAUSTED
  // max_streams_per_client when none is free).
  std::optional<Status> stream_results(const fsdyn::v1::StreamRunResultsRequest& request,
                                         const std::function<bool(const fsdyn::v1::ResultChunk&)>& emit,
                                         const std::function<bool()>& cancelled,
                                         std::shared_ptr<StreamLease> lease = nullptr);
  // Takes a stream slot of the current caller's client, for a transport that must refuse before it starts
  // answering (HTTP sends its status line first).
  StatusOr<std::shared_ptr<StreamLease>> acquire_stream_lease();
  // Streams open now, over all clients (for /metrics and the leak tests).
  int64_t open_streams() const;
  StatusOr<fsdyn::v1::TimeHistory> read_time_history(const fsdyn::v1::ReadTimeHistoryRequest& request);
  // The run's field files (server/run_artifacts.h), after the same owner check as get_run.
  StatusOr<fsdyn::v1::ListRunArtifactsResponse> list_run_artifacts(const fsdyn::v1::ListRunArtifactsRequest& request);
  StatusOr<fsdyn::v1::RunArtifact> read_run_artifact(const fsdyn::v1::ReadRunArtifactRequest& request);
  StatusOr<fsdyn::v1::ListExamplesResponse> list_examples(const fsdyn::v1::ListExamplesRequest& request);
  StatusOr<fsdyn::v1::RigStabilityReport> analyze_rig_stability(const fsdyn::v1::AnalyzeRigStabilityRequest& request);

  // While draining, CreateRun is refused (UNAVAILABLE) and streams end.
  void set_draining(bool draining) { draining_ = draining; }
  bool draining() const { return draining_; }

  // Counters for /metrics.
  struct Counters {
    std::atomic<int64_t> runs_created{0};
    std::atomic<int64_t> runs_rejected{0};
    std::atomic<int64_t> samples_streamed{0};
    std::atomic<int64_t> calls_unauthenticated{0};
    std::atomic<int64_t> limit_refusals{0};
  };
  const Counters& counters() const { return counters_; }
  Counters& mutable_counters() { return counters_; }

 private:
  std::optional<Status> validate_spec(const fsdyn::v1::RunSpec& spec, std::vector<FieldViolation>* violations,
                                        const fsdyn::v1::CreateRunRequest& request);

  // Forgets request ids older than limits_.request_id_retention, at most about once a minute (sooner for a
  // short retention); called by create_run.
  void prune_request_ids_if_due();

  class ClientStreamLease;
  // Every read and write of runs goes through scoped_ (store_ refers to it): another user's run is absent.
  OwnerScopedStore scoped_;
  storage::Store& store_;
  Executor& executor_;
  ServerLimits limits_;
  std::atomic<bool> draining_{false};
  Counters counters_;
  const bool require_caller_;
  std::atomic<int64_t> next_prune_us_{0};           // when prune_request_ids_if_due next prunes
  mutable std::mutex streams_mu_;                   // guards streams_
  std::map<std::string, int64_t> streams_;          // client -> open streams
};

// "runs/ID" or "ID" -> "ID".
std::string run_id_of(const std::string& name);

}  // namespace fsdyn::server
