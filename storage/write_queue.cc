#include "storage/write_queue.h"

#include <future>

namespace fsdyn::storage::detail {

WriteQueue::WriteQueue(std::unique_ptr<Db> db, Options options)
    : db_(std::move(db)), state_(std::make_unique<WriterState>(WriterState{*db_, {}, {}, 0})), options_(options) {}

WriteQueue::~WriteQueue() { close(); }

void WriteQueue::start(std::function<void()> tick) {
  tick_ = std::move(tick);
  thread_ = std::thread([this] { loop(); });
}

bool WriteQueue::submit(WriteOp op, bool backpressure) {
  std::unique_lock lock(mu_);
  if (backpressure) {
    space_cv_.wait(lock, [&] { return closing_ || queued_bytes_ <= options_.max_queued_bytes; });
  }
  if (closing_) return false;
  queued_bytes_ += op.bytes;
  queue_.push_back(std::move(op));
  work_cv_.notify_one();
  return true;
}

Status WriteQueue::call(std::function<Status(WriterState&)> apply) {
  auto promise = std::make_shared<std::promise<Status>>();
  std::future<Status> result = promise->get_future();
  WriteOp op{std::move(apply), [promise](const Status& s) { promise->set_value(s); }, 0};
  if (!submit(std::move(op), false)) return Status::FailedPrecondition("store is closed");
  return result.get();
}

void WriteQueue::close() {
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
  commit_cv_.notify_all();
}

uint64_t WriteQueue::commit_generation() const {
  std::lock_guard lock(mu_);
  return commit_gen_;
}

uint64_t WriteQueue::wait_commit(uint64_t seen, std::chrono::steady_clock::time_point deadline) {
  std::unique_lock lock(mu_);
  commit_cv_.wait_until(lock, deadline, [&] { return commit_gen_ != seen || stopped_; });
  return commit_gen_;
}

int64_t WriteQueue::dropped_chunks() const {
  std::lock_guard lock(mu_);
  return dropped_chunks_;
}

void WriteQueue::loop() {
  auto next_tick = std::chrono::steady_clock::now() + options_.tick_interval;
  std::vector<WriteOp> batch;
  for (;;) {
    {
      std::unique_lock lock(mu_);
      work_cv_.wait_until(lock, next_tick, [&] { return closing_ || !queue_.empty(); });
      int64_t bytes = 0;
      while (!queue_.empty() && batch.size() < options_.max_batch_ops &&
             (batch.empty() || bytes + queue_.front().bytes <= options_.max_batch_bytes)) {
        bytes += queue_.front().bytes;
        batch.push_back(std::move(queue_.front()));
        queue_.pop_front();
      }
      queued_bytes_ -= bytes;
      if (batch.empty() && closing_) break;  // drained
    }
    space_cv_.notify_all();
    if (!batch.empty()) run_batch(&batch);
    batch.clear();
    auto now = std::chrono::steady_clock::now();
    if (now >= next_tick) {
      if (tick_) tick_();
      next_tick = now + options_.tick_interval;
    }
  }
}

void WriteQueue::run_batch(std::vector<WriteOp>* ops) {
  WriterState* state = state_.get();

  std::vector<Status> results(ops->size());
  std::vector<size_t> pending(ops->size());
  for (size_t i = 0; i < pending.size(); ++i) pending[i] = i;
  Status batch_status;
  // Some errors (SQLITE_FULL, SQLITE_IOERR, SQLITE_NOMEM; https://sqlite.org/lang_transaction.html "Response
  // To Errors Within A Transaction") may roll back the whole transaction, savepoints included. Then the
  // failing operation keeps its error and the batch is applied again from the start without it, so that one
  // write that does not fit (a full disk) never takes the others of its batch with it.
  for (bool again = true; again;) {
    again = false;
    batch_status = Status::Ok();
    try {
      db_->cached("BEGIN IMMEDIATE").run();
    } catch (const SqlError& e) {
      batch_status = to_status(e, "starting a write transaction");
    }
    for (size_t k = 0; batch_status.ok() && k < pending.size(); ++k) {
      const size_t i = pending[k];
      try {
        db_->cached("SAVEPOINT op").run();
        try {
          results[i] = (*ops)[i].apply(*state);
        } catch (const SqlError& e) {
          results[i] = to_status(e, "write");
        } catch (const std::exception& e) {
          results[i] = Status::Internal(std::string("write: ") + e.what());
        }
        if (!results[i].ok() && sqlite3_get_autocommit(db_->raw()) != 0) {
          state->last_seq.clear();  // it may describe rows that were rolled back
          pending.erase(pending.begin() + static_cast<std::ptrdiff_t>(k));
          again = !pending.empty();
          if (!again) batch_status = Status::Ok();
          break;
        }
        if (!results[i].ok()) db_->cached("ROLLBACK TO op").run();
        db_->cached("RELEASE op").run();
      } catch (const SqlError& e) {
        // The savepoint machinery itself failed: the transaction is in an unknown state; give it up.
        batch_status = to_status(e, "write savepoint");
        break;
      }
    }
  }
  if (batch_status.ok() && !pending.empty()) {
    try {
      db_->cached("COMMIT").run();
    } catch (const SqlError& e) {
      batch_status = to_status(e, "commit");
    }
  }
  if (!batch_status.ok()) {
    sqlite3_exec(db_->raw(), "ROLLBACK", nullptr, nullptr, nullptr);
    state->last_seq.clear();
    for (size_t i : pending) results[i] = batch_status;
  }
  {
    std::lock_guard lock(mu_);
    ++commit_gen_;
    dropped_chunks_ = state->dropped_chunks;
  }
  commit_cv_.notify_all();
  for (size_t i = 0; i < ops->size(); ++i) {
    if ((*ops)[i].done) (*ops)[i].done(results[i]);
  }
}

}  // namespace fsdyn::storage::detail
