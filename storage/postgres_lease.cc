#include "storage/postgres_lease.h"

#include <algorithm>
#include <cstdio>

namespace fsdyn::storage::detail {
namespace {
constexpr const char* kResetProgress =
    "progress_sim_time = 0, progress_fraction = 0, progress_step = 0, progress_eta = -1, progress_update_time = 0";
constexpr const char* kNoLease = "lease_owner = '', lease_expires = 0, writer_generation = 0";
}  // namespace

Status pg_requeue_expired(PgConn& c, const std::string& note, std::vector<std::string>* requeued,
                          std::vector<std::string>* cancelled) {
  std::vector<std::pair<int64_t, std::string>> a, b;
  // A run with a batch job has no lease: its job's worker holds it and the executor following the job ends
  // it if the job dies (docs/storage.md "Batch jobs"), so it is never requeued here.
  try {
    PgTransaction txn(c);
    PgResult r = c.exec(std::string("UPDATE runs SET state = 1, start_time = 0, ") + kResetProgress + ", " + kNoLease +
                            ", note = $1 WHERE state = 2 AND lease_expires < fsdyn_now_us() AND batch_job = '' "
                            "RETURNING create_time, id",
                        PgParams().text(note));
    for (int i = 0; i < r.rows(); ++i) a.emplace_back(r.i64(i, 0), r.text(i, 1));
    // The user asked for these to stop; running them again would be wrong (docs/storage.md "Queue").
    PgResult s = c.exec(std::string("UPDATE runs SET state = 6, end_time = fsdyn_now_us(), error_code = 1, "
                                    "error_reason = 'CANCELLED', error_message = 'cancelled: the server stopped while "
                                    "the cancellation was in progress', note = 'cancelled at restart (was CANCELLING)', ") +
                        kNoLease + " WHERE state = 3 AND lease_expires < fsdyn_now_us() AND batch_job = '' RETURNING create_time, id");
    for (int i = 0; i < s.rows(); ++i) b.emplace_back(s.i64(i, 0), s.text(i, 1));
    for (const auto& [t, id] : a) c.exec("SELECT pg_notify('fsdyn_change', $1)", PgParams().text(id));
    for (const auto& [t, id] : b) c.exec("SELECT pg_notify('fsdyn_change', $1)", PgParams().text(id));
    txn.commit();
  } catch (const PgError& e) {
    return to_status(e, "requeueing runs whose lease expired");
  }
  std::sort(a.begin(), a.end());
  std::sort(b.begin(), b.end());
  for (auto& [t, id] : a) requeued->push_back(std::move(id));
  if (cancelled) {
    for (auto& [t, id] : b) cancelled->push_back(std::move(id));
  }
  return Status::Ok();
}

PgLeaseKeeper::PgLeaseKeeper(PgPool& pool, std::string instance, std::chrono::milliseconds lease)
    : pool_(pool), instance_(std::move(instance)), lease_(lease) {
  thread_ = std::thread([this] { loop(); });
}

PgLeaseKeeper::~PgLeaseKeeper() { stop(); }

void PgLeaseKeeper::hold(const std::string& id, int attempt) {
  std::lock_guard lock(mu_);
  held_[id] = attempt;
  signalled_.erase(id);
}

void PgLeaseKeeper::release(const std::string& id) {
  std::lock_guard lock(mu_);
  held_.erase(id);
  signalled_.erase(id);
}

std::optional<int> PgLeaseKeeper::held_attempt(const std::string& id) const {
  std::lock_guard lock(mu_);
  auto it = held_.find(id);
  if (it == held_.end()) return std::nullopt;
  return it->second;
}

void PgLeaseKeeper::poke_if_held(const std::string& id) {
  {
    std::lock_guard lock(mu_);
    if (!held_.count(id)) return;
    poked_ = true;
  }
  cv_.notify_all();
}

void PgLeaseKeeper::set_listener(std::function<void(const std::string&)> on_stop) {
  std::lock_guard lock(mu_);
  on_stop_ = std::move(on_stop);
}

void PgLeaseKeeper::stop() {
  {
    std::lock_guard lock(mu_);
    if (stopping_ && !thread_.joinable()) return;
    stopping_ = true;
  }
  cv_.notify_all();
  if (thread_.joinable()) thread_.join();
  try {
    auto c = pool_.lease();
    c->exec("UPDATE runs SET lease_expires = 0 WHERE lease_owner = $1 AND state IN (2, 3)", PgParams().text(instance_));
  } catch (const PgError& e) {
    std::fprintf(stderr, "fsdyn storage: giving up leases at close: %s (they expire by themselves)\n", e.what());
  }
}

void PgLeaseKeeper::heartbeat(PgConn& c) {
  // Snapshot before the renewal: a run claimed after it is not yet in the database's answer.
  std::map<std::string, int> before;
  {
    std::lock_guard lock(mu_);
    before = held_;
  }
  PgResult r = c.exec(
      "UPDATE runs SET lease_expires = fsdyn_now_us() + $2::bigint WHERE lease_owner = $1 AND state IN (2, 3) "
      "RETURNING id, state, attempt",
      PgParams().text(instance_).i64(lease_micros()));
  std::map<std::string, std::pair<int, int>> renewed;  // id -> (state, attempt)
  for (int i = 0; i < r.rows(); ++i) {
    renewed[r.text(i, 0)] = {static_cast<int>(r.i64(i, 1)), static_cast<int>(r.i64(i, 2))};
  }
  std::vector<std::string> to_stop;
  std::function<void(const std::string&)> listener;
  {
    std::lock_guard lock(mu_);
    listener = on_stop_;
    for (const auto& [id, attempt] : before) {
      auto now = held_.find(id);
      if (now == held_.end() || now->second != attempt || signalled_.count(id)) continue;  // finished meanwhile
      auto it = renewed.find(id);
      const bool lost = it == renewed.end() || it->second.second != attempt;
      const bool cancelling = !lost && it->second.first == 3;
      if (lost || cancelling) {
        if (lost) std::fprintf(stderr, "fsdyn storage: lost the lease of run %s (attempt %d)\n", id.c_str(), attempt);
        signalled_.insert(id);
        to_stop.push_back(id);
      }
    }
  }
  if (listener) {
    for (const auto& id : to_stop) listener(id);
  }
}

void PgLeaseKeeper::loop() {
  const auto period = std::max(std::chrono::milliseconds(10), lease_ / 3);
  for (;;) {
    {
      std::unique_lock lock(mu_);
      cv_.wait_for(lock, period, [&] { return stopping_ || poked_; });
      if (stopping_) return;
      poked_ = false;
    }
    try {
      auto c = pool_.lease();
      heartbeat(*c);
      std::vector<std::string> requeued, cancelled;
      Status st = pg_requeue_expired(*c, "requeued: the lease of the server running it expired (was RUNNING)",
                                     &requeued, &cancelled);
      if (!st.ok()) std::fprintf(stderr, "fsdyn storage: %s\n", st.message.c_str());
      for (const auto& id : requeued) std::fprintf(stderr, "fsdyn storage: run %s requeued: its lease expired\n", id.c_str());
      for (const auto& id : cancelled) std::fprintf(stderr, "fsdyn storage: run %s cancelled: its lease expired while CANCELLING\n", id.c_str());
    } catch (const PgError& e) {
      std::fprintf(stderr, "fsdyn storage: lease heartbeat: %s\n", e.what());
    }
  }
}

}  // namespace fsdyn::storage::detail
