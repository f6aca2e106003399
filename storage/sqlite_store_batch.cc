// SqliteStore's batch-execution methods (store.h "batch execution"; docs/storage.md "Batch jobs"): writes go
// through the writer thread as batch_ops.h operations, reads through the reader pool, as everywhere else.
#include <cstdio>

#include "storage/batch_ops.h"
#include "storage/run_rows.h"
#include "storage/sqlite_store.h"

namespace fsdyn::storage::detail {
namespace {

void log_batch_error(const std::string& what, const SqlError& e) {
  std::fprintf(stderr, "fsdyn storage: %s: %s\n", what.c_str(), e.what());
}

}  // namespace

std::vector<RunRecord> SqliteStore::unsubmitted_runs(int limit) {
  std::vector<RunRecord> out;
  try {
    auto db = readers_.lease();
    // The runs_queue index walks the QUEUED rows in queue order; batch_job filters the few it finds.
    auto s = db->use(std::string("SELECT ") + kRunColumns +
                     " FROM runs WHERE state = ? AND batch_job = '' ORDER BY priority DESC, create_time ASC, id ASC "
                     "LIMIT ?");
    s->bind(1, static_cast<int>(RunState::kQueued)).bind(2, static_cast<int64_t>(limit));
    while (s->step()) out.push_back(read_run_columns(*s));
    for (auto& r : out) load_labels(*db, &r);
  } catch (const SqlError& e) {
    log_batch_error("unsubmitted_runs", e);
    out.clear();
  }
  return out;
}

std::vector<RunRecord> SqliteStore::live_batch_runs() {
  std::vector<RunRecord> out;
  try {
    auto db = readers_.lease();
    auto s = db->use(std::string("SELECT ") + kRunColumns +
                     " FROM runs WHERE state IN (?, ?, ?) AND batch_job <> '' ORDER BY create_time, id");
    s->bind(1, static_cast<int>(RunState::kQueued)).bind(2, static_cast<int>(RunState::kRunning));
    s->bind(3, static_cast<int>(RunState::kCancelling));
    while (s->step()) out.push_back(read_run_columns(*s));
  } catch (const SqlError& e) {
    log_batch_error("live_batch_runs", e);
    out.clear();
  }
  return out;
}

Status SqliteStore::set_batch_job(const std::string& id, const std::string& batch_job) {
  return queue_->call([&](WriterState& w) { return op_set_batch_job(w, id, batch_job); });
}

Status SqliteStore::start_batch_run(const std::string& id, const std::string& job, bool array_task,
                                    RunRecord* started) {
  RunRecord result;
  Status st = queue_->call([&](WriterState& w) { return op_start_batch_run(w, id, job, array_task, &result); });
  if (st.ok() && started) *started = std::move(result);
  return st;
}

Status SqliteStore::finish_batch_run(const std::string& id, const std::string& job, RunState state,
                                     const RunError& error, const std::string& summary, const std::string& marker) {
  flush_writer_of(id);  // the attempt's samples commit before its end
  Status st = queue_->call([&](WriterState& w) { return op_finish_batch_run(w, id, job, state, error, summary, marker); });
  if (st.ok()) {
    std::lock_guard lock(writers_mu_);
    writers_.erase(id);
  }
  return st;
}

Status SqliteStore::end_batch_run(const std::string& id, RunState state, const RunError& error,
                                  const std::string& note) {
  return queue_->call([&](WriterState& w) { return op_end_batch_run(w, id, state, error, note); });
}

Status SqliteStore::requeue_batch_run(const std::string& id, bool keep_job, const std::string& note) {
  Status st = queue_->call([&](WriterState& w) { return op_requeue_batch_run(w, id, keep_job, note); });
  if (st.ok()) {
    std::lock_guard lock(writers_mu_);
    writers_.erase(id);
  }
  return st;
}

Status SqliteStore::put_sweep_point(const std::string& id, int64_t point, const std::string& row, int64_t* stored) {
  int64_t count = 0;
  Status st = queue_->call([&](WriterState& w) { return op_put_sweep_point(w, id, point, row, &count); });
  if (stored) *stored = count;
  return st;
}

std::vector<std::pair<int64_t, std::string>> SqliteStore::sweep_points(const std::string& id) {
  std::vector<std::pair<int64_t, std::string>> out;
  try {
    auto db = readers_.lease();
    auto s = db->use("SELECT point, row FROM sweep_points WHERE run_id = ? ORDER BY point");
    s->bind(1, std::string_view(id));
    while (s->step()) out.emplace_back(s->int64(0), std::string(s->blob(1)));
  } catch (const SqlError& e) {
    log_batch_error("sweep_points " + id, e);
    out.clear();
  }
  return out;
}

}  // namespace fsdyn::storage::detail
