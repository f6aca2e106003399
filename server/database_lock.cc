#include "server/database_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace fsdyn::server {

namespace {
std::string read_owner_pid(int fd) {
  char buf[32] = {};
  const ssize_t n = pread(fd, buf, sizeof buf - 1, 0);
  std::string pid = n > 0 ? std::string(buf, static_cast<size_t>(n)) : std::string();
  while (!pid.empty() && (pid.back() == '\n' || pid.back() == ' ')) pid.pop_back();
  return pid.empty() ? "unknown" : pid;
}
}  // namespace

StatusOr<std::unique_ptr<DatabaseLock>> DatabaseLock::acquire(const std::string& db_path) {
  const std::string lock_path = db_path + ".lock";
  const int fd = ::open(lock_path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0)
    return Status::Internal("cannot open the lock file " + lock_path + " of database " + db_path + ": " +
                            std::strerror(errno));
  if (flock(fd, LOCK_EX | LOCK_NB) != 0) {
    const int err = errno;
    const std::string owner = read_owner_pid(fd);
    ::close(fd);
    if (err == EWOULDBLOCK)
      return Status::FailedPrecondition("database " + db_path + " is in use by another fsdynd (pid " + owner +
                                        ", lock " + lock_path + "); one server owns a database at a time")
          .with_reason("DATABASE_IN_USE");
    return Status::Internal("cannot lock " + lock_path + ": " + std::strerror(err));
  }
  const std::string pid = std::to_string(getpid()) + "\n";
  if (ftruncate(fd, 0) != 0 || pwrite(fd, pid.data(), pid.size(), 0) != static_cast<ssize_t>(pid.size())) {
    // The lock holds without the pid; a second server then reports "pid unknown". Not worth refusing over.
  }
  return std::unique_ptr<DatabaseLock>(new DatabaseLock(fd, lock_path));
}

DatabaseLock::~DatabaseLock() { ::close(fd_); }

}  // namespace fsdyn::server
