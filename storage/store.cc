#include "storage/store.h"

#include "storage/sqlite_store.h"

namespace fsdyn::storage {

bool is_terminal(RunState s) {
  return s == RunState::kSucceeded || s == RunState::kFailed || s == RunState::kCancelled;
}

const char* to_string(RunState s) {
  switch (s) {
    case RunState::kQueued: return "QUEUED";
    case RunState::kRunning: return "RUNNING";
    case RunState::kCancelling: return "CANCELLING";
    case RunState::kSucceeded: return "SUCCEEDED";
    case RunState::kFailed: return "FAILED";
    case RunState::kCancelled: return "CANCELLED";
  }
  return "STATE_UNSPECIFIED";
}

// Batch execution is optional for a Store (store.h): these defaults say so.
namespace {
Status no_batch() { return Status::FailedPrecondition("this store does not support batch execution (--executor slurm)"); }
}  // namespace

std::vector<RunRecord> Store::unsubmitted_runs(int) { return {}; }
std::vector<RunRecord> Store::live_batch_runs() { return {}; }
Status Store::set_batch_job(const std::string&, const std::string&) { return no_batch(); }
Status Store::start_batch_run(const std::string&, const std::string&, bool, RunRecord*) { return no_batch(); }
Status Store::finish_batch_run(const std::string&, const std::string&, RunState, const RunError&, const std::string&,
                               const std::string&) {
  return no_batch();
}
Status Store::end_batch_run(const std::string&, RunState, const RunError&, const std::string&) { return no_batch(); }
Status Store::requeue_batch_run(const std::string&, bool, const std::string&) { return no_batch(); }
Status Store::put_sweep_point(const std::string&, int64_t, const std::string&, int64_t*) { return no_batch(); }
std::vector<std::pair<int64_t, std::string>> Store::sweep_points(const std::string&) { return {}; }

std::unique_ptr<Store> Store::open(const std::string& path, const StoreOptions& options, Status* status) {
  return detail::SqliteStore::open(path, options, status);
}

}  // namespace fsdyn::storage
