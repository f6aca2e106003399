#include "storage/postgres_write_queue.h"

#include <cstdio>

namespace fsdyn::storage::detail {

void pg_notify_change(PgConn& c, const std::string& run_id) {
  c.exec("SELECT pg_notify('fsdyn_change', $1)", PgParams().text(run_id));
}

PgWriteQueue::PgWriteQueue(std::string conninfo, int64_t max_queued_bytes, std::chrono::milliseconds tick_interval)
    : conninfo_(std::move(conninfo)), max_queued_bytes_(max_queued_bytes), tick_interval_(tick_interval) {}

PgWriteQueue::~PgWriteQueue() { close(); }

void PgWriteQueue::start(std::function<void()> tick) {
  tick_ = std::move(tick);
  thread_ = std::thread([this] { loop(); });
}

bool PgWriteQueue::submit(PgWriteOp op, bool backpressure) {
  std::unique_lock lock(mu_);
  if (backpressure) space_cv_.wait(lock, [&] { return closing_ || queued_bytes_ <= max_queued_bytes_; });
  if (closing_) return false;
  queued_bytes_ += op.bytes;
  queue_.push_back(std::move(op));
  ++submitted_;
  work_cv_.notify_one();
  return true;
}

void PgWriteQueue::barrier() {
  std::unique_lock lock(mu_);
  const uint64_t target = submitted_;
  done_cv_.wait(lock, [&] { return finished_ >= target || stopped_; });
}

void PgWriteQueue::close() {
  std::lock_guard close_lock(close_mu_);
  {
    std::lock_guard lock(mu_);
    closing_ = true;
  }
  work_cv_.notify_all();
  space_cv_.notify_all();
  if (thread_.joinable()) thread_.join();
  {
    std::lock_guard lock(mu_);
    stopped_ = true;
  }
  done_cv_.notify_all();
}

void PgWriteQueue::loop() {
  auto next_tick = std::chrono::steady_clock::now() + tick_interval_;
  std::vector<PgWriteOp> batch;
  for (;;) {
    bool closing;
    {
      std::unique_lock lock(mu_);
      work_cv_.wait_until(lock, next_tick, [&] { return closing_ || !queue_.empty(); });
      int64_t bytes = 0;
      while (!queue_.empty() && batch.size() < 4096 &&
             (batch.empty() || bytes + queue_.front().bytes <= (int64_t{32} << 20))) {
        bytes += queue_.front().bytes;
        batch.push_back(std::move(queue_.front()));
        queue_.pop_front();
      }
      queued_bytes_ -= bytes;
      closing = closing_;
    }
    space_cv_.notify_all();
    if (!batch.empty()) run_batch(&batch);
    {
      std::lock_guard lock(mu_);
      finished_ += batch.size();
    }
    done_cv_.notify_all();
    batch.clear();
    if (std::chrono::steady_clock::now() >= next_tick) {
      if (tick_ && !closing) tick_();
      next_tick = std::chrono::steady_clock::now() + tick_interval_;
    }
    if (closing) {
      std::lock_guard lock(mu_);
      if (queue_.empty()) return;
    }
  }
}

void PgWriteQueue::run_batch(std::vector<PgWriteOp>* ops) {
  std::vector<Status> results(ops->size());
  try {
    if (!conn_ || !conn_->healthy()) conn_ = std::make_unique<PgConn>(conninfo_);
    // BEGIN and the first savepoint, then between operations the end of one savepoint and the start of the
    // next, each pair in one round trip (simple-query strings of two or three statements).
    PgTransaction txn(*conn_, "BEGIN; SAVEPOINT op");
    std::set<std::string> touched;
    for (size_t i = 0; i < ops->size(); ++i) {
      try {
        results[i] = (*ops)[i].apply(*conn_, &touched);
      } catch (const PgError& e) {
        results[i] = to_status(e, "background write");
      }
      const bool last = i + 1 == ops->size();
      std::string next = results[i].ok() ? "RELEASE SAVEPOINT op" : "ROLLBACK TO SAVEPOINT op; RELEASE SAVEPOINT op";
      if (!last) next += "; SAVEPOINT op";
      conn_->exec_script(next);
    }
    for (const auto& id : touched) pg_notify_change(*conn_, id);
    txn.commit();
  } catch (const PgError& e) {
    // BEGIN, a savepoint or COMMIT failed (connection lost, disk full): nothing of the batch committed.
    const Status failed = to_status(e, "background write batch");
    std::fprintf(stderr, "fsdyn storage: %s\n", failed.message.c_str());
    for (auto& r : results) r = failed;
    if (conn_ && !conn_->healthy()) conn_.reset();
  }
  for (size_t i = 0; i < ops->size(); ++i) {
    if ((*ops)[i].done) (*ops)[i].done(results[i]);
  }
}

}  // namespace fsdyn::storage::detail
