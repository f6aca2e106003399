// The write operations of the store, as they run on the writer thread inside a batch transaction
// (write_queue.h). Each checks its precondition against the committed-or-pending state seen by the write
// connection, writes with cached prepared statements, and returns the Status its caller gets after COMMIT.
// Contracts are those of the matching Store methods (store.h).
// Invariants: chunk seq numbers come only from op_insert_chunks, from WriterState::last_seq + 1 upwards.
// Thread safety: writer thread only.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "storage/store.h"
#include "storage/write_queue.h"

namespace fsdyn::storage::detail {

// Rows of one run cut from a RunWriter: the shared time axis t and one value array per channel, all of the
// same length (> 0). Becomes one chunk row per channel.
struct ChunkBatch {
  std::string run_id;
  uint64_t generation = 0;
  std::vector<double> t;
  std::vector<std::vector<double>> v;
  int64_t bytes() const { return static_cast<int64_t>(t.size() * (v.size() + 1) * sizeof(double)); }
};

Status op_insert_run(WriterState& w, const RunRecord& run, std::optional<RunRecord>* existing);
Status op_prune_request_ids(WriterState& w, Micros created_before, int64_t* pruned);
Status op_claim_next_run(WriterState& w, const std::vector<std::string>& skip_owners, std::optional<RunRecord>* claimed);
Status op_requeue_interrupted(WriterState& w, std::vector<std::string>* requeued, std::vector<std::string>* cancelled);
Status op_requeue_run(WriterState& w, const std::string& id, const std::string& note);
Status op_request_cancel(WriterState& w, const std::string& id, RunRecord* after);
Status op_begin_results(WriterState& w, const std::string& id, const std::vector<ChannelRecord>& channels,
                        uint64_t generation);
Status op_update_progress(WriterState& w, const std::string& id, const Progress& progress);
Status op_finish_run(WriterState& w, const std::string& id, RunState state, const RunError& error,
                     const std::string& summary);
Status op_delete_run(WriterState& w, const std::string& id);
// Drops (and counts) the batch when its generation is not the run's active writer.
Status op_insert_chunks(WriterState& w, const ChunkBatch& batch);

// Validation shared with Store::begin_results: empty, empty-named or duplicate channels.
Status validate_channels(const std::vector<ChannelRecord>& channels);

}  // namespace fsdyn::storage::detail
