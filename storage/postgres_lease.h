// Leases of claimed runs in the PostgreSQL store (docs/storage.md "PostgreSQL: the queue and its leases").
//
// claim_next_run gives the run a lease: lease_owner = the claiming store's instance id, lease_expires = the
// database clock + StoreOptions::lease_duration. PgLeaseKeeper is the thread that, every lease_duration / 3
// (or at once when poked by a notification about one of its runs), renews the leases of every run its store
// holds, and then requeues runs, anyone's, whose lease expired (their holder died: SIGKILL, lost host). It
// reports to its listener each held run that was asked to stop through the database (CANCELLING, set by
// another front-end's CancelRun) or whose lease it lost, so the worker running it stops.
// Invariants: a held run has lease_owner = instance in the database while its holder lives; only expired
// leases are requeued, so several front-ends never take each other's running runs.
// Thread safety: all methods from any thread.
#pragma once

#include <chrono>
#include <condition_variable>
#include <functional>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "storage/postgres_conn.h"

namespace fsdyn::storage::detail {

// Requeues every RUNNING run (without a batch job: its job's worker holds it) whose lease expired (QUEUED, progress cleared, chunks kept until the next
// attempt's begin_results, note = note) and ends every expired CANCELLING run CANCELLED (note "cancelled at
// restart (was CANCELLING)"). Ids in create_time order. One transaction on c.
Status pg_requeue_expired(PgConn& c, const std::string& note, std::vector<std::string>* requeued,
                          std::vector<std::string>* cancelled);

class PgLeaseKeeper {
 public:
  PgLeaseKeeper(PgPool& pool, std::string instance, std::chrono::milliseconds lease);
  ~PgLeaseKeeper();  // stop()

  const std::string& instance() const { return instance_; }
  int64_t lease_micros() const { return lease_.count() * 1000; }
  // Records that this store claimed run id (attempt n) / no longer holds it.
  void hold(const std::string& id, int attempt);
  void release(const std::string& id);
  // The attempt this store claimed, nullopt when it does not hold the run.
  std::optional<int> held_attempt(const std::string& id) const;
  // Heartbeat now (a notification named a held run: perhaps it was cancelled elsewhere).
  void poke_if_held(const std::string& id);
  void set_listener(std::function<void(const std::string&)> on_stop);
  // Stops the thread and gives up every lease this store holds (lease_expires = 0): a closed store runs
  // nothing, so any front-end's requeue_interrupted_runs may requeue them at once.
  void stop();

 private:
  void loop();
  void heartbeat(PgConn& c);

  PgPool& pool_;
  const std::string instance_;
  const std::chrono::milliseconds lease_;
  std::thread thread_;

  mutable std::mutex mu_;  // guards the fields below
  std::condition_variable cv_;
  std::map<std::string, int> held_;      // run id -> attempt claimed
  std::set<std::string> signalled_;      // held runs already reported to the listener
  std::function<void(const std::string&)> on_stop_;
  bool poked_ = false, stopping_ = false;
};

}  // namespace fsdyn::storage::detail
