// A ReaderPool hands out read connections to the store's database, one per concurrent reader thread,
// reusing idle ones (docs/design.md "Storage": readers use their own connections with busy_timeout).
//
// Invariants: a leased connection is used by one thread until the lease ends; each connection has
// query_only set, so a reader can never write. The pool grows to the peak number of concurrent readers, but
// at most max_idle idle connections keep their page caches: one returned beyond them has its cache released
// (sqlite3_db_release_memory), so SQLite's memory stays bounded.
// Thread safety: lease() from any thread.
#pragma once

#include <chrono>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "storage/sqlite.h"

namespace fsdyn::storage::detail {

class ReaderPool {
 public:
  class Lease {
   public:
    Lease(ReaderPool* pool, std::unique_ptr<Db> db) : pool_(pool), db_(std::move(db)) {}
    ~Lease();
    Lease(Lease&&) = default;
    Db& operator*() { return *db_; }
    Db* operator->() { return db_.get(); }

   private:
    ReaderPool* pool_;
    std::unique_ptr<Db> db_;
  };

  ReaderPool(std::string path, std::chrono::milliseconds busy_timeout, int max_idle);
  // Throws SqlError if a new connection cannot be opened.
  Lease lease();
  // Connections open and idle now (the peak number of concurrent readers).
  size_t idle_connections();

 private:
  void give_back(std::unique_ptr<Db> db);

  const std::string path_;
  const std::chrono::milliseconds busy_timeout_;
  const size_t max_idle_;
  std::mutex mu_;
  std::vector<std::unique_ptr<Db>> idle_;
};

}  // namespace fsdyn::storage::detail
