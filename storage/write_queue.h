// A WriteQueue is the store's one writer: a thread that owns the write connection and applies queued write
// operations in short batched transactions (docs/design.md "Storage"; docs/reference/service-conventions.md 3.3).
//
// Each batch is: BEGIN IMMEDIATE; for every operation taken from the queue (in submission order, at most
// max_batch_ops or max_batch_bytes of payload) SAVEPOINT, apply, RELEASE (or ROLLBACK TO on failure, so one
// failing operation never undoes the others); COMMIT. Only after COMMIT are the operations' done callbacks
// run and waiters on wait_commit woken: a caller that waits for its operation sees a committed result.
// Invariants: operations apply in submission order; a failed COMMIT fails every operation of its batch and
// clears the writer-state caches (they may describe rolled-back rows). An operation whose error rolled back
// the whole transaction (SQLITE_FULL and the like) keeps its error and the rest of its batch is applied
// again without it (their apply runs twice: it must not depend on running once, beyond the caches).
// Thread safety: submit/call/wait_commit/close from any thread; apply and tick run on the writer thread only,
// and must not call call() (it would wait for itself).
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <unordered_map>
#include <vector>

#include "storage/sqlite.h"
#include "storage/store.h"

namespace fsdyn::storage::detail {

// What the writer thread keeps between operations. Touched only on the writer thread.
struct WriterState {
  Db& db;
  // run id -> highest seq assigned (a cache of runs.last_seq; the writer is the only one that changes it).
  std::unordered_map<std::string, int64_t> last_seq;
  // run id -> generation of the RunWriter currently allowed to add chunks (set by begin_results, erased when
  // the run finishes, is requeued or deleted). Chunks of any other generation are dropped.
  std::unordered_map<std::string, uint64_t> active_writer;
  int64_t dropped_chunks = 0;
};

struct WriteOp {
  std::function<Status(WriterState&)> apply;
  std::function<void(const Status&)> done;  // after COMMIT (or failure); may be empty
  int64_t bytes = 0;                        // payload size, for backpressure and batch sizing
};

class WriteQueue {
 public:
  struct Options {
    int64_t max_queued_bytes = 64 << 20;
    std::chrono::milliseconds tick_interval{100};
    size_t max_batch_ops = 4096;
    int64_t max_batch_bytes = 32 << 20;
  };

  WriteQueue(std::unique_ptr<Db> db, Options options);
  ~WriteQueue();  // close()

  // Starts the writer thread. tick runs on it between batches, about every tick_interval; it may submit().
  void start(std::function<void()> tick);
  // Queues op. With backpressure, waits while more than max_queued_bytes of payload is queued. Returns false
  // (op not run, done not called) once the queue is closed.
  bool submit(WriteOp op, bool backpressure);
  // Queues apply and waits for its committed status. FailedPrecondition("store is closed") after close().
  Status call(std::function<Status(WriterState&)> apply);
  // Applies everything queued, stops the thread. Idempotent. Submissions after this point are refused.
  void close();

  // Commit counter: incremented after every committed batch. wait_commit blocks until it differs from seen,
  // the deadline passes or the queue closes, and returns its value.
  uint64_t commit_generation() const;
  uint64_t wait_commit(uint64_t seen, std::chrono::steady_clock::time_point deadline);

  int64_t dropped_chunks() const;

 private:
  void loop();
  void run_batch(std::vector<WriteOp>* ops);

  std::unique_ptr<Db> db_;
  std::unique_ptr<WriterState> state_;  // used on the writer thread only
  const Options options_;
  std::function<void()> tick_;
  std::thread thread_;
  std::mutex close_mu_;  // serializes close()

  mutable std::mutex mu_;  // guards the fields below
  std::condition_variable work_cv_;   // writer waits for work
  std::condition_variable space_cv_;  // producers wait for queue space
  std::condition_variable commit_cv_; // wait_commit
  std::deque<WriteOp> queue_;
  int64_t queued_bytes_ = 0;
  bool closing_ = false;
  bool stopped_ = false;
  uint64_t commit_gen_ = 0;
  int64_t dropped_chunks_ = 0;
};

}  // namespace fsdyn::storage::detail
