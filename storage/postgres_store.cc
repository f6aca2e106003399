#include "storage/postgres_store.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include "storage/codec.h"
#include "storage/postgres_migrations.h"
#include "storage/postgres_rows.h"
#include "storage/run_rows.h"
#include "storage/write_ops.h"

namespace fsdyn::storage::detail {
namespace {

constexpr const char* kResetProgress =
    "progress_sim_time = 0, progress_fraction = 0, progress_step = 0, progress_eta = -1, progress_update_time = 0";
constexpr const char* kNoLease = "lease_owner = '', lease_expires = 0, writer_generation = 0";
// wait_for_change re-reads the run at least this often: NOTIFY is a wake-up beside polling, not instead.
constexpr auto kPollInterval = std::chrono::milliseconds(200);

void log_error(const std::string& what, const PgError& e) {
  std::fprintf(stderr, "fsdyn storage: %s: %s\n", what.c_str(), e.what());
}

Status not_found(const std::string& id) { return Status::NotFound("run " + id + " not found"); }

Status wrong_state(const std::string& id, RunState state, const std::string& what) {
  return Status::FailedPrecondition("run " + id + " is " + to_string(state) + "; " + what);
}

Status validate_options(const StoreOptions& o) {
  std::string problems;
  auto add = [&](const std::string& p) { problems += (problems.empty() ? "" : "; ") + p; };
  if (o.chunk_samples < 1 || o.chunk_samples > (1 << 16)) {
    add("options.chunk_samples: must be in [1, 65536], got " + std::to_string(o.chunk_samples));
  }
  if (o.flush_interval.count() <= 0) add("options.flush_interval: must be > 0 ms");
  if (o.first_chunk_samples < 0) add("options.first_chunk_samples: must be >= 0");
  if (o.max_queued_bytes <= 0) add("options.max_queued_bytes: must be > 0");
  if (o.lease_duration.count() < 30) add("options.lease_duration: must be >= 30 ms");
  return problems.empty() ? Status::Ok() : Status::InvalidArgument(problems);
}

// host:pid:random: unique per open store, readable in the runs table (which front-end holds a run).
std::string new_instance_id() {
  char host[64] = "host";
  gethostname(host, sizeof host - 1);
  std::random_device rd;
  char buf[160];
  std::snprintf(buf, sizeof buf, "%s:%d:%08x", host, static_cast<int>(getpid()), rd());
  return buf;
}

}  // namespace

std::unique_ptr<Store> PgStore::open(const std::string& conninfo, const StoreOptions& options, Status* status) {
  Status local;
  Status& st = status ? *status : local;
  st = validate_options(options);
  if (!st.ok()) return nullptr;
  try {
    PgConn c(conninfo);
    st = pg_migrate(c);
    if (!st.ok()) return nullptr;
  } catch (const PgError& e) {
    st = to_status(e, "opening the PostgreSQL store");
    return nullptr;
  }
  std::unique_ptr<PgStore> store(new PgStore(conninfo, options));
  store->queue_->start([s = store.get()] { s->flush_stale_writers(); });
  st = Status::Ok();
  return store;
}

PgStore::PgStore(std::string conninfo, const StoreOptions& options)
    : options_(options),
      pool_(conninfo, std::max(2, options.max_idle_readers)),
      queue_(std::make_shared<PgWriteQueue>(conninfo, options.max_queued_bytes,
                                            std::max(std::chrono::milliseconds(1), options.flush_interval / 2))),
      leases_(std::make_unique<PgLeaseKeeper>(pool_, new_instance_id(), options.lease_duration)) {
  notifier_ = std::make_unique<PgNotifier>(conninfo, [this](const std::string& id) { leases_->poke_if_held(id); });
}

PgStore::~PgStore() { close(); }

void PgStore::set_stop_listener(std::function<void(const std::string&)> listener) {
  leases_->set_listener(std::move(listener));
}

StatusOr<RunState> PgStore::lock_run(PgConn& c, const std::string& id) {
  PgResult r = c.exec("SELECT state, attempt FROM runs WHERE id = $1 FOR UPDATE", PgParams().text(id));
  if (r.rows() == 0) return not_found(id);
  const auto state = static_cast<RunState>(r.i64(0, 0));
  if (auto held = leases_->held_attempt(id); held && *held != r.i64(0, 1) && !is_terminal(state)) {
    return Status::FailedPrecondition("run " + id + ": this server lost its lease on attempt " +
                                      std::to_string(*held) + "; the run is at attempt " +
                                      std::to_string(r.i64(0, 1)) + " now");
  }
  return state;
}

// --- runs ---

Status PgStore::insert_run(const RunRecord& run, std::optional<RunRecord>* existing) {
  if (closed_) return closed_error();
  std::string problems;
  if (run.id.empty()) problems = "run.id: must not be empty";
  if (run.kind.empty()) problems += std::string(problems.empty() ? "" : "; ") + "run.kind: must not be empty";
  if (existing) existing->reset();
  if (!problems.empty()) return Status::InvalidArgument(problems);
  try {
    auto c = pool_.lease();
    PgTransaction txn(*c);
    auto by_request = [&]() -> std::optional<RunRecord> {
      if (run.request_id.empty()) return std::nullopt;
      PgResult r = c->exec("SELECT id FROM runs WHERE request_id = $1", PgParams().text(run.request_id));
      if (r.rows() == 0) return std::nullopt;
      return load_pg_run(*c, r.text(0, 0));
    };
    if (auto found = by_request()) {
      if (existing) *existing = std::move(found);
      txn.commit();
      return Status::Ok();
    }
    PgParams p;
    p.text(run.id).text(run.kind).text(run.title).bytes(run.spec);
    if (run.request_id.empty()) {
      p.null();
    } else {
      p.text(run.request_id);
    }
    p.text(run.owner).i64(run.priority).i64(run.create_time).i64(run.max_wall_time_ms).text(run.note).text(run.request_hash);
    // ON CONFLICT DO NOTHING covers both keys: the id, and a request_id that another front-end inserted
    // between the look-up above and this statement (it waits for that insert's transaction to end).
    PgResult ins = c->exec(
        "INSERT INTO runs(id, kind, title, spec, request_id, owner, priority, state, create_time, max_wall_time_ms, "
        "note, request_hash) VALUES($1, $2, $3, $4, $5, $6, $7::integer, 1, CASE WHEN $8::bigint = 0 THEN fsdyn_now_us() ELSE "
        "$8::bigint END, $9::bigint, $10, $11) ON CONFLICT DO NOTHING RETURNING id",
        p);
    if (ins.rows() == 0) {
      if (auto found = by_request()) {
        if (existing) *existing = std::move(found);
        txn.commit();
        return Status::Ok();
      }
      return Status::AlreadyExists("run " + run.id + " already exists");
    }
    for (const auto& [k, v] : run.labels) {
      c->exec("INSERT INTO run_labels(run_id, key, value) VALUES($1, $2, $3)", PgParams().text(run.id).text(k).text(v));
    }
    txn.commit();
  } catch (const PgError& e) {
    return to_status(e, "insert_run " + run.id);
  }
  return Status::Ok();
}

StatusOr<RunRecord> PgStore::get_run(const std::string& id) {
  try {
    auto c = pool_.lease();
    auto run = load_pg_run(*c, id);
    if (!run) return not_found(id);
    return std::move(*run);
  } catch (const PgError& e) {
    log_error("get_run " + id, e);
    return to_status(e, "get_run " + id);
  }
}

RunPage PgStore::list_runs(const RunQuery& q) {
  std::string where = " WHERE true";
  PgParams params;
  int n = 0;
  auto next = [&n] { return "$" + std::to_string(++n); };
  if (q.kind) {
    where += " AND kind = " + next();
    params.text(*q.kind);
  }
  if (q.owner) {
    where += " AND owner = " + next();
    params.text(*q.owner);
  }
  if (q.request_id) {
    where += " AND request_id = " + next();
    params.text(*q.request_id);
  }
  if (!q.states.empty()) {
    where += " AND state IN (";
    for (size_t i = 0; i < q.states.size(); ++i) {
      where += (i ? ", " : "") + next() + "::smallint";
      params.i64(static_cast<int64_t>(q.states[i]));
    }
    where += ")";
  }
  for (const auto& [k, v] : q.labels) {
    const std::string a = next(), b = next();
    where += " AND EXISTS (SELECT 1 FROM run_labels l WHERE l.run_id = runs.id AND l.key = " + a + " AND l.value = " + b + ")";
    params.text(k).text(v);
  }
  if (q.created_after) {
    where += " AND create_time > " + next() + "::bigint";
    params.i64(*q.created_after);
  }
  if (q.created_before) {
    where += " AND create_time < " + next() + "::bigint";
    params.i64(*q.created_before);
  }
  if (q.min_priority) {
    where += " AND priority >= " + next() + "::integer";
    params.i64(*q.min_priority);
  }
  // Every order ends in the unique id, so pages never overlap while the matching set is unchanged. COLLATE
  // "C": byte order, as SQLite compares text.
  const char* order = " ORDER BY create_time DESC, id COLLATE \"C\" DESC";
  if (q.order == RunQuery::Order::kCreateTimeAsc) order = " ORDER BY create_time ASC, id COLLATE \"C\" ASC";
  if (q.order == RunQuery::Order::kPriorityDesc) order = " ORDER BY priority DESC, create_time ASC, id COLLATE \"C\" ASC";

  // Keyset paging (store.h RunCursor): the rows strictly after the cursor in `order`; its parameters follow
  // the filter's, so the count (filter only) and the page share the numbering.
  std::string after;
  PgParams after_params;
  if (q.after) {
    const RunCursor& cur = *q.after;
    const std::string id_c = " COLLATE \"C\"";
    if (q.order == RunQuery::Order::kPriorityDesc) {
      const std::string p1 = next(), p2 = next(), t1 = next(), t2 = next(), i1 = next();
      after = " AND (priority < " + p1 + "::integer OR (priority = " + p2 + "::integer AND (create_time > " + t1 +
              "::bigint OR (create_time = " + t2 + "::bigint AND id" + id_c + " > " + i1 + "))))";
      after_params.i64(cur.priority).i64(cur.priority).i64(cur.create_time).i64(cur.create_time).text(cur.id);
    } else {
      const std::string cmp = q.order == RunQuery::Order::kCreateTimeDesc ? " < " : " > ";
      const std::string t1 = next(), t2 = next(), i1 = next();
      after.append(" AND (create_time").append(cmp).append(t1).append("::bigint OR (create_time = ").append(t2);
      after.append("::bigint AND id").append(id_c).append(cmp).append(i1).append("))");
      after_params.i64(cur.create_time).i64(cur.create_time).text(cur.id);
    }
  }

  RunPage page;
  try {
    auto c = pool_.lease();
    // One snapshot for the count and the page.
    PgTransaction txn(*c, "BEGIN ISOLATION LEVEL REPEATABLE READ READ ONLY");
    page.total = c->exec_once("SELECT count(*) FROM runs" + where, params).i64(0, 0);
    if (q.limit > 0) {
      PgParams page_params = params;
      page_params.append(after_params);
      const std::string lim = next(), off = next();
      page_params.i64(q.limit).i64(std::max<int64_t>(0, q.offset));
      PgResult rows = c->exec_once(std::string("SELECT ") + kRunColumns + " FROM runs" + where + after + order + " LIMIT " +
                                       lim + "::bigint OFFSET " + off + "::bigint",
                                   page_params);
      for (int i = 0; i < rows.rows(); ++i) page.runs.push_back(read_pg_run(rows, i));
      load_pg_labels(*c, &page.runs);
    }
    txn.commit();
  } catch (const PgError& e) {
    log_error("list_runs", e);
    return {};
  }
  return page;
}

Status PgStore::delete_run(const std::string& id) {
  if (closed_) return closed_error();
  try {
    auto c = pool_.lease();
    PgTransaction txn(*c);
    StatusOr<RunState> state = lock_run(*c, id);
    if (!state.ok()) return state.status();
    if (*state == RunState::kRunning || *state == RunState::kCancelling) {
      return wrong_state(id, *state, "cancel it and wait for it to end before deleting it");
    }
    // Labels, channels and chunks go with it (ON DELETE CASCADE).
    c->exec("DELETE FROM runs WHERE id = $1", PgParams().text(id));
    pg_notify_change(*c, id);
    txn.commit();
  } catch (const PgError& e) {
    return to_status(e, "delete_run " + id);
  }
  forget_writer(id);
  return Status::Ok();
}

StatusOr<int64_t> PgStore::prune_request_ids(Micros created_before) {
  if (closed_) return closed_error();
  try {
    auto c = pool_.lease();
    // As the SQLite store does (write_ops.cc): the runs stay, their request ids and hashes are forgotten.
    PgResult r = c->exec("UPDATE runs SET request_id = NULL, request_hash = '' WHERE request_id IS NOT NULL AND "
                         "create_time < $1::bigint",
                         PgParams().i64(created_before));
    return r.affected();
  } catch (const PgError& e) {
    return to_status(e, "prune_request_ids");
  }
}

// --- queue ---

std::optional<RunRecord> PgStore::claim_next_run(const std::vector<std::string>& skip_owners) {
  if (closed_) return std::nullopt;
  // The head of the queue, skipping rows another front-end is claiming this instant (SKIP LOCKED: it does
  // not wait for them, and never takes the same run), marked RUNNING with this store's lease, in one
  // statement. Served by the partial index runs_queue. A run submitted to a batch job waits for its worker.
  const std::string sql =
      std::string("UPDATE runs SET state = 2, start_time = fsdyn_now_us(), end_time = 0, attempt = attempt + 1, ") +
      kResetProgress +
      ", lease_owner = $1, lease_expires = fsdyn_now_us() + $2::bigint, writer_generation = 0 "
      "WHERE id = (SELECT id FROM runs WHERE state = 1 AND batch_job = '' AND NOT (owner = ANY($3::text[])) "
      "ORDER BY priority DESC, create_time, id COLLATE \"C\" LIMIT 1 FOR UPDATE SKIP LOCKED) AND state = 1 "
      "RETURNING " + kRunColumns;
  try {
    auto c = pool_.lease();
    PgTransaction txn(*c);
    PgResult r = c->exec(sql, PgParams().text(leases_->instance()).i64(leases_->lease_micros()).text(pg_text_array(skip_owners)));
    if (r.rows() == 0) {
      txn.commit();
      return std::nullopt;
    }
    std::vector<RunRecord> one{read_pg_run(r, 0)};
    load_pg_labels(*c, &one);
    pg_notify_change(*c, one[0].id);
    txn.commit();
    leases_->hold(one[0].id, one[0].attempt);
    return std::move(one[0]);
  } catch (const PgError& e) {
    log_error("claim_next_run", e);
    return std::nullopt;
  }
}

std::vector<std::string> PgStore::requeue_interrupted_runs(std::vector<std::string>* cancelled) {
  // Several front-ends share the queue: only runs whose holder is gone (lease expired, or given up by a
  // store that closed) are requeued, never a run another live front-end is running.
  std::vector<std::string> requeued, stopped;
  try {
    auto c = pool_.lease();
    Status st = pg_requeue_expired(*c, "requeued after restart (was RUNNING)", &requeued, &stopped);
    if (!st.ok()) {
      std::fprintf(stderr, "fsdyn storage: requeue_interrupted_runs: %s\n", st.message.c_str());
      return {};
    }
  } catch (const PgError& e) {
    log_error("requeue_interrupted_runs", e);
    return {};
  }
  if (cancelled) *cancelled = stopped;
  return requeued;
}

Status PgStore::requeue_run(const std::string& id, const std::string& note) {
  if (closed_) return closed_error();
  drain_writes_of(id);
  try {
    auto c = pool_.lease();
    PgTransaction txn(*c);
    StatusOr<RunState> state = lock_run(*c, id);
    if (!state.ok()) return state.status();
    if (*state != RunState::kRunning) return wrong_state(id, *state, "only a RUNNING run can be requeued");
    c->exec("DELETE FROM chunks WHERE run_id = $1", PgParams().text(id));
    c->exec("DELETE FROM channels WHERE run_id = $1", PgParams().text(id));
    c->exec(std::string("UPDATE runs SET state = 1, start_time = 0, ") + kResetProgress + ", " + kNoLease +
                ", note = $2 WHERE id = $1",
            PgParams().text(id).text(note));
    pg_notify_change(*c, id);
    txn.commit();
  } catch (const PgError& e) {
    return to_status(e, "requeue_run " + id);
  }
  leases_->release(id);
  forget_writer(id);
  return Status::Ok();
}

Status PgStore::request_cancel(const std::string& id, RunRecord* after) {
  if (closed_) return closed_error();
  try {
    auto c = pool_.lease();
    PgTransaction txn(*c);
    PgResult r = c->exec("SELECT state FROM runs WHERE id = $1 FOR UPDATE", PgParams().text(id));
    if (r.rows() == 0) return not_found(id);
    const auto state = static_cast<RunState>(r.i64(0, 0));
    switch (state) {
      case RunState::kQueued:
        c->exec("UPDATE runs SET state = 6, end_time = fsdyn_now_us(), error_code = 1, error_reason = 'CANCELLED', "
                "error_message = 'cancelled while queued' WHERE id = $1",
                PgParams().text(id));
        break;
      case RunState::kRunning:
        // The holder's lease keeper sees CANCELLING at its next heartbeat, at once through the NOTIFY below.
        c->exec("UPDATE runs SET state = 3 WHERE id = $1", PgParams().text(id));
        break;
      case RunState::kCancelling:
      case RunState::kCancelled:
        break;  // idempotent (docs/reference/service-conventions.md 2.3)
      case RunState::kSucceeded:
      case RunState::kFailed:
        return wrong_state(id, state, "a finished run cannot be cancelled");
    }
    if (after) *after = *load_pg_run(*c, id);
    if (state == RunState::kQueued || state == RunState::kRunning) pg_notify_change(*c, id);
    txn.commit();
  } catch (const PgError& e) {
    return to_status(e, "request_cancel " + id);
  }
  return Status::Ok();
}

int64_t PgStore::queued_count() {
  try {
    auto c = pool_.lease();
    return c->exec("SELECT count(*) FROM runs WHERE state = 1").i64(0, 0);
  } catch (const PgError& e) {
    log_error("queued_count", e);
    return 0;
  }
}

// --- reads ---

std::vector<ChannelRecord> PgStore::channels(const std::string& id) {
  std::vector<ChannelRecord> out;
  try {
    auto c = pool_.lease();
    PgResult r = c->exec("SELECT name, unit, description, samples FROM channels WHERE run_id = $1 ORDER BY channel_index",
                         PgParams().text(id));
    for (int i = 0; i < r.rows(); ++i) out.push_back({r.text(i, 0), r.text(i, 1), r.text(i, 2), r.i64(i, 3)});
  } catch (const PgError& e) {
    log_error("channels " + id, e);
    return {};
  }
  return out;
}

std::vector<Chunk> PgStore::read_chunks(const std::string& id, int64_t after_seq, const std::vector<int>& channel_filter,
                                        int64_t max_samples) {
  std::vector<Chunk> out;
  // Which chunks fit in max_samples is decided in the database (a running sum over the seq order, at least
  // one chunk), so the blobs of chunks past the limit are never sent. The inner LIMIT bounds that scan.
  std::string filter;
  PgParams p;
  p.text(id).i64(after_seq).i64(max_samples);
  if (!channel_filter.empty()) {
    std::string list = "{";
    for (size_t i = 0; i < channel_filter.size(); ++i) {
      if (i) list += ',';
      list += std::to_string(channel_filter[i]);  // not "," + ...: g++ 12 warns (-Wrestrict) on that concatenation
    }
    filter = " AND channel_index = ANY($4::integer[])";
    p.text(list + "}");
  }
  const std::string sql =
      "SELECT c.seq, c.channel_index, c.samples, c.t, c.v FROM chunks c WHERE c.run_id = $1 AND c.seq IN ("
      "SELECT seq FROM (SELECT seq, sum(samples) OVER (ORDER BY seq) AS upto, row_number() OVER (ORDER BY seq) AS k "
      "FROM (SELECT seq, samples FROM chunks WHERE run_id = $1 AND seq > $2::bigint" + filter +
      " ORDER BY seq LIMIT 16384) w) s WHERE upto <= $3::bigint OR k = 1) ORDER BY c.seq";
  try {
    auto c = pool_.lease();
    PgResult r = c->exec(sql, p);
    for (int i = 0; i < r.rows(); ++i) {
      Chunk ch;
      ch.seq = r.i64(i, 0);
      ch.channel_index = static_cast<int>(r.i64(i, 1));
      const auto n = static_cast<size_t>(r.i64(i, 2));
      // A malformed chunk (blob size != 8 n) comes back with its seq and no samples, so a stream can pass it.
      if (!unpack_f64le(r.bytes(i, 3), n, &ch.t) || !unpack_f64le(r.bytes(i, 4), n, &ch.v)) {
        ch.t.clear();
        ch.v.clear();
      }
      out.push_back(std::move(ch));
    }
  } catch (const PgError& e) {
    log_error("read_chunks " + id, e);
  }
  return out;
}

Status PgStore::read_series(const std::string& id, int channel_index, double t0, double t1, std::vector<double>* t,
                            std::vector<double>* v) {
  t->clear();
  v->clear();
  if (std::isnan(t0) || std::isnan(t1)) return Status::InvalidArgument("t0, t1: must not be NaN");
  if (t0 > t1) {
    return Status::InvalidArgument("t0: must be <= t1, got t0 = " + std::to_string(t0) + ", t1 = " + std::to_string(t1));
  }
  try {
    auto c = pool_.lease();
    // A channel's chunks hold increasing, non-overlapping time ranges, so those overlapping [t0, t1] are the
    // last one starting before t0 plus those starting in [t0, t1]: one range scan on chunks_time.
    const std::string window =
        " FROM chunks WHERE run_id = $1 AND channel_index = $2::integer AND t_begin >= coalesce((SELECT max(t_begin) "
        "FROM chunks WHERE run_id = $1 AND channel_index = $2::integer AND t_begin < $3::float8), $3::float8) "
        "AND t_begin <= $4::float8";
    const PgParams params = PgParams().text(id).i64(channel_index).f64(t0).f64(t1);
    // Existence, and the samples in the window: the output is reserved once (growing it costs twice the
    // memory traffic and, on a VM where a page fault is expensive, most of the read time).
    PgResult head = c->exec("SELECT (SELECT count(*) FROM runs WHERE id = $1), (SELECT count(*) FROM channels WHERE "
                            "run_id = $1 AND channel_index = $2::integer), (SELECT coalesce(sum(samples), 0)::bigint" +
                                window + ")",
                            params);
    if (head.i64(0, 0) == 0) return not_found(id);
    if (head.i64(0, 1) == 0) return Status::NotFound("run " + id + " has no channel index " + std::to_string(channel_index));
    reserve_large(t, static_cast<size_t>(head.i64(0, 2)));
    reserve_large(v, static_cast<size_t>(head.i64(0, 2)));
    std::vector<double> ct;
    Status bad;
    // Row by row (single-row mode): one chunk's blobs in memory at a time, decoded straight into the output.
    c->exec_each("SELECT seq, samples, t_end, t, v, t_begin" + window + " ORDER BY t_begin, seq", params,
                 [&](const PgResult& r) {
                   const double t_end = r.f64(0, 2);
                   if (!bad.ok() || t_end < t0) return;  // the chunk before t0 may end before it
                   const auto n = static_cast<size_t>(r.i64(0, 1));
                   std::string_view tb = r.bytes(0, 3), vb = r.bytes(0, 4);
                   if (tb.size() != 8 * n || vb.size() != 8 * n) {
                     bad = Status::DataLoss("run " + id + ": chunk seq " + std::to_string(r.i64(0, 0)) +
                                            " has blobs that do not hold " + std::to_string(n) + " float64 samples");
                     return;
                   }
                   size_t a = 0, b = n;
                   if (r.f64(0, 5) < t0 || t_end > t1) {
                     ct.clear();
                     unpack_f64le(tb, n, &ct);
                     a = static_cast<size_t>(std::lower_bound(ct.begin(), ct.end(), t0) - ct.begin());
                     b = static_cast<size_t>(std::upper_bound(ct.begin() + static_cast<std::ptrdiff_t>(a), ct.end(), t1) -
                                             ct.begin());
                   }
                   unpack_f64le(tb.substr(8 * a, 8 * (b - a)), b - a, t);
                   unpack_f64le(vb.substr(8 * a, 8 * (b - a)), b - a, v);
                 });
    if (!bad.ok()) {
      t->clear();
      v->clear();
      return bad;
    }
  } catch (const PgError& e) {
    t->clear();
    v->clear();
    return to_status(e, "read_series " + id);
  }
  return Status::Ok();
}

std::optional<std::pair<RunState, int64_t>> PgStore::state_and_seq(const std::string& id) {
  try {
    auto c = pool_.lease();
    PgResult r = c->exec("SELECT state, last_seq FROM runs WHERE id = $1", PgParams().text(id));
    if (r.rows() == 0) return std::nullopt;
    return std::make_pair(static_cast<RunState>(r.i64(0, 0)), r.i64(0, 1));
  } catch (const PgError& e) {
    log_error("wait_for_change " + id, e);
    return std::nullopt;
  }
}

int64_t PgStore::wait_for_change(const std::string& id, int64_t after_seq,
                                 std::chrono::steady_clock::time_point deadline) {
  // Read the notification counter before the run, so a NOTIFY between the read and the wait is not missed.
  uint64_t gen = notifier_->generation();
  auto initial = state_and_seq(id);
  if (!initial) return -1;
  if (initial->second > after_seq || is_terminal(initial->first)) return initial->second;
  for (;;) {
    const auto now = std::chrono::steady_clock::now();
    if (now >= deadline) return initial->second;
    gen = notifier_->wait(gen, std::min(deadline, now + kPollInterval));
    auto now_state = state_and_seq(id);
    if (!now_state) return -1;
    if (now_state->second > after_seq || now_state->first != initial->first) return now_state->second;
  }
}

std::string PgStore::integrity_check() {
  // PostgreSQL checks its own pages (and amcheck exists for indexes); what only fsdyn can check is its
  // invariants: every chunk's blobs hold 8 bytes per sample, and each channel's count equals its chunks'.
  try {
    auto c = pool_.lease();
    const int64_t bad = c->exec("SELECT count(*) FROM chunks WHERE length(t) <> 8 * samples OR length(v) <> 8 * samples").i64(0, 0);
    const int64_t off = c->exec(
        "SELECT count(*) FROM channels ch WHERE samples <> coalesce((SELECT sum(samples) FROM chunks c WHERE "
        "c.run_id = ch.run_id AND c.channel_index = ch.channel_index), 0)").i64(0, 0);
    if (bad == 0 && off == 0) return "ok";
    return std::to_string(bad) + " chunks with malformed blobs; " + std::to_string(off) +
           " channels whose sample count differs from their chunks";
  } catch (const PgError& e) {
    return std::string("integrity check failed to run: ") + e.what();
  }
}

void PgStore::close() {
  std::call_once(close_once_, [this] {
    closed_ = true;
    std::vector<std::shared_ptr<WriterBuffer>> live;
    {
      std::lock_guard lock(writers_mu_);
      for (auto& [id, weak] : writers_) {
        if (auto b = weak.lock()) live.push_back(std::move(b));
      }
    }
    for (auto& b : live) {
      std::lock_guard lock(b->mu);
      pg_cut_locked(*b, *queue_, true);
    }
    queue_->close();
    notifier_->stop();
    leases_->stop();
  });
}

}  // namespace fsdyn::storage::detail
