// SqliteStore is the SQLite implementation of Store (store.h): one WriteQueue (writer thread + write
// connection), a ReaderPool for reads, and the registry of open RunWriters whose partial chunks the writer
// thread cuts when they grow older than flush_interval.
// Invariants: every write goes through queue_; reads never use the write connection.
// Thread safety: all public methods from any thread (store.h).
#pragma once

#include <atomic>
#include <memory>
#include <mutex>
#include <string>
#include <unordered_map>

#include "storage/reader_pool.h"
#include "storage/run_writer_impl.h"
#include "storage/store.h"
#include "storage/write_queue.h"

namespace fsdyn::storage::detail {

class SqliteStore : public Store {
 public:
  // Opens, configures, migrates and checks; nullptr and *status on failure (store.h Store::open).
  static std::unique_ptr<Store> open(const std::string& path, const StoreOptions& options, Status* status);
  ~SqliteStore() override;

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
  std::map<std::string, std::vector<ChannelRecord>> channels_of(const std::vector<std::string>& ids) override;
  std::vector<Chunk> read_chunks(const std::string& id, int64_t after_seq, const std::vector<int>& channel_filter,
                                 int64_t max_samples) override;
  Status read_series(const std::string& id, int channel_index, double t0, double t1, std::vector<double>* t,
                     std::vector<double>* v) override;
  int64_t wait_for_change(const std::string& id, int64_t after_seq,
                          std::chrono::steady_clock::time_point deadline) override;

  // Batch execution (sqlite_store_batch.cc).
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

 private:
  SqliteStore(std::string path, const StoreOptions& options, std::unique_ptr<Db> writer);
  // Cuts partial chunks older than flush_interval (writer-thread tick).
  void flush_stale_writers();
  // Cuts the buffered rows of the run's open writer, if any (finish_run).
  void flush_writer_of(const std::string& id);
  // (state, last_seq) of the run through a reader, or nullopt when absent.
  std::optional<std::pair<RunState, int64_t>> state_and_seq(const std::string& id);

  const std::string path_;
  const StoreOptions options_;
  std::shared_ptr<WriteQueue> queue_;
  ReaderPool readers_;
  std::atomic<uint64_t> next_generation_{1};

  std::mutex writers_mu_;  // guards writers_
  std::unordered_map<std::string, std::weak_ptr<WriterBuffer>> writers_;

  std::mutex progress_mu_;  // guards pending_progress_
  std::unordered_map<std::string, Progress> pending_progress_;
};

}  // namespace fsdyn::storage::detail
