#include "storage/batch_ops.h"

#include <optional>

#include "storage/codec.h"
#include "storage/run_rows.h"
#include "storage/write_ops.h"

namespace fsdyn::storage::detail {
namespace {

constexpr const char* kResetProgress =
    "progress_sim_time = 0, progress_fraction = 0, progress_step = 0, progress_eta = -1, progress_update_time = 0";

struct StateAndJob {
  RunState state;
  std::string batch_job;
};

std::optional<StateAndJob> state_and_job(Db& db, const std::string& id) {
  auto s = db.use("SELECT state, batch_job FROM runs WHERE id = ?");
  s->bind(1, std::string_view(id));
  if (!s->step()) return std::nullopt;
  return StateAndJob{static_cast<RunState>(s->int64(0)), s->text(1)};
}

Status not_found(const std::string& id) { return Status::NotFound("run " + id + " not found"); }

Status wrong_state(const std::string& id, RunState state, const std::string& what) {
  return Status::FailedPrecondition("run " + id + " is " + to_string(state) + "; " + what);
}

void delete_attempt_results(Db& db, const std::string& id) {
  for (const char* sql : {"DELETE FROM chunks WHERE run_id = ?", "DELETE FROM channels WHERE run_id = ?",
                          "DELETE FROM sweep_points WHERE run_id = ?"}) {
    auto s = db.use(sql);
    s->bind(1, std::string_view(id));
    s->run();
  }
}

}  // namespace

bool batch_job_lists(const std::string& batch_job, const std::string& job) {
  if (job.empty()) return false;
  std::size_t begin = 0;
  while (begin <= batch_job.size()) {
    std::size_t end = batch_job.find(',', begin);
    if (end == std::string::npos) end = batch_job.size();
    if (batch_job.compare(begin, end - begin, job) == 0 && end - begin == job.size()) return true;
    begin = end + 1;
  }
  return false;
}

Status op_set_batch_job(WriterState& w, const std::string& id, const std::string& batch_job) {
  if (batch_job.empty()) return Status::InvalidArgument("batch_job: must not be empty");
  auto run = state_and_job(w.db, id);
  if (!run) return not_found(id);
  if (run->state != RunState::kQueued) return wrong_state(id, run->state, "only a QUEUED run can be submitted");
  if (!run->batch_job.empty())
    return Status::FailedPrecondition("run " + id + " is already submitted as batch job " + run->batch_job);
  auto s = w.db.use("UPDATE runs SET batch_job = ?, batch_marker = '' WHERE id = ?");
  s->bind(1, std::string_view(batch_job)).bind(2, std::string_view(id));
  s->run();
  return Status::Ok();
}

Status op_start_batch_run(WriterState& w, const std::string& id, const std::string& job, bool array_task,
                          RunRecord* started) {
  auto run = state_and_job(w.db, id);
  if (!run) return not_found(id);
  if (!batch_job_lists(run->batch_job, job))
    return Status::FailedPrecondition("run " + id + " belongs to batch job '" + run->batch_job + "', not " + job);
  const bool restart = run->state == RunState::kRunning && !array_task;
  if (run->state == RunState::kQueued || restart) {
    if (restart) delete_attempt_results(w.db, id);
    auto s = w.db.use(std::string("UPDATE runs SET state = ?, start_time = ?, end_time = 0, attempt = attempt + 1, ") +
                      kResetProgress + " WHERE id = ?");
    s->bind(1, static_cast<int>(RunState::kRunning)).bind(2, now_micros()).bind(3, std::string_view(id));
    s->run();
    w.active_writer.erase(id);
  } else if (!(run->state == RunState::kRunning && array_task)) {
    return wrong_state(id, run->state, "its batch job has nothing to run");
  }
  if (started) *started = *load_run(w.db, id);
  return Status::Ok();
}

Status op_finish_batch_run(WriterState& w, const std::string& id, const std::string& job, RunState state,
                           const RunError& error, const std::string& summary, const std::string& marker) {
  auto run = state_and_job(w.db, id);
  if (!run) return not_found(id);
  if (!batch_job_lists(run->batch_job, job))
    return Status::FailedPrecondition("run " + id + " belongs to batch job '" + run->batch_job + "', not " + job);
  Status st = op_finish_run(w, id, state, error, summary);
  if (!st.ok()) return st;
  auto s = w.db.use("UPDATE runs SET batch_marker = ? WHERE id = ?");
  s->bind(1, std::string_view(marker)).bind(2, std::string_view(id));
  s->run();
  auto d = w.db.use("DELETE FROM sweep_points WHERE run_id = ?");
  d->bind(1, std::string_view(id));
  d->run();
  return Status::Ok();
}

Status op_end_batch_run(WriterState& w, const std::string& id, RunState final_state, const RunError& error,
                        const std::string& note) {
  if (!is_terminal(final_state))
    return Status::InvalidArgument(std::string("state: must be SUCCEEDED, FAILED or CANCELLED, got ") +
                                   to_string(final_state));
  auto run = state_and_job(w.db, id);
  if (!run) return not_found(id);
  if (is_terminal(run->state)) return wrong_state(id, run->state, "it has ended already");
  auto s = w.db.use(
      "UPDATE runs SET state = ?, end_time = ?, error_code = ?, error_reason = ?, error_message = ?, "
      "error_metadata = ?, note = ? WHERE id = ?");
  const std::string metadata = encode_string_map(error.metadata);
  s->bind(1, static_cast<int>(final_state)).bind(2, now_micros()).bind(3, error.code);
  s->bind(4, std::string_view(error.reason)).bind(5, std::string_view(error.message));
  s->bind_blob(6, metadata.data(), metadata.size()).bind(7, std::string_view(note)).bind(8, std::string_view(id));
  s->run();
  auto d = w.db.use("DELETE FROM sweep_points WHERE run_id = ?");
  d->bind(1, std::string_view(id));
  d->run();
  w.active_writer.erase(id);
  return Status::Ok();
}

Status op_requeue_batch_run(WriterState& w, const std::string& id, bool keep_job, const std::string& note) {
  auto run = state_and_job(w.db, id);
  if (!run) return not_found(id);
  if (run->state != RunState::kQueued && run->state != RunState::kRunning)
    return wrong_state(id, run->state, "only a QUEUED or RUNNING run can be requeued");
  delete_attempt_results(w.db, id);
  auto s = w.db.use(std::string("UPDATE runs SET state = ?, start_time = 0, ") + kResetProgress +
                    ", note = ?, batch_job = CASE WHEN ? THEN batch_job ELSE '' END WHERE id = ?");
  s->bind(1, static_cast<int>(RunState::kQueued)).bind(2, std::string_view(note)).bind(3, keep_job ? 1 : 0);
  s->bind(4, std::string_view(id));
  s->run();
  w.active_writer.erase(id);
  return Status::Ok();
}

Status op_put_sweep_point(WriterState& w, const std::string& id, int64_t point, const std::string& row,
                          int64_t* stored) {
  auto run = state_and_job(w.db, id);
  if (!run) return not_found(id);
  if (run->state != RunState::kRunning) return wrong_state(id, run->state, "sweep points are stored while RUNNING");
  {
    auto s = w.db.use("INSERT OR REPLACE INTO sweep_points(run_id, point, row) VALUES(?, ?, ?)");
    s->bind(1, std::string_view(id)).bind(2, point).bind_blob(3, row.data(), row.size());
    s->run();
  }
  auto c = w.db.use("SELECT count(*) FROM sweep_points WHERE run_id = ?");
  c->bind(1, std::string_view(id));
  *stored = c->step() ? c->int64(0) : 0;
  return Status::Ok();
}

}  // namespace fsdyn::storage::detail
