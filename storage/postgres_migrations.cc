#include "storage/postgres_migrations.h"

#include <iterator>

namespace fsdyn::storage::detail {
namespace {

struct PgMigration {
  int version;
  const char* name;
  const char* sql;
};

// Version 1: runs, their labels and request ids, channels and time-history chunks: the SQLite schema
// (migrations.cc versions 1-3) in PostgreSQL types. Chunks keep the SQLite layout (one row per run, channel
// and chunk; packed little-endian float64 in two bytea columns), keyed by (run_id, seq) for streaming, with
// chunks_time for read_series. The bytea columns are STORAGE EXTERNAL: stored out of line, uncompressed
// (float64 samples do not compress, and pglz would spend CPU finding that out on every write).
// fsdyn_now_us() is the database's clock: with several front-ends, start/end times and leases come from one
// clock instead of each host's.
constexpr const char* kV1 = R"sql(
CREATE FUNCTION fsdyn_now_us() RETURNS bigint LANGUAGE sql VOLATILE AS
  $$ SELECT (extract(epoch FROM clock_timestamp()) * 1000000)::bigint $$;
CREATE TABLE runs(
  id text PRIMARY KEY,
  kind text NOT NULL,
  title text NOT NULL DEFAULT '',
  spec bytea NOT NULL,
  request_id text UNIQUE,
  owner text NOT NULL DEFAULT '',
  priority integer NOT NULL DEFAULT 0,
  state smallint NOT NULL,
  create_time bigint NOT NULL,
  start_time bigint NOT NULL DEFAULT 0,
  end_time bigint NOT NULL DEFAULT 0,
  max_wall_time_ms bigint NOT NULL DEFAULT 0,
  attempt integer NOT NULL DEFAULT 0,
  progress_sim_time float8 NOT NULL DEFAULT 0,
  progress_fraction float8 NOT NULL DEFAULT 0,
  progress_step bigint NOT NULL DEFAULT 0,
  progress_eta float8 NOT NULL DEFAULT -1,
  progress_update_time bigint NOT NULL DEFAULT 0,
  error_code integer NOT NULL DEFAULT 0,
  error_reason text NOT NULL DEFAULT '',
  error_message text NOT NULL DEFAULT '',
  error_metadata bytea NOT NULL DEFAULT '',
  summary bytea NOT NULL DEFAULT '',
  last_seq bigint NOT NULL DEFAULT 0,
  note text NOT NULL DEFAULT ''
);
CREATE INDEX runs_create_time ON runs(create_time, id);
CREATE INDEX runs_owner ON runs(owner, state, create_time);
CREATE TABLE run_labels(
  run_id text NOT NULL REFERENCES runs(id) ON DELETE CASCADE,
  key text NOT NULL,
  value text NOT NULL,
  PRIMARY KEY(run_id, key)
);
CREATE INDEX run_labels_kv ON run_labels(key, value);
CREATE TABLE channels(
  run_id text NOT NULL REFERENCES runs(id) ON DELETE CASCADE,
  channel_index integer NOT NULL,
  name text NOT NULL,
  unit text NOT NULL DEFAULT '',
  description text NOT NULL DEFAULT '',
  samples bigint NOT NULL DEFAULT 0,
  PRIMARY KEY(run_id, channel_index)
);
CREATE TABLE chunks(
  run_id text NOT NULL REFERENCES runs(id) ON DELETE CASCADE,
  seq bigint NOT NULL,
  channel_index integer NOT NULL,
  samples integer NOT NULL,
  t_begin float8 NOT NULL,
  t_end float8 NOT NULL,
  t bytea NOT NULL,
  v bytea NOT NULL,
  PRIMARY KEY(run_id, seq)
);
ALTER TABLE chunks ALTER COLUMN t SET STORAGE EXTERNAL, ALTER COLUMN v SET STORAGE EXTERNAL;
CREATE INDEX chunks_time ON chunks(run_id, channel_index, t_begin, seq);
)sql";

// Version 2: the queue of several front-ends. A claimed run carries a lease (lease_owner: the claiming
// store's instance id; lease_expires: database clock, microseconds) that its holder renews; a run whose lease
// expired is requeued by any front-end. writer_generation fences chunk writes: only the writer that the
// latest begin_results started may add chunks (0 = none). runs_queue serves the claim (state = QUEUED in
// priority DESC, create_time, id order), runs_lease the search for expired leases.
constexpr const char* kV2 = R"sql(
ALTER TABLE runs ADD COLUMN lease_owner text NOT NULL DEFAULT '',
                 ADD COLUMN lease_expires bigint NOT NULL DEFAULT 0,
                 ADD COLUMN writer_generation bigint NOT NULL DEFAULT 0;
CREATE INDEX runs_queue ON runs(priority DESC, create_time, id) WHERE state = 1;
CREATE INDEX runs_lease ON runs(lease_expires) WHERE state IN (2, 3);
CREATE SEQUENCE writer_generations;
)sql";

// Version 3: batch execution (docs/operations.md "Cluster"; SQLite's migration 4 in migrations.cc).
// runs.batch_job is the scheduler's job of the current attempt (empty = not submitted); a run with one is held
// by that job's worker, not by a front-end's lease, so the lease scans and the claim skip it.
// runs.batch_marker is the completion marker the worker writes as it ends the run. sweep_points holds the rows
// of a sweep run as an array job, one per point, until the task that stores the last one gathers them.
// runs_batch serves live_batch_runs (the few submitted, unfinished runs).
constexpr const char* kV3 = R"sql(
ALTER TABLE runs ADD COLUMN batch_job text NOT NULL DEFAULT '',
                 ADD COLUMN batch_marker text NOT NULL DEFAULT '';
CREATE TABLE sweep_points(
  run_id text NOT NULL REFERENCES runs(id) ON DELETE CASCADE,
  point bigint NOT NULL,
  row bytea NOT NULL,
  PRIMARY KEY(run_id, point)
);
CREATE INDEX runs_batch ON runs(create_time, id) WHERE state IN (1, 2, 3) AND batch_job <> '';
)sql";

// Version 4 (SQLite's 5): the hash of the request a request_id stands for, so that a reuse with another
// payload is refused (docs/api.md "Retries"); runs_request_time serves the pruning of expired request ids.
constexpr const char* kV4 = R"sql(
ALTER TABLE runs ADD COLUMN request_hash text NOT NULL DEFAULT '';
CREATE INDEX runs_request_time ON runs(create_time) WHERE request_id IS NOT NULL;
)sql";

constexpr PgMigration kMigrations[] = {
    {1, "runs, labels, request ids, channels, chunks", kV1},
    {2, "the queue: leases, writer generations, claim and lease indexes", kV2},
    {3, "batch jobs: runs.batch_job, runs.batch_marker, sweep_points", kV3},
    {4, "runs.request_hash and the request-id retention index", kV4},
};

// Any constant shared by every fsdyn: pg_advisory_xact_lock(key) serializes migrating processes.
constexpr const char* kMigrationLock = "SELECT pg_advisory_xact_lock(7450001)";

}  // namespace

int pg_latest_schema_version() { return kMigrations[std::size(kMigrations) - 1].version; }

int pg_schema_version(PgConn& c) {
  PgResult exists = c.exec("SELECT to_regclass('schema_migrations') IS NOT NULL");
  if (exists.bytes(0, 0) != std::string_view("\1", 1)) return 0;  // binary bool: one byte
  PgResult v = c.exec("SELECT coalesce(max(version), 0)::bigint FROM schema_migrations");
  return static_cast<int>(v.i64(0, 0));
}

Status pg_migrate(PgConn& c, int target_version) {
  if (target_version < 0) target_version = pg_latest_schema_version();
  for (const PgMigration& m : kMigrations) {
    if (m.version > target_version) break;
    try {
      PgTransaction txn(c);
      c.exec(kMigrationLock);
      c.exec_script(
          "CREATE TABLE IF NOT EXISTS schema_migrations(version integer PRIMARY KEY, name text NOT NULL, "
          "applied_time bigint NOT NULL)");
      const int current = pg_schema_version(c);
      if (current > pg_latest_schema_version()) {
        return Status::FailedPrecondition(
            "the PostgreSQL database has schema version " + std::to_string(current) +
            ", newer than the newest this fsdyn knows (" + std::to_string(pg_latest_schema_version()) +
            "); it was written by a newer fsdyn: upgrade, or use another --store");
      }
      if (m.version <= current) continue;  // applied (perhaps by another front-end meanwhile)
      c.exec_script(m.sql);
      c.exec("INSERT INTO schema_migrations(version, name, applied_time) "
             "VALUES($1::integer, $2, (extract(epoch FROM clock_timestamp()) * 1000000)::bigint)",
             PgParams().i64(m.version).text(m.name));
      txn.commit();
    } catch (const PgError& e) {
      return to_status(e, "schema migration " + std::to_string(m.version) + " (" + m.name + ")");
    }
  }
  return Status::Ok();
}

}  // namespace fsdyn::storage::detail
