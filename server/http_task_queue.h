// GrowingTaskQueue is the HTTP gateway's connection pool (cpp-httplib's TaskQueue): a connection is served on
// an idle thread when there is one, else on a new thread, up to `max_threads`; only past that does a
// connection wait for a thread. cpp-httplib holds a thread for each open connection, idle keep-alive or
// half-open ones included, so a fixed pool of N threads is starved by N idle sockets: 64 of them stalled
// /healthz for 4.4 s (issue 14). Threads beyond `min_threads` that stay idle for `idle_timeout` end.
// docs/operations.md "Connections".
//
// Thread safety: enqueue and shutdown may be called from any thread.
#pragma once

#include <chrono>
#include <condition_variable>
#include <deque>
#include <functional>
#include <list>
#include <mutex>
#include <thread>

#include <httplib.h>

namespace fsdyn::server {

class GrowingTaskQueue final : public httplib::TaskQueue {
 public:
  GrowingTaskQueue(size_t min_threads, size_t max_threads,
                   std::chrono::milliseconds idle_timeout = std::chrono::seconds(30));
  ~GrowingTaskQueue() override;

  void enqueue(std::function<void()> fn) override;
  void shutdown() override;

  size_t threads() const;  // threads alive now

 private:
  void work();

  const size_t min_threads_, max_threads_;
  const std::chrono::milliseconds idle_timeout_;
  mutable std::mutex mu_;
  std::condition_variable cv_;
  std::deque<std::function<void()>> jobs_;
  std::list<std::thread> threads_;
  std::vector<std::thread::id> finished_;  // threads that ended on idle, joined by the next enqueue
  size_t alive_ = 0, idle_ = 0;
  bool shutdown_ = false;
};

}  // namespace fsdyn::server
