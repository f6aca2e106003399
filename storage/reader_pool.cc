#include "storage/reader_pool.h"

namespace fsdyn::storage::detail {

ReaderPool::Lease::~Lease() {
  if (db_) pool_->give_back(std::move(db_));
}

ReaderPool::ReaderPool(std::string path, std::chrono::milliseconds busy_timeout)
    : path_(std::move(path)), busy_timeout_(busy_timeout) {}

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
  // cache page costs page faults; the hot b-tree interior pages fit easily in 4 MiB.
  db->exec("PRAGMA query_only = ON; PRAGMA foreign_keys = ON; PRAGMA cache_size = -4096");
  return Lease(this, std::move(db));
}

void ReaderPool::give_back(std::unique_ptr<Db> db) {
  std::lock_guard lock(mu_);
  idle_.push_back(std::move(db));
}

}  // namespace fsdyn::storage::detail
