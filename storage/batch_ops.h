// The write operations of batch execution (runs executed by a cluster scheduler's jobs, docs/operations.md
// "Cluster"; docs/storage.md "Batch jobs"), as they run on the writer thread inside a batch transaction, like
// those of write_ops.h. Contracts are those of the matching Store methods (store.h, "batch execution").
// Thread safety: writer thread only.
#pragma once

#include <cstdint>
#include <string>

#include "storage/store.h"
#include "storage/write_queue.h"

namespace fsdyn::storage::detail {

// True when `job` is one of the comma-separated job ids of `batch_job` ("1234" or "1234,1240").
bool batch_job_lists(const std::string& batch_job, const std::string& job);

Status op_set_batch_job(WriterState& w, const std::string& id, const std::string& batch_job);
Status op_start_batch_run(WriterState& w, const std::string& id, const std::string& job, bool array_task,
                          RunRecord* started);
Status op_finish_batch_run(WriterState& w, const std::string& id, const std::string& job, RunState state,
                           const RunError& error, const std::string& summary, const std::string& marker);
Status op_end_batch_run(WriterState& w, const std::string& id, RunState state, const RunError& error,
                        const std::string& note);
Status op_requeue_batch_run(WriterState& w, const std::string& id, bool keep_job, const std::string& note);
Status op_put_sweep_point(WriterState& w, const std::string& id, int64_t point, const std::string& row,
                          int64_t* stored);

}  // namespace fsdyn::storage::detail
