// PgWriteQueue is the PostgreSQL store's background writer: one thread with its own connection that applies
// the fire-and-forget writes (chunk batches of RunWriters, coalesced progress updates) in short batched
// transactions, as the SQLite WriteQueue does (docs/storage.md "PostgreSQL").
//
// Each batch is: BEGIN; for every operation taken from the queue (in submission order, at most 4096 or
// 32 MiB of payload) SAVEPOINT, apply, RELEASE (ROLLBACK TO on failure, so one failing operation never
// undoes the others); one pg_notify per run the batch touched; COMMIT. Then the done callbacks run and
// barrier() waiters return. A lost connection is reopened at the next batch; the batch it broke fails.
// Invariants: operations apply in submission order; a barrier returns after everything queued before it
// committed (or failed).
// Thread safety: submit/barrier/close from any thread; apply and tick run on the writer thread only.
#pragma once

#include <chrono>
#include <condition_variable>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <thread>

#include "storage/postgres_conn.h"

namespace fsdyn::storage::detail {

struct PgWriteOp {
  // Applies the write on the writer's connection; may add the run it changed to *touched (for pg_notify).
  std::function<Status(PgConn&, std::set<std::string>* touched)> apply;
  std::function<void(const Status&)> done;  // after COMMIT (or failure); may be empty
  int64_t bytes = 0;                        // payload size, for backpressure and batch sizing
};

class PgWriteQueue {
 public:
  PgWriteQueue(std::string conninfo, int64_t max_queued_bytes, std::chrono::milliseconds tick_interval);
  ~PgWriteQueue();  // close()

  // Starts the thread; tick runs on it between batches about every tick_interval and may submit().
  void start(std::function<void()> tick);
  // Queues op; with backpressure waits while more than max_queued_bytes of payload is queued. False (op not
  // run, done not called) once closed.
  bool submit(PgWriteOp op, bool backpressure);
  // Returns once every operation queued before the call has been committed (or failed).
  void barrier();
  // Applies everything queued and stops the thread. Idempotent.
  void close();

 private:
  void loop();
  void run_batch(std::vector<PgWriteOp>* ops);

  const std::string conninfo_;
  const int64_t max_queued_bytes_;
  const std::chrono::milliseconds tick_interval_;
  std::unique_ptr<PgConn> conn_;  // writer thread only
  std::function<void()> tick_;
  std::thread thread_;
  std::mutex close_mu_;

  std::mutex mu_;  // guards the fields below
  std::condition_variable work_cv_, space_cv_, done_cv_;
  std::deque<PgWriteOp> queue_;
  int64_t queued_bytes_ = 0;
  uint64_t submitted_ = 0, finished_ = 0;  // operations queued / applied so far (barrier)
  bool closing_ = false, stopped_ = false;
};

// Queues a pg_notify of run_id (delivered at commit) on c: wakes wait_for_change in every front-end.
void pg_notify_change(PgConn& c, const std::string& run_id);

}  // namespace fsdyn::storage::detail
