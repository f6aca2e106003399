// Store is fsdyn's persistent state: runs (spec, state, queue position, progress, outcome), their channels and
// their time histories, in one SQLite database (docs/design.md "Storage"; docs/reference/service-conventions.md section 3), or
// in PostgreSQL, which several fsdynd front-ends share (Store::open_url; docs/storage.md "PostgreSQL").
//
// Writes go through one writer thread in short batched transactions (WAL, synchronous=NORMAL, prepared
// statements); reads use their own connections with busy_timeout, so readers never block the writer for long.
// Time histories are stored as chunks: one row per (run, channel, chunk) holding packed little-endian float64
// arrays of times and values, indexed by (run, channel, t_begin) for time-range reads, and numbered by a
// per-run sequence number (seq) that result streams resume from.
//
// Invariants: a run's chunk seq numbers are assigned at commit, strictly increasing per run and never reused
// (they survive requeues and new attempts); every committed chunk stays readable until its run is deleted or
// restarted (begin_results / requeue_run); a caller that waited for a write sees it in every later read.
// Thread safety: every method may be called from any thread concurrently. Storage knows nothing of gRPC or
// protobuf: a run's spec and summary are opaque bytes here. Schema, writer thread and durability:
// docs/storage.md.
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "base/status.h"
#include "base/status_or.h"

namespace fsdyn::storage {

// Same numbers as fsdyn.v1.Run.State.
enum class RunState { kQueued = 1, kRunning = 2, kCancelling = 3, kSucceeded = 4, kFailed = 5, kCancelled = 6 };
bool is_terminal(RunState s);
const char* to_string(RunState s);  // "QUEUED", ...

// Result of a fallible storage call: the one Status of every layer (base/status.h). kResourceExhausted
// from storage means the database is full (SQLITE_FULL: the disk, or StoreOptions::max_bytes).
using Status = fsdyn::Status;
template <typename T>
using StatusOr = fsdyn::StatusOr<T>;

// Microseconds since the Unix epoch; 0 = unset.
using Micros = int64_t;

struct Progress {
  double sim_time = 0;   // s
  double fraction = 0;   // [0, 1]
  int64_t step = 0;
  double eta_seconds = -1;  // < 0: unknown
  Micros update_time = 0;
};

struct RunError {
  int code = 0;               // gRPC canonical code number (0 = none)
  std::string reason;         // UPPER_SNAKE_CASE, e.g. SOLVER_DIVERGED
  std::string message;
  std::map<std::string, std::string> metadata;  // e.g. step, time
};

struct RunRecord {
  std::string id;
  std::string kind;        // "rig", "slosh", ...
  std::string title;
  std::string spec;        // serialized fsdyn.v1.RunSpec (opaque here)
  std::string request_id;  // empty if none
  // Hash of the request that made the run (server-computed; empty = not recorded), stored with request_id so
  // that a retry with the same request_id and another payload can be told from a true retry. Cleared with
  // request_id by prune_request_ids.
  std::string request_hash;
  std::string owner;
  std::map<std::string, std::string> labels;
  int priority = 0;
  RunState state = RunState::kQueued;
  Micros create_time = 0, start_time = 0, end_time = 0;
  int64_t max_wall_time_ms = 0;  // 0 = server default
  int attempt = 0;               // incremented by claim_next_run
  Progress progress;
  RunError error;
  std::string summary;  // serialized summary (opaque here)
  int64_t last_seq = 0; // highest committed chunk seq
  std::string note;     // e.g. "requeued after restart (was RUNNING)"
  // Batch execution (docs/operations.md "Cluster"): the scheduler's job that runs this attempt ("1234"; the
  // array jobs of a split sweep "1234,1240"), empty when the run is not (yet) submitted to one; and the
  // completion marker its worker wrote as it ended the run ("SUCCEEDED by job 1234"), empty when none did.
  std::string batch_job;
  std::string batch_marker;
};

struct ChannelRecord {
  std::string name;
  std::string unit;
  std::string description;
  int64_t samples = 0;
};

// One stored chunk of one channel.
struct Chunk {
  int64_t seq = 0;
  int channel_index = 0;  // position in the run's declared channels
  std::vector<double> t;
  std::vector<double> v;
};

// Where a page of ListRuns starts: the sort key of the last run of the page before (keyset paging). Rows
// strictly after it in the query's order are returned, so a page never repeats or skips a run when runs are
// added or deleted between pages (an offset would shift).
struct RunCursor {
  int priority = 0;       // used by Order::kPriorityDesc only
  Micros create_time = 0;
  std::string id;
};

// ListRuns query. Every field is an AND-ed filter; empty/unset = no filter.
struct RunQuery {
  std::optional<std::string> kind;
  std::optional<std::string> owner;             // runs of this owner only (per-user isolation)
  std::optional<std::string> request_id;        // the run created with this request_id (at most one)
  std::vector<RunState> states;                 // any of
  std::map<std::string, std::string> labels;    // all must match exactly
  std::optional<Micros> created_after;          // create_time > value
  std::optional<Micros> created_before;         // create_time < value
  std::optional<int> min_priority;
  enum class Order { kCreateTimeDesc, kCreateTimeAsc, kPriorityDesc } order = Order::kCreateTimeDesc;
  int limit = 50;
  int64_t offset = 0;   // rows to skip (after `after`, when set)
  // Keyset paging: only rows after this one in `order` (the server's opaque page token encodes it). Does
  // not change RunPage::total, which counts every row matching the filters.
  std::optional<RunCursor> after;
};

struct RunPage {
  std::vector<RunRecord> runs;
  int64_t total = 0;  // rows matching the filter
};

struct StoreOptions {
  int chunk_samples = 8192;                          // samples per channel before a chunk is cut (64 KiB)
  std::chrono::milliseconds flush_interval{100};     // a partial chunk older than this is committed
  // The first chunk of each RunWriter is cut after this many rows (0 = no special first chunk), so that a
  // watcher sees a run's first sample at once instead of after flush_interval (issue 2 "Speed": CreateRun to
  // first streamed sample <= 20 ms). Costs one short chunk per channel and run.
  int first_chunk_samples = 1;
  std::chrono::milliseconds busy_timeout{5000};
  // Result bytes queued for the writer thread above which RunWriter::append_row blocks (backpressure), so a
  // solver faster than the disk cannot grow memory without bound.
  int64_t max_queued_bytes = 64 << 20;
  // Check run by open: kQuick = PRAGMA quick_check (O(size), skips index/table cross-checks; default),
  // kFull = PRAGMA integrity_check, kNone = none (benchmarks). A failed check refuses the open (DataLoss).
  enum class OpenCheck { kNone, kQuick, kFull } open_check = OpenCheck::kQuick;
  // Size cap of the database file (PRAGMA max_page_count on the write connection), 0 = none. A write that
  // would grow the file past it fails with ResourceExhausted, as a full disk does; the run whose samples it
  // carried sees it in RunWriter::status() (docs/operations.md "Full disk").
  int64_t max_bytes = 0;
  // Idle read connections that keep their page caches (up to 2 MiB each). A connection returned when this
  // many are idle stays open (reopening costs the schema read on every read of a busy server) but has its
  // cache released, so SQLite's memory stays bounded however many streams were open at the peak (issue 8
  // "resident memory stable").
  int max_idle_readers = 8;
  // PostgreSQL only: how long a claimed run stays its claimer's without a heartbeat (renewed every third of
  // it). A front-end that dies (SIGKILL, lost host) has its running runs requeued by another after this long;
  // a slow heartbeat must not be mistaken for a death, hence seconds, not milliseconds. The URL parameter
  // fsdyn_lease_ms sets it too (Store::open_url).
  std::chrono::milliseconds lease_duration{30000};
};

class RunWriter;

class Store {
 public:
  // Opens (creating if needed) the database at path, applies pending numbered migrations, checks it.
  // ":memory:" is not supported (readers need their own connections); use a temporary file in tests.
  // On failure returns nullptr and *status says why: InvalidArgument (bad options), FailedPrecondition
  // (schema newer than this build: "schema version N is newer than the newest this fsdyn knows (M)"),
  // DataLoss (integrity check failed), Internal (cannot open, migration failed; the message names the file).
  static std::unique_ptr<Store> open(const std::string& path, const StoreOptions& options, Status* status);
  // Opens the store a URL names: "postgresql://..." or "postgres://..." (a libpq connection URI; the
  // parameters that start with fsdyn_ are fsdyn's own and are removed before libpq sees the URI:
  // fsdyn_lease_ms = StoreOptions::lease_duration), "sqlite:PATH", or a plain file path (SQLite, as open).
  // The same contracts and errors as open; a PostgreSQL server that cannot be reached is Unavailable.
  static std::unique_ptr<Store> open_url(const std::string& url, const StoreOptions& options, Status* status);
  virtual ~Store() = default;

  // --- runs ---
  // Inserts `run` (state QUEUED, id and create_time set by the caller). If run.request_id is non-empty and a
  // run with that request_id exists, nothing is inserted, *existing is set to that run, and Ok is returned
  // (otherwise *existing is reset). The stored state is QUEUED whatever run.state says; create_time 0 means
  // now. InvalidArgument if id or kind is empty; AlreadyExists if the id is taken by another request.
  // existing may be null.
  virtual Status insert_run(const RunRecord& run, std::optional<RunRecord>* existing) = 0;
  // The run, NotFound when there is none, or the storage fault (Internal, Unavailable): a fault is never
  // reported as NotFound.
  virtual StatusOr<RunRecord> get_run(const std::string& id) = 0;
  virtual RunPage list_runs(const RunQuery& query) = 0;
  // Forgets the request ids (and request hashes) of runs created before `created_before`: a later CreateRun
  // with such an id makes a new run. The runs themselves stay. Returns how many ids were forgotten.
  // (Request-id retention, docs/operations.md "Retries".) The default answers Unimplemented.
  virtual StatusOr<int64_t> prune_request_ids(Micros created_before);
  // Deletes the run and all its channels and chunks. NotFound if absent; FailedPrecondition if RUNNING.
  virtual Status delete_run(const std::string& id) = 0;

  // --- queue ---
  // Atomically takes the QUEUED run with the highest priority, oldest first, and marks it RUNNING with
  // start_time = now and attempt + 1, skipping runs whose owner is in skip_owners (owners at their limit of
  // running runs) and runs submitted to a batch job (their job's worker starts them). nullopt when no run
  // qualifies.
  virtual std::optional<RunRecord> claim_next_run(const std::vector<std::string>& skip_owners) = 0;
  std::optional<RunRecord> claim_next_run() { return claim_next_run(std::vector<std::string>{}); }
  // At start-up: every run left RUNNING by a previous process (and not by a batch job, which runs on without
  // the server: batch_job set) is put back to QUEUED (its stored chunks are
  // kept until the next attempt's begin_results, progress is cleared, note = "requeued after restart (was
  // RUNNING)"). Returns those ids. A run left CANCELLING is not rerun: it becomes CANCELLED (note "cancelled at
  // restart (was CANCELLING)", error code 1 reason CANCELLED); its ids go to *cancelled when given.
  virtual std::vector<std::string> requeue_interrupted_runs(std::vector<std::string>* cancelled = nullptr) = 0;
  // Puts one RUNNING run back in the queue (graceful shutdown): its partial results are deleted, it starts
  // afresh next time (last_seq is kept: seq numbers are never reused). NotFound if absent; FailedPrecondition
  // unless RUNNING (a CANCELLING run must be finished as CANCELLED instead).
  virtual Status requeue_run(const std::string& id, const std::string& note) = 0;
  // QUEUED -> CANCELLED at once (end_time = now, error code 1 reason CANCELLED); RUNNING -> CANCELLING (the
  // worker then finishes it as CANCELLED); CANCELLING/CANCELLED -> no-op; SUCCEEDED/FAILED ->
  // FailedPrecondition; NotFound if absent. *after (may be null) receives the run as it is afterwards.
  virtual Status request_cancel(const std::string& id, RunRecord* after) = 0;
  virtual int64_t queued_count() = 0;

  // --- results of one running run ---
  // Starts writing results of a RUNNING (or CANCELLING) run: declares its channels (replacing any earlier
  // declaration and the chunks of an earlier attempt) and returns a writer. Waits for the commit. One writer
  // per run at a time: a second begin_results retires the first writer (its later samples are dropped), as do
  // finish_run, requeue_run and delete_run. Returns nullptr and sets *status (when given) on failure:
  // NotFound, FailedPrecondition (not RUNNING/CANCELLING), InvalidArgument (no channels, empty or duplicate
  // channel names: the message names channels[i].name).
  virtual std::unique_ptr<RunWriter> begin_results(const std::string& id, const std::vector<ChannelRecord>& channels,
                                                   Status* status = nullptr) = 0;
  // Records the progress of a RUNNING/CANCELLING run (ignored otherwise). Does not wait; updates queued for
  // the same run are coalesced, the newest wins.
  virtual void update_progress(const std::string& id, const Progress& progress) = 0;
  // Ends the run: state (SUCCEEDED, FAILED or CANCELLED), error, summary, end_time = now. Flushes its writer
  // first if one is open (its samples commit before the state change). Allowed from RUNNING and CANCELLING
  // (a CANCELLING run that completed anyway may end SUCCEEDED); NotFound if absent, FailedPrecondition from
  // any other state, InvalidArgument if state is not terminal.
  virtual Status finish_run(const std::string& id, RunState state, const RunError& error, const std::string& summary) = 0;

  // --- reads ---
  virtual std::vector<ChannelRecord> channels(const std::string& id) = 0;
  // The channels of several runs at once (one ListRuns page): id -> channels, runs without channels absent.
  // The default calls channels() once per id; a backend overrides it with one query.
  virtual std::map<std::string, std::vector<ChannelRecord>> channels_of(const std::vector<std::string>& ids);
  // Chunks with seq > after_seq in seq order, at most max_samples samples in total (at least one chunk when
  // any exists). channel_filter: indexes to include, empty = all. Unknown run: empty.
  virtual std::vector<Chunk> read_chunks(const std::string& id, int64_t after_seq, const std::vector<int>& channel_filter,
                                         int64_t max_samples) = 0;
  // All samples of one channel with t0 <= t <= t1, in time order, concatenated from its chunks. Reads only
  // the chunks that overlap [t0, t1]. NotFound (unknown run or channel index), InvalidArgument (t0 > t1 or
  // NaN bound), DataLoss (a stored chunk is malformed).
  virtual Status read_series(const std::string& id, int channel_index, double t0, double t1, std::vector<double>* t,
                             std::vector<double>* v) = 0;
  // Blocks until the run has a committed chunk with seq > after_seq, the run changes state (from its state at
  // the call), or the deadline passes; returns at once if the run is already terminal or has such a chunk.
  // Returns the run's last_seq at wake-up, -1 if the run does not exist (or was deleted meanwhile).
  virtual int64_t wait_for_change(const std::string& id, int64_t after_seq, std::chrono::steady_clock::time_point deadline) = 0;

  // --- batch execution (runs executed by a cluster scheduler's jobs; docs/operations.md "Cluster") ---
  // Default implementations answer FailedPrecondition / nothing, for stores that do not support it.
  // QUEUED runs with no batch job, in queue order (priority desc, oldest first), at most `limit`.
  virtual std::vector<RunRecord> unsubmitted_runs(int limit);
  // Runs with a batch job that are not terminal (QUEUED and submitted, RUNNING, CANCELLING), oldest first.
  virtual std::vector<RunRecord> live_batch_runs();
  // Records the job that will run a QUEUED run with none. FailedPrecondition otherwise (e.g. cancelled
  // meanwhile: the caller cancels the job it submitted).
  virtual Status set_batch_job(const std::string& id, const std::string& batch_job);
  // The worker's start: a QUEUED run whose batch_job lists `job` becomes RUNNING (start_time = now, attempt +
  // 1). A RUNNING run of that job is restarted as a new attempt (the scheduler requeued the job itself),
  // unless array_task (the array's other tasks started it). FailedPrecondition in any other case (cancelled,
  // finished, or another job's run). *started (may be null) receives the run afterwards.
  virtual Status start_batch_run(const std::string& id, const std::string& job, bool array_task, RunRecord* started);
  // The worker's end: finish_run fenced by the job (FailedPrecondition unless batch_job lists `job`), and
  // batch_marker = marker in the same transaction.
  virtual Status finish_batch_run(const std::string& id, const std::string& job, RunState state,
                                  const RunError& error, const std::string& summary, const std::string& marker);
  // The server's end of a run whose job ended without its worker's marker: from QUEUED, RUNNING or
  // CANCELLING to `state` (terminal) with error and note. FailedPrecondition when already terminal.
  virtual Status end_batch_run(const std::string& id, RunState state, const RunError& error, const std::string& note);
  // Back to QUEUED for a new attempt (the job was preempted, or its worker was told to stop), from QUEUED or
  // RUNNING only (a CANCELLING run is ended CANCELLED instead, not rerun). Results of the attempt and its sweep points are deleted; batch_job is cleared unless keep_job (the scheduler runs
  // the same job again). NotFound, or FailedPrecondition from any other state.
  virtual Status requeue_batch_run(const std::string& id, bool keep_job, const std::string& note);
  // One point of a sweep run as an array job: stores (or replaces) its row; *stored = points stored for the
  // run afterwards, so that the task that stores the last one gathers them. FailedPrecondition unless the
  // run is RUNNING.
  virtual Status put_sweep_point(const std::string& id, int64_t point, const std::string& row, int64_t* stored);
  // The stored points of a run, by point number.
  virtual std::vector<std::pair<int64_t, std::string>> sweep_points(const std::string& id);

  // PRAGMA integrity_check result: "ok" when healthy.
  virtual std::string integrity_check() = 0;
  // Flushes all pending writes and stops the writer thread; further writes fail. Called by the destructor.
  // PostgreSQL: also gives up the leases of the runs this store claimed (a closed store runs nothing).
  virtual void close() = 0;

  // Sets the function called (from a storage thread) with the id of a run that this store claimed when the
  // run must stop for a reason that arrived through the database rather than this process: another
  // front-end cancelled it (state CANCELLING), or this store lost its lease on it. The executor raises the
  // run's stop flag. SQLite: never called (one process owns the file, and a cancel reaches the executor
  // in-process).
  virtual void set_stop_listener(std::function<void(const std::string& run_id)> listener) { (void)listener; }
};

// Appends samples of one run, row by row, batching them per channel into chunks committed by the store's
// writer thread. Not thread-safe: one thread (the run's worker) uses it.
class RunWriter {
 public:
  virtual ~RunWriter() = default;
  // One sample of every channel at time t (values in channel order). t must not decrease. count should equal
  // the number of declared channels: extra values are ignored, missing ones are stored as NaN. May block
  // while the writer thread is behind by more than StoreOptions::max_queued_bytes.
  virtual void append_row(double t, const double* values, int count) = 0;
  // Cuts partial chunks and hands them to the writer thread; if wait, returns once they are committed.
  virtual void flush(bool wait) = 0;
  // Values appended so far (rows x channels), committed or not.
  virtual int64_t samples_written() const = 0;
  // Ok, or the first failure of a chunk write of this writer (e.g. ResourceExhausted when the database is
  // full): samples from that chunk on were not stored. Thread-safe.
  virtual Status status() const = 0;
};

// Bytes SQLite holds on the heap now, over every connection of the process (page caches, prepared
// statements, schema): sqlite3_memory_used(). For /metrics, so that memory growth can be told apart from the
// server's own.
int64_t sqlite_memory_bytes();

}  // namespace fsdyn::storage
