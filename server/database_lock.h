// DatabaseLock makes one fsdynd the owner of a database at a time (docs/operations.md "One server per
// database"): an exclusive flock(2) on `<db>.lock` beside the database, which holds the owner's pid. The
// kernel drops the lock when the owner exits, however it exits (a crash or SIGKILL included), so a stale lock
// file never blocks a restart. A second server that finds the lock taken refuses to start, naming the
// database and the owner's pid: two servers on one database would each requeue the other's live runs.
//
// The lock is taken by the server's start-up (server/server_app.cc), not by storage::Store::open: other
// processes (a Slurm worker) open the same database without owning it.
#pragma once

#include <memory>
#include <string>

#include "base/status_or.h"

namespace fsdyn::server {

class DatabaseLock {
 public:
  // Takes the lock of `db_path` (creating `<db_path>.lock`) and writes this process's pid into it.
  // FailedPrecondition naming the database and the owner's pid when another process holds it; Internal when
  // the lock file cannot be opened.
  static StatusOr<std::unique_ptr<DatabaseLock>> acquire(const std::string& db_path);
  ~DatabaseLock();  // releases the lock (the file stays; its content is then stale and ignored)
  DatabaseLock(const DatabaseLock&) = delete;
  DatabaseLock& operator=(const DatabaseLock&) = delete;

  const std::string& path() const { return lock_path_; }

 private:
  DatabaseLock(int fd, std::string lock_path) : fd_(fd), lock_path_(std::move(lock_path)) {}
  int fd_;
  std::string lock_path_;
};

}  // namespace fsdyn::server
