// OwnerScopedStore is the store as the current caller (server/caller.h) may see it: a user sees, streams,
// reads, cancels and deletes only the runs they own; an admin sees all. Another user's run looks exactly like
// a run that does not exist (get_run nullopt, NotFound, no chunks), so that an answer never tells whether an
// id is taken (docs/operations.md "Authentication"). RunService reads the store only through it, so every
// RunService method (ReadTimeHistory included) is scoped without checks of its own.
//
// With require_caller (authentication on), a thread with no caller set sees nothing; without it (no auth,
// and in-process tests) such a thread sees everything. Writes by the worker pool do not go through it.
//
// Thread safety: as Store. Owners never change, so the id -> owner cache needs no invalidation beyond size.
#pragma once

#include <mutex>
#include <string>
#include <unordered_map>

#include "storage/store.h"

namespace fsdyn::server {

class OwnerScopedStore final : public storage::Store {
 public:
  OwnerScopedStore(storage::Store& base, bool require_caller) : base_(base), require_caller_(require_caller) {}

  // The unscoped store (for counts across users, e.g. per-user limits).
  storage::Store& base() { return base_; }
  // True when the current caller may see a run owned by `owner`.
  bool may_see_owner(const std::string& owner) const;

  storage::Status insert_run(const storage::RunRecord& run, std::optional<storage::RunRecord>* existing) override;
  storage::StatusOr<storage::RunRecord> get_run(const std::string& id) override;
  storage::RunPage list_runs(const storage::RunQuery& query) override;
  storage::Status delete_run(const std::string& id) override;
  std::optional<storage::RunRecord> claim_next_run(const std::vector<std::string>& skip_owners) override;
  using storage::Store::claim_next_run;
  std::vector<std::string> requeue_interrupted_runs(std::vector<std::string>* cancelled) override;
  storage::Status requeue_run(const std::string& id, const std::string& note) override;
  storage::Status request_cancel(const std::string& id, storage::RunRecord* after) override;
  int64_t queued_count() override { return base_.queued_count(); }
  std::unique_ptr<storage::RunWriter> begin_results(const std::string& id, const std::vector<storage::ChannelRecord>& channels,
                                                    storage::Status* status) override;
  void update_progress(const std::string& id, const storage::Progress& progress) override;
  storage::Status finish_run(const std::string& id, storage::RunState state, const storage::RunError& error,
                             const std::string& summary) override;
  std::vector<storage::ChannelRecord> channels(const std::string& id) override;
  std::map<std::string, std::vector<storage::ChannelRecord>> channels_of(const std::vector<std::string>& ids) override;
  storage::StatusOr<int64_t> prune_request_ids(storage::Micros created_before) override {
    return base_.prune_request_ids(created_before);
  }
  std::vector<storage::Chunk> read_chunks(const std::string& id, int64_t after_seq, const std::vector<int>& channel_filter,
                                          int64_t max_samples) override;
  storage::Status read_series(const std::string& id, int channel_index, double t0, double t1, std::vector<double>* t,
                              std::vector<double>* v) override;
  int64_t wait_for_change(const std::string& id, int64_t after_seq, std::chrono::steady_clock::time_point deadline) override;
  std::string integrity_check() override { return base_.integrity_check(); }
  void close() override { base_.close(); }

 private:
  enum class Scope { kAll, kNone, kOwner };
  Scope scope(std::string* owner) const;
  // True when the run exists and the caller may see it.
  bool visible(const std::string& id);

  storage::Store& base_;
  const bool require_caller_;
  std::mutex mu_;  // guards owners_
  std::unordered_map<std::string, std::string> owners_;  // run id -> owner
};

}  // namespace fsdyn::server
