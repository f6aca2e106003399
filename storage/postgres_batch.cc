// PgStore's batch-execution methods (store.h "batch execution"; docs/storage.md "Batch jobs"), the
// PostgreSQL twin of sqlite_store_batch.cc + batch_ops.cc with the same contracts. Each write is one short
// transaction that locks the run's row (SELECT ... FOR UPDATE), so front-ends following the same jobs and the
// tasks of one job array never interleave on a run.
// Holding: a run with a batch job is held by that job's worker, not by a front-end's lease. The worker
// never claims it, so its lease fields stay empty, the lease keepers neither renew nor requeue it
// (postgres_lease.cc skips batch_job <> ''), and the worker's writes are fenced by the job id (start and
// finish) and by writer_generation (its chunks), as in SQLite.
#include <cstdio>

#include "storage/batch_ops.h"
#include "storage/codec.h"
#include "storage/postgres_rows.h"
#include "storage/postgres_store.h"
#include "storage/run_rows.h"

namespace fsdyn::storage::detail {
namespace {

constexpr const char* kResetProgress =
    "progress_sim_time = 0, progress_fraction = 0, progress_step = 0, progress_eta = -1, progress_update_time = 0";
constexpr const char* kNoLease = "lease_owner = '', lease_expires = 0, writer_generation = 0";

void log_batch_error(const std::string& what, const PgError& e) {
  std::fprintf(stderr, "fsdyn storage: %s: %s\n", what.c_str(), e.what());
}

Status not_found(const std::string& id) { return Status::NotFound("run " + id + " not found"); }

Status wrong_state(const std::string& id, RunState state, const std::string& what) {
  return Status::FailedPrecondition("run " + id + " is " + to_string(state) + "; " + what);
}

Status not_terminal(RunState state) {
  return Status::InvalidArgument(std::string("state: must be SUCCEEDED, FAILED or CANCELLED, got ") + to_string(state));
}

Status other_job(const std::string& id, const std::string& batch_job, const std::string& job) {
  return Status::FailedPrecondition("run " + id + " belongs to batch job '" + batch_job + "', not " + job);
}

struct LockedRun {
  RunState state;
  std::string batch_job;
};

// The run's row, locked until the end of the transaction; nullopt when there is none.
std::optional<LockedRun> lock_batch_run(PgConn& c, const std::string& id) {
  PgResult r = c.exec("SELECT state, batch_job FROM runs WHERE id = $1 FOR UPDATE", PgParams().text(id));
  if (r.rows() == 0) return std::nullopt;
  return LockedRun{static_cast<RunState>(r.i64(0, 0)), r.text(0, 1)};
}

void delete_attempt_results(PgConn& c, const std::string& id) {
  for (const char* sql : {"DELETE FROM chunks WHERE run_id = $1", "DELETE FROM channels WHERE run_id = $1",
                          "DELETE FROM sweep_points WHERE run_id = $1"}) {
    c.exec(sql, PgParams().text(id));
  }
}

std::vector<RunRecord> select_runs(PgConn& c, const std::string& where_order, const PgParams& params) {
  PgResult r = c.exec(std::string("SELECT ") + kRunColumns + " FROM runs " + where_order, params);
  std::vector<RunRecord> out;
  for (int i = 0; i < r.rows(); ++i) out.push_back(read_pg_run(r, i));
  return out;
}

}  // namespace

std::vector<RunRecord> PgStore::unsubmitted_runs(int limit) {
  try {
    auto c = pool_.lease();
    // The partial index runs_queue walks the QUEUED rows in queue order (claim_next_run's order).
    auto out = select_runs(*c,
                           "WHERE state = 1 AND batch_job = '' ORDER BY priority DESC, create_time, id COLLATE \"C\" "
                           "LIMIT $1::bigint",
                           PgParams().i64(limit));
    load_pg_labels(*c, &out);
    return out;
  } catch (const PgError& e) {
    log_batch_error("unsubmitted_runs", e);
    return {};
  }
}

std::vector<RunRecord> PgStore::live_batch_runs() {
  try {
    auto c = pool_.lease();
    return select_runs(*c, "WHERE state IN (1, 2, 3) AND batch_job <> '' ORDER BY create_time, id COLLATE \"C\"", {});
  } catch (const PgError& e) {
    log_batch_error("live_batch_runs", e);
    return {};
  }
}

Status PgStore::set_batch_job(const std::string& id, const std::string& batch_job) {
  if (batch_job.empty()) return Status::InvalidArgument("batch_job: must not be empty");
  if (closed_) return closed_error();
  try {
    auto c = pool_.lease();
    PgTransaction txn(*c);
    auto run = lock_batch_run(*c, id);
    if (!run) return not_found(id);
    if (run->state != RunState::kQueued) return wrong_state(id, run->state, "only a QUEUED run can be submitted");
    // Another front-end following the same queue may have submitted it first: this caller cancels its job.
    if (!run->batch_job.empty())
      return Status::FailedPrecondition("run " + id + " is already submitted as batch job " + run->batch_job);
    c->exec("UPDATE runs SET batch_job = $2, batch_marker = '' WHERE id = $1", PgParams().text(id).text(batch_job));
    pg_notify_change(*c, id);
    txn.commit();
  } catch (const PgError& e) {
    return to_status(e, "set_batch_job " + id);
  }
  return Status::Ok();
}

Status PgStore::start_batch_run(const std::string& id, const std::string& job, bool array_task, RunRecord* started) {
  if (closed_) return closed_error();
  try {
    auto c = pool_.lease();
    PgTransaction txn(*c);
    auto run = lock_batch_run(*c, id);
    if (!run) return not_found(id);
    if (!batch_job_lists(run->batch_job, job)) return other_job(id, run->batch_job, job);
    const bool restart = run->state == RunState::kRunning && !array_task;
    if (run->state == RunState::kQueued || restart) {
      if (restart) delete_attempt_results(*c, id);
      // writer_generation = 0 retires the writer of an earlier attempt, wherever it runs.
      c->exec(std::string("UPDATE runs SET state = 2, start_time = fsdyn_now_us(), end_time = 0, attempt = attempt + 1, ") +
                  kResetProgress + ", " + kNoLease + " WHERE id = $1",
              PgParams().text(id));
      pg_notify_change(*c, id);
    } else if (!(run->state == RunState::kRunning && array_task)) {
      return wrong_state(id, run->state, "its batch job has nothing to run");
    }
    std::optional<RunRecord> after = load_pg_run(*c, id);
    txn.commit();
    if (started && after) *started = std::move(*after);
  } catch (const PgError& e) {
    return to_status(e, "start_batch_run " + id);
  }
  return Status::Ok();
}

Status PgStore::finish_batch_run(const std::string& id, const std::string& job, RunState state, const RunError& error,
                                 const std::string& summary, const std::string& marker) {
  if (!is_terminal(state)) return not_terminal(state);
  if (closed_) return closed_error();
  drain_writes_of(id);  // the attempt's samples commit before its end
  try {
    auto c = pool_.lease();
    PgTransaction txn(*c);
    auto run = lock_batch_run(*c, id);
    if (!run) return not_found(id);
    if (!batch_job_lists(run->batch_job, job)) return other_job(id, run->batch_job, job);
    if (run->state != RunState::kRunning && run->state != RunState::kCancelling)
      return wrong_state(id, run->state, "only a RUNNING or CANCELLING run can be finished");
    pg_write_end(*c, id, state, error, summary);
    c->exec("UPDATE runs SET batch_marker = $2 WHERE id = $1", PgParams().text(id).text(marker));
    c->exec("DELETE FROM sweep_points WHERE run_id = $1", PgParams().text(id));
    pg_notify_change(*c, id);
    txn.commit();
  } catch (const PgError& e) {
    return to_status(e, "finish_batch_run " + id);
  }
  forget_writer(id);
  return Status::Ok();
}

Status PgStore::end_batch_run(const std::string& id, RunState state, const RunError& error, const std::string& note) {
  if (!is_terminal(state)) return not_terminal(state);
  if (closed_) return closed_error();
  try {
    auto c = pool_.lease();
    PgTransaction txn(*c);
    auto run = lock_batch_run(*c, id);
    if (!run) return not_found(id);
    if (is_terminal(run->state)) return wrong_state(id, run->state, "it has ended already");
    const std::string metadata = encode_string_map(error.metadata);
    c->exec(std::string("UPDATE runs SET state = $2::smallint, end_time = fsdyn_now_us(), error_code = $3::integer, "
                        "error_reason = $4, error_message = $5, error_metadata = $6, note = $7, ") +
                kNoLease + " WHERE id = $1",
            PgParams().text(id).i64(static_cast<int64_t>(state)).i64(error.code).text(error.reason).text(error.message)
                .bytes(metadata).text(note));
    c->exec("DELETE FROM sweep_points WHERE run_id = $1", PgParams().text(id));
    pg_notify_change(*c, id);
    txn.commit();
  } catch (const PgError& e) {
    return to_status(e, "end_batch_run " + id);
  }
  forget_writer(id);
  return Status::Ok();
}

Status PgStore::requeue_batch_run(const std::string& id, bool keep_job, const std::string& note) {
  if (closed_) return closed_error();
  try {
    auto c = pool_.lease();
    PgTransaction txn(*c);
    auto run = lock_batch_run(*c, id);
    if (!run) return not_found(id);
    if (run->state != RunState::kQueued && run->state != RunState::kRunning)
      return wrong_state(id, run->state, "only a QUEUED or RUNNING run can be requeued");
    delete_attempt_results(*c, id);
    c->exec(std::string("UPDATE runs SET state = 1, start_time = 0, ") + kResetProgress + ", " + kNoLease +
                ", note = $2, batch_job = CASE WHEN $3::boolean THEN batch_job ELSE '' END WHERE id = $1",
            PgParams().text(id).text(note).text(keep_job ? "true" : "false"));
    pg_notify_change(*c, id);
    txn.commit();
  } catch (const PgError& e) {
    return to_status(e, "requeue_batch_run " + id);
  }
  forget_writer(id);
  return Status::Ok();
}

Status PgStore::put_sweep_point(const std::string& id, int64_t point, const std::string& row, int64_t* stored) {
  if (stored) *stored = 0;
  if (closed_) return closed_error();
  try {
    auto c = pool_.lease();
    PgTransaction txn(*c);
    // The row lock orders the array's tasks: the count below includes every point committed before this
    // one, so exactly one task sees the last point stored and gathers the sweep.
    auto run = lock_batch_run(*c, id);
    if (!run) return not_found(id);
    if (run->state != RunState::kRunning) return wrong_state(id, run->state, "sweep points are stored while RUNNING");
    c->exec("INSERT INTO sweep_points(run_id, point, row) VALUES($1, $2::bigint, $3) "
            "ON CONFLICT (run_id, point) DO UPDATE SET row = EXCLUDED.row",
            PgParams().text(id).i64(point).bytes(row));
    const int64_t count = c->exec("SELECT count(*) FROM sweep_points WHERE run_id = $1", PgParams().text(id)).i64(0, 0);
    txn.commit();
    if (stored) *stored = count;
  } catch (const PgError& e) {
    return to_status(e, "put_sweep_point " + id);
  }
  return Status::Ok();
}

std::vector<std::pair<int64_t, std::string>> PgStore::sweep_points(const std::string& id) {
  std::vector<std::pair<int64_t, std::string>> out;
  try {
    auto c = pool_.lease();
    PgResult r = c->exec("SELECT point, row FROM sweep_points WHERE run_id = $1 ORDER BY point", PgParams().text(id));
    for (int i = 0; i < r.rows(); ++i) out.emplace_back(r.i64(i, 0), r.text(i, 1));
  } catch (const PgError& e) {
    log_batch_error("sweep_points " + id, e);
    out.clear();
  }
  return out;
}

}  // namespace fsdyn::storage::detail
