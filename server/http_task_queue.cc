#include "server/http_task_queue.h"

#include <algorithm>

namespace fsdyn::server {

GrowingTaskQueue::GrowingTaskQueue(size_t min_threads, size_t max_threads, std::chrono::milliseconds idle_timeout)
    : min_threads_(min_threads), max_threads_(std::max(min_threads, max_threads)), idle_timeout_(idle_timeout) {
  std::lock_guard lock(mu_);
  for (size_t i = 0; i < min_threads_; ++i, ++alive_) threads_.emplace_back([this] { work(); });
}

GrowingTaskQueue::~GrowingTaskQueue() { shutdown(); }

void GrowingTaskQueue::enqueue(std::function<void()> fn) {
  std::list<std::thread> done;
  {
    std::lock_guard lock(mu_);
    // Threads that ended on idle are joined here, outside their own stack.
    for (auto id : finished_) {
      auto it = std::find_if(threads_.begin(), threads_.end(), [id](const std::thread& t) { return t.get_id() == id; });
      if (it != threads_.end()) done.splice(done.end(), threads_, it);
    }
    finished_.clear();
    jobs_.push_back(std::move(fn));
    if (idle_ < jobs_.size() && alive_ < max_threads_ && !shutdown_) {
      ++alive_;
      threads_.emplace_back([this] { work(); });
    }
  }
  cv_.notify_one();
  for (auto& t : done) t.join();
}

void GrowingTaskQueue::shutdown() {
  std::list<std::thread> all;
  {
    std::lock_guard lock(mu_);
    if (shutdown_ && threads_.empty()) return;
    shutdown_ = true;
    all.swap(threads_);
  }
  cv_.notify_all();
  for (auto& t : all)
    if (t.joinable()) t.join();
}

size_t GrowingTaskQueue::threads() const {
  std::lock_guard lock(mu_);
  return alive_;
}

void GrowingTaskQueue::work() {
  std::unique_lock lock(mu_);
  for (;;) {
    ++idle_;
    const bool woken = cv_.wait_for(lock, idle_timeout_, [this] { return !jobs_.empty() || shutdown_; });
    --idle_;
    if (jobs_.empty()) {
      if (shutdown_) break;
      if (!woken && alive_ > min_threads_) {  // idle too long: a thread beyond the minimum ends
        finished_.push_back(std::this_thread::get_id());
        break;
      }
      continue;
    }
    auto fn = std::move(jobs_.front());
    jobs_.pop_front();
    lock.unlock();
    fn();
    lock.lock();
  }
  --alive_;
}

}  // namespace fsdyn::server
