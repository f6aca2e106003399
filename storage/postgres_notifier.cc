#include "storage/postgres_notifier.h"

#include <poll.h>

#include <cstdio>

#include "storage/postgres_conn.h"

namespace fsdyn::storage::detail {

PgNotifier::PgNotifier(std::string conninfo, std::function<void(const std::string&)> on_notify)
    : conninfo_(std::move(conninfo)), on_notify_(std::move(on_notify)) {
  thread_ = std::thread([this] { loop(); });
}

PgNotifier::~PgNotifier() { stop(); }

uint64_t PgNotifier::generation() const {
  std::lock_guard lock(mu_);
  return generation_;
}

uint64_t PgNotifier::wait(uint64_t seen, std::chrono::steady_clock::time_point deadline) {
  std::unique_lock lock(mu_);
  cv_.wait_until(lock, deadline, [&] { return generation_ != seen || stopping_; });
  return generation_;
}

void PgNotifier::stop() {
  {
    std::lock_guard lock(mu_);
    stopping_ = true;
  }
  cv_.notify_all();
  if (thread_.joinable()) thread_.join();
}

void PgNotifier::loop() {
  std::unique_ptr<PgConn> conn;
  auto stopping = [this] {
    std::lock_guard lock(mu_);
    return stopping_;
  };
  while (!stopping()) {
    if (!conn) {
      try {
        conn = std::make_unique<PgConn>(conninfo_);
        conn->exec_script("LISTEN fsdyn_change");
      } catch (const PgError& e) {
        std::fprintf(stderr, "fsdyn storage: LISTEN connection: %s (polling meanwhile)\n", e.what());
        conn.reset();
        std::unique_lock lock(mu_);
        cv_.wait_for(lock, std::chrono::seconds(1), [&] { return stopping_; });
        continue;
      }
      // Changes made while no connection listened are unknown: wake every waiter to re-read.
      {
        std::lock_guard lock(mu_);
        ++generation_;
      }
      cv_.notify_all();
    }
    // Wait on the socket at most 100 ms, so that stop() is seen promptly.
    pollfd p{PQsocket(conn->raw()), POLLIN, 0};
    ::poll(&p, 1, 100);
    if (!PQconsumeInput(conn->raw())) {
      conn.reset();
      continue;
    }
    bool any = false;
    while (PGnotify* n = PQnotifies(conn->raw())) {
      const std::string id = n->extra ? n->extra : "";
      PQfreemem(n);
      any = true;
      if (on_notify_) on_notify_(id);
    }
    if (any) {
      {
        std::lock_guard lock(mu_);
        ++generation_;
      }
      cv_.notify_all();
    }
  }
}

}  // namespace fsdyn::storage::detail
