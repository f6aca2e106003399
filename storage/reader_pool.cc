#include "storage/reader_pool.h"

#include <algorithm>

namespace fsdyn::storage::detail {

ReaderPool::Lease::~Lease() {
  if (db_) pool_->give_back(std::move(db_));
}

ReaderPool::ReaderPool(std::string path, std::chrono::milliseconds busy_timeout, int max_idle)
    : path_(std::move(path)), busy_timeout_(busy_timeout), max_idle_(static_cast<size_t>(std::max(max_idle, 0))) {}

ReaderPool::Lease ReaderPool::lease() {
  {
    std::lock_guard lock(mu_);
    if (!idle_.empty()) {
      auto db = std::move(idle_.back());
      idle_.pop_back();
      return Lease(this, std::move(db));
    }
  }
  auto db = std::make_unique<Db>(path_, false);
  sqlite3_busy_timeout(db->raw(), static_cast<int>(busy_timeout_.count()));
  // A small page cache: readers mostly stream chunk blobs once (their pages are not reused), and every fresh
  // cache page costs page faults; the hot b-tree interior pages fit easily in 2 MiB.
  db->exec("PRAGMA query_only = ON; PRAGMA foreign_keys = ON; PRAGMA cache_size = -2048");
  return Lease(this, std::move(db));
}

size_t ReaderPool::idle_connections() {
  std::lock_guard lock(mu_);
  return idle_.size();
}

void ReaderPool::give_back(std::unique_ptr<Db> db) {
  std::lock_guard lock(mu_);
  // Beyond max_idle warm connections, a returned connection is kept (reopening one would cost the schema
  // read, the WAL index mapping and its prepared statements on every read of a busy server) but its page
  // cache is released, so SQLite's memory stays bounded by the warm ones.
  if (idle_.size() >= max_idle_) sqlite3_db_release_memory(db->raw());
  idle_.push_back(std::move(db));
}

}  // namespace fsdyn::storage::detail
