#include "storage/store.h"

#include <cstdlib>
#include <string_view>

#include "storage/postgres_store.h"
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

namespace {

bool starts_with(std::string_view s, std::string_view prefix) { return s.substr(0, prefix.size()) == prefix; }

// Removes the fsdyn_* query parameters from a libpq URI (libpq refuses parameters it does not know), applying
// them to *options. Returns the problems (empty = none).
std::string take_fsdyn_parameters(std::string* uri, StoreOptions* options) {
  const size_t q = uri->find('?');
  if (q == std::string::npos) return {};
  std::string kept, problems;
  std::string_view rest = std::string_view(*uri).substr(q + 1);
  while (!rest.empty()) {
    const size_t amp = rest.find('&');
    const std::string_view item = rest.substr(0, amp);
    rest = amp == std::string_view::npos ? std::string_view() : rest.substr(amp + 1);
    const size_t eq = item.find('=');
    const std::string_view key = item.substr(0, eq);
    const std::string value(eq == std::string_view::npos ? std::string_view() : item.substr(eq + 1));
    if (!starts_with(key, "fsdyn_")) {
      if (!kept.empty()) kept += '&';
      kept.append(item);
    } else if (key == "fsdyn_lease_ms") {
      char* end = nullptr;
      const long long ms = std::strtoll(value.c_str(), &end, 10);
      if (value.empty() || *end != '\0' || ms <= 0) {
        problems += "url: fsdyn_lease_ms must be a positive number of milliseconds, got '" + value + "'";
      } else {
        options->lease_duration = std::chrono::milliseconds(ms);
      }
    } else {
      problems += "url: unknown fsdyn parameter '" + std::string(key) + "' (known: fsdyn_lease_ms)";
    }
  }
  uri->resize(q);
  if (!kept.empty()) uri->append("?").append(kept);
  return problems;
}

}  // namespace

std::unique_ptr<Store> Store::open_url(const std::string& url, const StoreOptions& options, Status* status) {
  if (starts_with(url, "postgresql://") || starts_with(url, "postgres://")) {
    std::string uri = url;
    StoreOptions o = options;
    const std::string problems = take_fsdyn_parameters(&uri, &o);
    if (!problems.empty()) {
      if (status) *status = Status::InvalidArgument(problems);
      return nullptr;
    }
    return detail::PgStore::open(uri, o, status);
  }
  if (starts_with(url, "sqlite:")) return open(url.substr(7), options, status);
  return open(url, options, status);
}

}  // namespace fsdyn::storage
