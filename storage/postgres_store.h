// PgStore is the PostgreSQL implementation of Store (store.h), for several fsdynd front-ends (and the
// workers of other executors) sharing one database (docs/storage.md "PostgreSQL").
//
// Shape: a PgPool of connections for the synchronous calls (each a short transaction, run-row locks taken
// with SELECT ... FOR UPDATE), a PgWriteQueue for the fire-and-forget writes (chunk batches, progress), a
// PgNotifier (LISTEN fsdyn_change) that wakes wait_for_change, and a PgLeaseKeeper that heartbeats the
// leases of the runs this store claimed and requeues anyone's expired ones.
// What the SQLite store keeps in process memory goes through the database here: chunk seq numbers are
// assigned by the UPDATE of runs.last_seq that also checks the writer's generation (runs.writer_generation),
// a cancel is the run's CANCELLING state (seen by the holder's lease keeper), wake-ups are NOTIFYs.
// Invariants: those of store.h; a run this store claimed and still holds may only be finished, requeued or
// written by the attempt it claimed (a store that lost the lease gets FailedPrecondition).
// Thread safety: all public methods from any thread (store.h).
#pragma once

#include <atomic>
#include <memory>
#include <mutex>
#include <string>
#include <unordered_map>

#include "storage/postgres_conn.h"
#include "storage/postgres_lease.h"
#include "storage/postgres_notifier.h"
#include "storage/postgres_write_queue.h"
#include "storage/run_writer_impl.h"
#include "storage/store.h"

namespace fsdyn::storage::detail {

class PgStore : public Store {
 public:
  // conninfo: a libpq connection URI or key=value string (store.h Store::open_url strips fsdyn's own
  // parameters first). Connects, migrates, starts the threads; nullptr and *status on failure.
  static std::unique_ptr<Store> open(const std::string& conninfo, const StoreOptions& options, Status* status);
  ~PgStore() override;

  Status insert_run(const RunRecord& run, std::optional<RunRecord>* existing) override;
  StatusOr<RunRecord> get_run(const std::string& id) override;
  RunPage list_runs(const RunQuery& query) override;
  Status delete_run(const std::string& id) override;
  StatusOr<int64_t> prune_request_ids(Micros created_before) override;

  std::optional<RunRecord> claim_next_run(const std::vector<std::string>& skip_owners) override;
  using Store::claim_next_run;
  std::vector<std::string> requeue_interrupted_runs(std::vector<std::string>* cancelled) override;
  Status requeue_run(const std::string& id, const std::string& note) override;
  Status request_cancel(const std::string& id, RunRecord* after) override;
  int64_t queued_count() override;

  std::unique_ptr<RunWriter> begin_results(const std::string& id, const std::vector<ChannelRecord>& channels,
                                           Status* status) override;
  void update_progress(const std::string& id, const Progress& progress) override;
  Status finish_run(const std::string& id, RunState state, const RunError& error, const std::string& summary) override;

  std::vector<ChannelRecord> channels(const std::string& id) override;
  std::vector<Chunk> read_chunks(const std::string& id, int64_t after_seq, const std::vector<int>& channel_filter,
                                 int64_t max_samples) override;
  Status read_series(const std::string& id, int channel_index, double t0, double t1, std::vector<double>* t,
                     std::vector<double>* v) override;
  int64_t wait_for_change(const std::string& id, int64_t after_seq,
                          std::chrono::steady_clock::time_point deadline) override;

  // Batch execution (store.h; postgres_batch.cc): the same contracts as SQLite's. A run with a batch job is
  // held by the job's worker, not by a lease: writes are fenced by the job id instead.
  std::vector<RunRecord> unsubmitted_runs(int limit) override;
  std::vector<RunRecord> live_batch_runs() override;
  Status set_batch_job(const std::string& id, const std::string& batch_job) override;
  Status start_batch_run(const std::string& id, const std::string& job, bool array_task, RunRecord* started) override;
  Status finish_batch_run(const std::string& id, const std::string& job, RunState state, const RunError& error,
                          const std::string& summary, const std::string& marker) override;
  Status end_batch_run(const std::string& id, RunState state, const RunError& error, const std::string& note) override;
  Status requeue_batch_run(const std::string& id, bool keep_job, const std::string& note) override;
  Status put_sweep_point(const std::string& id, int64_t point, const std::string& row, int64_t* stored) override;
  std::vector<std::pair<int64_t, std::string>> sweep_points(const std::string& id) override;

  std::string integrity_check() override;
  void close() override;
  void set_stop_listener(std::function<void(const std::string&)> listener) override;

 private:
  PgStore(std::string conninfo, const StoreOptions& options);
  // The locked row's state (and attempt) for a state-changing call, with the lease fence: NotFound when
  // absent; FailedPrecondition when this store claimed the run but the row is another attempt now.
  StatusOr<RunState> lock_run(PgConn& c, const std::string& id);
  // Cuts the partial chunk of the run's open writer, then waits until the background writer committed
  // everything queued so far (its chunks and progress commit before a state change, as in SQLite).
  void drain_writes_of(const std::string& id);
  void flush_stale_writers();  // background writer tick
  void forget_writer(const std::string& id);
  std::optional<std::pair<RunState, int64_t>> state_and_seq(const std::string& id);

  const StoreOptions options_;
  PgPool pool_;
  std::shared_ptr<PgWriteQueue> queue_;
  std::unique_ptr<PgNotifier> notifier_;
  std::unique_ptr<PgLeaseKeeper> leases_;
  std::once_flag close_once_;
  std::atomic<bool> closed_{false};  // writes after close() are refused, as SQLite's closed queue does
  Status closed_error() const { return Status::FailedPrecondition("store is closed"); }

  std::mutex writers_mu_;  // guards writers_
  std::unordered_map<std::string, std::weak_ptr<WriterBuffer>> writers_;

  std::mutex progress_mu_;  // guards pending_progress_
  std::unordered_map<std::string, Progress> pending_progress_;
};

// The PostgreSQL RunWriter: WriterBuffer rows cut into chunk batches for the PgWriteQueue. Each batch takes
// its seq numbers from the UPDATE of runs.last_seq that also checks writer_generation, so a retired writer's
// chunks are dropped in the database, whichever process wrote them.
class PgRunWriter : public RunWriter {
 public:
  PgRunWriter(std::shared_ptr<PgWriteQueue> queue, std::shared_ptr<WriterBuffer> buffer);
  ~PgRunWriter() override;  // flush(true)

  void append_row(double t, const double* values, int count) override;
  void flush(bool wait) override;
  int64_t samples_written() const override { return samples_; }
  Status status() const override;

 private:
  std::shared_ptr<PgWriteQueue> queue_;
  std::shared_ptr<WriterBuffer> buffer_;
  int64_t samples_ = 0;
};

// The end of a run on c (inside the caller's transaction, the row locked): state, end_time = now, error,
// summary, and no lease or writer any more.
void pg_write_end(PgConn& c, const std::string& id, RunState final_state, const RunError& error,
                  const std::string& summary);

// Submits the buffered rows of b, if any, as one chunk batch. Requires b.mu held.
void pg_cut_locked(WriterBuffer& b, PgWriteQueue& queue, bool backpressure);

}  // namespace fsdyn::storage::detail
