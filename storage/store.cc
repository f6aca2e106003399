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

std::unique_ptr<Store> Store::open(const std::string& path, const StoreOptions& options, Status* status) {
  return detail::SqliteStore::open(path, options, status);
}

}  // namespace fsdyn::storage
