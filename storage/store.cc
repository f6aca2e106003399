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

StatusOr<int64_t> Store::prune_request_ids(Micros) {
  return Status::Unimplemented("this store does not expire request ids");
}

std::map<std::string, std::vector<ChannelRecord>> Store::channels_of(const std::vector<std::string>& ids) {
  std::map<std::string, std::vector<ChannelRecord>> out;
  for (const auto& id : ids)
    if (auto c = channels(id); !c.empty()) out[id] = std::move(c);
  return out;
}

std::unique_ptr<Store> Store::open(const std::string& path, const StoreOptions& options, Status* status) {
  return detail::SqliteStore::open(path, options, status);
}

}  // namespace fsdyn::storage
