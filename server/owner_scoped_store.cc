#include "server/owner_scoped_store.h"

#include "server/caller.h"

namespace fsdyn::server {

namespace {
constexpr size_t kMaxCachedOwners = 100000;  // ~10 MB at most; cleared whole when full
storage::Status not_found(const std::string& id) { return storage::Status::NotFound("run " + id + " not found"); }
}  // namespace

OwnerScopedStore::Scope OwnerScopedStore::scope(std::string* owner) const {
  const Caller* c = current_caller();
  if (c == nullptr) return require_caller_ ? Scope::kNone : Scope::kAll;
  if (c->admin) return Scope::kAll;
  *owner = c->user;
  return Scope::kOwner;
}

bool OwnerScopedStore::may_see_owner(const std::string& owner) const {
  std::string user;
  switch (scope(&user)) {
    case Scope::kAll: return true;
    case Scope::kNone: return false;
    case Scope::kOwner: return owner == user;
  }
  return false;
}

bool OwnerScopedStore::visible(const std::string& id) {
  std::string user;
  const Scope s = scope(&user);
  if (s != Scope::kOwner) return s == Scope::kAll;
  {
    std::lock_guard lock(mu_);
    if (auto it = owners_.find(id); it != owners_.end()) return it->second == user;
  }
  auto rec = base_.get_run(id);
  if (!rec) return false;
  std::lock_guard lock(mu_);
  if (owners_.size() >= kMaxCachedOwners) owners_.clear();
  owners_.emplace(id, rec->owner);
  return rec->owner == user;
}

storage::Status OwnerScopedStore::insert_run(const storage::RunRecord& run, std::optional<storage::RunRecord>* existing) {
  // A retried request_id of another user must not hand back that user's run: answer as if the id were taken
  // by nobody visible (AlreadyExists, without the run).
  std::optional<storage::RunRecord> found;
  auto st = base_.insert_run(run, &found);
  if (found && !may_see_owner(found->owner)) {
    if (existing) existing->reset();
    return storage::Status::AlreadyExists("request_id is already used by another user's request");
  }
  if (existing) *existing = std::move(found);
  return st;
}

storage::StatusOr<storage::RunRecord> OwnerScopedStore::get_run(const std::string& id) {
  auto rec = base_.get_run(id);
  if (rec && !may_see_owner(rec->owner)) return storage::Status::NotFound("run " + id + " not found");
  return rec;
}

storage::RunPage OwnerScopedStore::list_runs(const storage::RunQuery& query) {
  std::string user;
  switch (scope(&user)) {
    case Scope::kAll: return base_.list_runs(query);
    case Scope::kNone: return {};
    case Scope::kOwner: {
      storage::RunQuery q = query;
      q.owner = user;
      storage::RunPage page = base_.list_runs(q);
      std::lock_guard lock(mu_);
      if (owners_.size() + page.runs.size() >= kMaxCachedOwners) owners_.clear();
      for (const auto& r : page.runs) owners_.emplace(r.id, r.owner);
      return page;
    }
  }
  return {};
}

storage::Status OwnerScopedStore::delete_run(const std::string& id) {
  if (!visible(id)) return not_found(id);
  return base_.delete_run(id);
}

std::optional<storage::RunRecord> OwnerScopedStore::claim_next_run(const std::vector<std::string>& skip_owners) {
  return base_.claim_next_run(skip_owners);
}

std::vector<std::string> OwnerScopedStore::requeue_interrupted_runs(std::vector<std::string>* cancelled) {
  return base_.requeue_interrupted_runs(cancelled);
}

storage::Status OwnerScopedStore::requeue_run(const std::string& id, const std::string& note) {
  if (!visible(id)) return not_found(id);
  return base_.requeue_run(id, note);
}

storage::Status OwnerScopedStore::request_cancel(const std::string& id, storage::RunRecord* after) {
  if (!visible(id)) return not_found(id);
  return base_.request_cancel(id, after);
}

std::unique_ptr<storage::RunWriter> OwnerScopedStore::begin_results(const std::string& id,
                                                                    const std::vector<storage::ChannelRecord>& channels,
                                                                    storage::Status* status) {
  if (!visible(id)) {
    if (status) *status = not_found(id);
    return nullptr;
  }
  return base_.begin_results(id, channels, status);
}

void OwnerScopedStore::update_progress(const std::string& id, const storage::Progress& progress) {
  if (visible(id)) base_.update_progress(id, progress);
}

storage::Status OwnerScopedStore::finish_run(const std::string& id, storage::RunState state, const storage::RunError& error,
                                             const std::string& summary) {
  if (!visible(id)) return not_found(id);
  return base_.finish_run(id, state, error, summary);
}

std::vector<storage::ChannelRecord> OwnerScopedStore::channels(const std::string& id) {
  if (!visible(id)) return {};
  return base_.channels(id);
}

std::map<std::string, std::vector<storage::ChannelRecord>> OwnerScopedStore::channels_of(const std::vector<std::string>& ids) {
  std::string user;
  switch (scope(&user)) {
    case Scope::kAll: return base_.channels_of(ids);
    case Scope::kNone: return {};
    case Scope::kOwner: break;
  }
  std::vector<std::string> mine;
  for (const auto& id : ids)
    if (visible(id)) mine.push_back(id);  // the owners of a listed page are cached by list_runs
  return base_.channels_of(mine);
}

std::vector<storage::Chunk> OwnerScopedStore::read_chunks(const std::string& id, int64_t after_seq,
                                                          const std::vector<int>& channel_filter, int64_t max_samples) {
  if (!visible(id)) return {};
  return base_.read_chunks(id, after_seq, channel_filter, max_samples);
}

storage::Status OwnerScopedStore::read_series(const std::string& id, int channel_index, double t0, double t1,
                                              std::vector<double>* t, std::vector<double>* v) {
  if (!visible(id)) return not_found(id);
  return base_.read_series(id, channel_index, t0, t1, t, v);
}

int64_t OwnerScopedStore::wait_for_change(const std::string& id, int64_t after_seq,
                                          std::chrono::steady_clock::time_point deadline) {
  if (!visible(id)) return -1;
  return base_.wait_for_change(id, after_seq, deadline);
}

}  // namespace fsdyn::server
