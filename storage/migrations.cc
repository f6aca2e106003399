#include "storage/migrations.h"

#include <iterator>

#include "storage/run_rows.h"

namespace fsdyn::storage::detail {
namespace {

// Version 1: runs, labels, channels and chunks. Chunk rows are rowid rows (they carry two blobs of up to
// 64 KiB, so WITHOUT ROWID would not pay, docs/reference/service-conventions.md 3.1); the small keyed tables are WITHOUT
// ROWID. chunks_time serves read_series (range scan on t_begin within one channel), chunks_seq serves
// read_chunks / streaming (seq > after_seq) and makes a seq unique per run.
constexpr const char* kV1 = R"sql(
CREATE TABLE runs(
  id TEXT PRIMARY KEY,
  kind TEXT NOT NULL,
  title TEXT NOT NULL DEFAULT '',
  spec BLOB NOT NULL,
  request_id TEXT,
  owner TEXT NOT NULL DEFAULT '',
  priority INTEGER NOT NULL DEFAULT 0,
  state INTEGER NOT NULL,
  create_time INTEGER NOT NULL,
  start_time INTEGER NOT NULL DEFAULT 0,
  end_time INTEGER NOT NULL DEFAULT 0,
  max_wall_time_ms INTEGER NOT NULL DEFAULT 0,
  attempt INTEGER NOT NULL DEFAULT 0,
  progress_sim_time REAL NOT NULL DEFAULT 0,
  progress_fraction REAL NOT NULL DEFAULT 0,
  progress_step INTEGER NOT NULL DEFAULT 0,
  progress_eta REAL NOT NULL DEFAULT -1,
  progress_update_time INTEGER NOT NULL DEFAULT 0,
  error_code INTEGER NOT NULL DEFAULT 0,
  error_reason TEXT NOT NULL DEFAULT '',
  error_message TEXT NOT NULL DEFAULT '',
  error_metadata BLOB NOT NULL DEFAULT x'',
  summary BLOB NOT NULL DEFAULT x'',
  last_seq INTEGER NOT NULL DEFAULT 0
);
CREATE UNIQUE INDEX runs_request_id ON runs(request_id) WHERE request_id IS NOT NULL;
CREATE INDEX runs_create_time ON runs(create_time, id);
CREATE TABLE run_labels(
  run_id TEXT NOT NULL REFERENCES runs(id) ON DELETE CASCADE,
  key TEXT NOT NULL,
  value TEXT NOT NULL,
  PRIMARY KEY(run_id, key)
) WITHOUT ROWID;
CREATE INDEX run_labels_kv ON run_labels(key, value);
CREATE TABLE channels(
  run_id TEXT NOT NULL REFERENCES runs(id) ON DELETE CASCADE,
  channel_index INTEGER NOT NULL,
  name TEXT NOT NULL,
  unit TEXT NOT NULL DEFAULT '',
  description TEXT NOT NULL DEFAULT '',
  samples INTEGER NOT NULL DEFAULT 0,
  PRIMARY KEY(run_id, channel_index)
) WITHOUT ROWID;
CREATE TABLE chunks(
  id INTEGER PRIMARY KEY,
  run_id TEXT NOT NULL REFERENCES runs(id) ON DELETE CASCADE,
  channel_index INTEGER NOT NULL,
  seq INTEGER NOT NULL,
  samples INTEGER NOT NULL,
  t_begin REAL NOT NULL,
  t_end REAL NOT NULL,
  t BLOB NOT NULL,
  v BLOB NOT NULL
);
CREATE INDEX chunks_time ON chunks(run_id, channel_index, t_begin);
CREATE UNIQUE INDEX chunks_seq ON chunks(run_id, seq);
)sql";

// Version 2: the note a requeue leaves on a run ("requeued after restart (was RUNNING)"), and the queue
// index that lets claim_next_run take the head of the queue (state = QUEUED, priority desc, create_time, id)
// with one index seek instead of a sort.
constexpr const char* kV2 = R"sql(
ALTER TABLE runs ADD COLUMN note TEXT NOT NULL DEFAULT '';
CREATE INDEX runs_queue ON runs(state, priority DESC, create_time, id);
)sql";

// Version 3: runs belong to their submitter (docs/operations.md "Authentication"): the owner index serves a
// user's ListRuns and the per-user counts of queued runs (owner = ?, state = ?). Runs stored before
// authentication existed keep the owner they were given ("local"), which only an admin sees.
constexpr const char* kV3 = R"sql(
CREATE INDEX runs_owner ON runs(owner, state, create_time);
)sql";

// Version 4: batch execution (docs/operations.md "Cluster"). runs.batch_job is the scheduler's job of the
// current attempt (empty = not submitted; the unsubmitted/live scans filter on it among the few QUEUED or
// RUNNING rows the runs_queue index finds); runs.batch_marker is the completion marker the worker writes as it
// ends the run. sweep_points holds the rows of a sweep run as an array job, one per point, until the task
// that stores the last one gathers them into the run's channels.
constexpr const char* kV4 = R"sql(
ALTER TABLE runs ADD COLUMN batch_job TEXT NOT NULL DEFAULT '';
ALTER TABLE runs ADD COLUMN batch_marker TEXT NOT NULL DEFAULT '';
CREATE TABLE sweep_points(
  run_id TEXT NOT NULL REFERENCES runs(id) ON DELETE CASCADE,
  point INTEGER NOT NULL,
  row BLOB NOT NULL,
  PRIMARY KEY(run_id, point)
) WITHOUT ROWID;
)sql";

// Version 5: the hash of the request that made a run, stored with its request_id, so that a request_id reused
// with another payload is refused instead of answered with the old run (docs/api.md "Retries"). Runs stored
// before have '' (not recorded): a retry of those is taken as the same request. runs_request_time serves the
// pruning of expired request ids (create_time < cutoff among runs that still have one).
constexpr const char* kV5 = R"sql(
ALTER TABLE runs ADD COLUMN request_hash TEXT NOT NULL DEFAULT '';
CREATE INDEX runs_request_time ON runs(create_time) WHERE request_id IS NOT NULL;
)sql";

constexpr Migration kMigrations[] = {
    {1, "runs, labels, channels, chunks", kV1},
    {2, "runs.note and the queue index", kV2},
    {3, "the owner index", kV3},
    {4, "batch jobs: runs.batch_job, runs.batch_marker, sweep_points", kV4},
    {5, "runs.request_hash and the request-id retention index", kV5},
};

void rollback_quietly(Db& db) { sqlite3_exec(db.raw(), "ROLLBACK", nullptr, nullptr, nullptr); }

}  // namespace

int latest_schema_version() { return kMigrations[std::size(kMigrations) - 1].version; }

int schema_version(Db& db) {
  std::string exists =
      db.query_text("SELECT count(*) FROM sqlite_master WHERE type = 'table' AND name = 'schema_migrations'");
  if (exists == "0") return 0;
  std::string v = db.query_text("SELECT max(version) FROM schema_migrations");  // "" when the table is empty
  return v.empty() ? 0 : static_cast<int>(std::stoll(v));
}

Status migrate(Db& db, int target_version) {
  if (target_version < 0) target_version = latest_schema_version();
  int current = 0;
  try {
    db.exec("BEGIN IMMEDIATE");
    db.exec(
        "CREATE TABLE IF NOT EXISTS schema_migrations(version INTEGER PRIMARY KEY, name TEXT NOT NULL, "
        "applied_time INTEGER NOT NULL)");
    current = schema_version(db);
    db.exec("COMMIT");
  } catch (const SqlError& e) {
    rollback_quietly(db);
    return to_status(e, "reading the schema version of " + db.path());
  }
  if (current > latest_schema_version()) {
    return Status::FailedPrecondition("database " + db.path() + " has schema version " + std::to_string(current) +
                                      ", newer than the newest this fsdyn knows (" +
                                      std::to_string(latest_schema_version()) +
                                      "); it was written by a newer fsdyn: upgrade, or use another --db");
  }
  for (const Migration& m : kMigrations) {
    if (m.version <= current || m.version > target_version) continue;
    try {
      db.exec("BEGIN IMMEDIATE");
      // Another process may have applied it between our read and this transaction.
      auto done = db.use("SELECT 1 FROM schema_migrations WHERE version = ?");
      done->bind(1, m.version);
      bool applied = done->step();
      done->reset();
      if (!applied) {
        db.exec(m.sql);
        auto rec = db.use("INSERT INTO schema_migrations(version, name, applied_time) VALUES(?, ?, ?)");
        rec->bind(1, m.version).bind(2, std::string_view(m.name)).bind(3, now_micros());
        rec->run();
      }
      db.exec("COMMIT");
    } catch (const SqlError& e) {
      rollback_quietly(db);
      return to_status(e, "schema migration " + std::to_string(m.version) + " (" + m.name + ") of " + db.path());
    }
  }
  return Status::Ok();
}

}  // namespace fsdyn::storage::detail
