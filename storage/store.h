// Store is fsdyn's persistent state: runs (spec, state, queue position, progress, outcome), their channels and
// their time histories, in one SQLite database (docs/design.md "Storage"; service-conventions.md section 3).
//
// Writes go through one writer thread in short batched transactions (WAL, synchronous=NORMAL, prepared
// statements); reads use their own connections with busy_timeout, so readers never block the writer for long.
// Time histories are stored as chunks: one row per (run, channel, chunk) holding packed little-endian float64
// arrays of times and values, indexed by (run, channel, t_begin) for time-range reads, and numbered by a
// per-run sequence number (seq) that result streams resume from.
//
// Thread safety: every method may be called from any thread concurrently. Storage knows nothing of gRPC or
// protobuf: a run's spec and summary are opaque bytes here.
#pragma once

#include <chrono>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace fsdyn::storage {

// Same numbers as fsdyn.v1.Run.State.
enum class RunState { kQueued = 1, kRunning = 2, kCancelling = 3, kSucceeded = 4, kFailed = 5, kCancelled = 6 };
bool is_terminal(RunState s);
const char* to_string(RunState s);  // "QUEUED", ...

// Result of a fallible storage call. code follows the gRPC canonical codes by name.
struct Status {
  enum class Code { kOk, kNotFound, kAlreadyExists, kFailedPrecondition, kInvalidArgument, kDataLoss, kInternal };
  Code code = Code::kOk;
  std::string message;
  bool ok() const { return code == Code::kOk; }
  static Status Ok() { return {}; }
  static Status NotFound(std::string m) { return {Code::kNotFound, std::move(m)}; }
  static Status FailedPrecondition(std::string m) { return {Code::kFailedPrecondition, std::move(m)}; }
  static Status InvalidArgument(std::string m) { return {Code::kInvalidArgument, std::move(m)}; }
  static Status DataLoss(std::string m) { return {Code::kDataLoss, std::move(m)}; }
  static Status Internal(std::string m) { return {Code::kInternal, std::move(m)}; }
};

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

// ListRuns query. Every field is an AND-ed filter; empty/unset = no filter.
struct RunQuery {
  std::optional<std::string> kind;
  std::vector<RunState> states;                 // any of
  std::map<std::string, std::string> labels;    // all must match exactly
  std::optional<Micros> created_after;          // create_time > value
  std::optional<Micros> created_before;         // create_time < value
  std::optional<int> min_priority;
  enum class Order { kCreateTimeDesc, kCreateTimeAsc, kPriorityDesc } order = Order::kCreateTimeDesc;
  int limit = 50;
  int64_t offset = 0;   // rows to skip (the server's opaque page token encodes it)
};

struct RunPage {
  std::vector<RunRecord> runs;
  int64_t total = 0;  // rows matching the filter
};

struct StoreOptions {
  int chunk_samples = 8192;                          // samples per channel before a chunk is cut
  std::chrono::milliseconds flush_interval{100};     // a partial chunk older than this is committed
  std::chrono::milliseconds busy_timeout{5000};
};

class RunWriter;

class Store {
 public:
  // Opens (creating if needed) the database at path, applies pending numbered migrations, checks it.
  // ":memory:" is not supported (readers need their own connections); use a temporary file in tests.
  static std::unique_ptr<Store> open(const std::string& path, const StoreOptions& options, Status* status);
  virtual ~Store() = default;

  // --- runs ---
  // Inserts `run` (state QUEUED, id and create_time set by the caller). If run.request_id is non-empty and a
  // run with that request_id exists, nothing is inserted, *existing is set to that run, and Ok is returned.
  virtual Status insert_run(const RunRecord& run, std::optional<RunRecord>* existing) = 0;
  virtual std::optional<RunRecord> get_run(const std::string& id) = 0;
  virtual RunPage list_runs(const RunQuery& query) = 0;
  // Deletes the run and all its channels and chunks. NotFound if absent; FailedPrecondition if RUNNING.
  virtual Status delete_run(const std::string& id) = 0;

  // --- queue ---
  // Atomically takes the QUEUED run with the highest priority, oldest first, and marks it RUNNING with
  // start_time = now and attempt + 1. nullopt when the queue is empty.
  virtual std::optional<RunRecord> claim_next_run() = 0;
  // At start-up: every run left RUNNING or CANCELLING by a previous process is put back to QUEUED (its stored
  // chunks are kept, a note says so). Returns the ids.
  virtual std::vector<std::string> requeue_interrupted_runs() = 0;
  // Puts one RUNNING run back in the queue (graceful shutdown): its partial results are deleted, it starts
  // afresh next time.
  virtual Status requeue_run(const std::string& id, const std::string& note) = 0;
  // QUEUED -> CANCELLED at once; RUNNING -> CANCELLING (the worker then finishes it as CANCELLED);
  // CANCELLING/CANCELLED -> no-op; SUCCEEDED/FAILED -> FailedPrecondition.
  virtual Status request_cancel(const std::string& id, RunRecord* after) = 0;
  virtual int64_t queued_count() = 0;

  // --- results of one running run ---
  // Starts writing results of a RUNNING run: declares its channels (replacing any earlier declaration and the
  // chunks of an earlier attempt) and returns a writer. One writer per run at a time.
  virtual std::unique_ptr<RunWriter> begin_results(const std::string& id, const std::vector<ChannelRecord>& channels) = 0;
  virtual void update_progress(const std::string& id, const Progress& progress) = 0;
  // Ends the run: state (SUCCEEDED, FAILED or CANCELLED), error, summary, end_time = now. Flushes its writer
  // first if one is open.
  virtual Status finish_run(const std::string& id, RunState state, const RunError& error, const std::string& summary) = 0;

  // --- reads ---
  virtual std::vector<ChannelRecord> channels(const std::string& id) = 0;
  // Chunks with seq > after_seq in seq order, at most max_samples samples in total (at least one chunk when
  // any exists). channel_filter: indexes to include, empty = all.
  virtual std::vector<Chunk> read_chunks(const std::string& id, int64_t after_seq, const std::vector<int>& channel_filter,
                                         int64_t max_samples) = 0;
  // All samples of one channel with t0 <= t <= t1, in time order, concatenated from its chunks.
  virtual Status read_series(const std::string& id, int channel_index, double t0, double t1, std::vector<double>* t,
                             std::vector<double>* v) = 0;
  // Blocks until the run has a committed chunk with seq > after_seq, the run changes state, or the deadline
  // passes. Returns the run's last_seq at wake-up.
  virtual int64_t wait_for_change(const std::string& id, int64_t after_seq, std::chrono::steady_clock::time_point deadline) = 0;

  // PRAGMA integrity_check result: "ok" when healthy.
  virtual std::string integrity_check() = 0;
  // Flushes all pending writes and stops the writer thread; further writes fail. Called by the destructor.
  virtual void close() = 0;
};

// Appends samples of one run, row by row, batching them per channel into chunks committed by the store's
// writer thread. Not thread-safe: one thread (the run's worker) uses it.
class RunWriter {
 public:
  virtual ~RunWriter() = default;
  // One sample of every channel at time t (values in channel order).
  virtual void append_row(double t, const double* values, int count) = 0;
  // Cuts partial chunks and hands them to the writer thread; if wait, returns once they are committed.
  virtual void flush(bool wait) = 0;
  virtual int64_t samples_written() const = 0;
};

}  // namespace fsdyn::storage
