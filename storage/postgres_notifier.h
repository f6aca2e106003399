// PgNotifier is the LISTEN side of the PostgreSQL store's wake-ups (docs/storage.md "LISTEN/NOTIFY"): a
// thread with its own connection that LISTENs on fsdyn_change (payload: a run id; sent by every write that
// changes a run or commits chunks, in any front-end) and bumps a counter that wait_for_change waits on.
// It is only a wake-up beside polling: waiters re-read the run at least every poll interval whatever arrives,
// so a lost connection (reopened here with a back-off) delays a wake-up, never loses a change.
// Thread safety: all methods from any thread.
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <string>
#include <thread>

namespace fsdyn::storage::detail {

class PgNotifier {
 public:
  // on_notify (may be empty) runs on the listener thread with each notification's run id.
  PgNotifier(std::string conninfo, std::function<void(const std::string&)> on_notify);
  ~PgNotifier();  // stop()

  uint64_t generation() const;
  // Blocks until the counter differs from seen, the deadline passes or the notifier stops; returns it.
  uint64_t wait(uint64_t seen, std::chrono::steady_clock::time_point deadline);
  void stop();

 private:
  void loop();

  const std::string conninfo_;
  std::function<void(const std::string&)> on_notify_;
  std::thread thread_;
  mutable std::mutex mu_;
  std::condition_variable cv_;
  uint64_t generation_ = 0;
  bool stopping_ = false;
};

}  // namespace fsdyn::storage::detail
