#include "storage/sqlite_store.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <variant>

#include "storage/codec.h"
#include "storage/migrations.h"
#include "storage/run_rows.h"
#include "storage/write_ops.h"

namespace fsdyn::storage::detail {
namespace {

// Methods whose signature carries no Status (get_run, list_runs, ...) report SQLite failures here and return
// an empty result; the message names the operation and the SQLite error.
void log_error(const std::string& what, const SqlError& e) {
  std::fprintf(stderr, "fsdyn storage: %s: %s\n", what.c_str(), e.what());
}

Status validate_options(const std::string& path, const StoreOptions& o) {
  std::string problems;
  auto add = [&](const std::string& p) { problems += (problems.empty() ? "" : "; ") + p; };
  if (path.empty()) add("path: must not be empty");
  if (path == ":memory:" || path.rfind("file::memory:", 0) == 0) {
    add("path: in-memory databases are not supported (readers need their own connections)");
  }
  if (o.chunk_samples < 1 || o.chunk_samples > (1 << 16)) {
    add("options.chunk_samples: must be in [1, 65536], got " + std::to_string(o.chunk_samples));
  }
  if (o.flush_interval.count() <= 0) add("options.flush_interval: must be > 0 ms");
  if (o.first_chunk_samples < 0) add("options.first_chunk_samples: must be >= 0");
  if (o.busy_timeout.count() < 0) add("options.busy_timeout: must be >= 0 ms");
  if (o.max_queued_bytes <= 0) add("options.max_queued_bytes: must be > 0");
  if (o.max_bytes < 0) add("options.max_bytes: must be >= 0");
  if (o.max_idle_readers < 0) add("options.max_idle_readers: must be >= 0");
  return problems.empty() ? Status::Ok() : Status::InvalidArgument(problems);
}

std::string check_result(Db& db, const char* pragma) {
  Stmt s(db.raw(), pragma);
  std::string out;
  while (s.step()) {
    if (!out.empty()) out += '\n';
    out += s.text(0);
  }
  return out;
}

using Param = std::variant<int64_t, std::string>;

void bind_all(Stmt& s, const std::vector<Param>& params) {
  for (size_t i = 0; i < params.size(); ++i) {
    int index = static_cast<int>(i) + 1;
    if (const auto* v = std::get_if<int64_t>(&params[i])) {
      s.bind(index, *v);
    } else {
      s.bind(index, std::string_view(std::get<std::string>(params[i])));
    }
  }
}

}  // namespace

std::unique_ptr<Store> SqliteStore::open(const std::string& path, const StoreOptions& options, Status* status) {
  Status local;
  Status& st = status ? *status : local;
  st = validate_options(path, options);
  if (!st.ok()) return nullptr;
  std::unique_ptr<Db> db;
  try {
    db = std::make_unique<Db>(path, true);
    sqlite3_busy_timeout(db->raw(), static_cast<int>(options.busy_timeout.count()));
    // The page size only takes effect on an empty file and cannot change once in WAL mode
    // (docs/reference/service-conventions.md 3.2): 16 KiB pages suit 64 KiB chunk blobs.
    if (db->query_text("PRAGMA page_count") == "0") db->exec("PRAGMA page_size = 16384");
    std::string mode = db->query_text("PRAGMA journal_mode = WAL");
    if (mode != "wal") {
      st = Status::Internal("database " + path + ": cannot switch to WAL (journal_mode is " + mode + ")");
      return nullptr;
    }
    // An 8 MiB page cache: the writer mostly appends chunk blobs that are never read back through it, so a
    // bigger cache fills with cold blob pages and only raises resident memory (issue 8); the b-tree interior
    // and index pages it does reuse fit easily.
    db->exec(
        "PRAGMA synchronous = NORMAL; PRAGMA foreign_keys = ON; PRAGMA temp_store = MEMORY; "
        "PRAGMA cache_size = -8192");
    st = migrate(*db);
    if (!st.ok()) return nullptr;
    if (options.max_bytes > 0) {
      // Per connection; only the writer grows the file. At least the pages in use, so that the open works.
      const int64_t page = std::stoll(db->query_text("PRAGMA page_size"));
      const int64_t pages = std::max<int64_t>(options.max_bytes / page, std::stoll(db->query_text("PRAGMA page_count")));
      db->exec("PRAGMA max_page_count = " + std::to_string(pages));
    }
    if (options.open_check != StoreOptions::OpenCheck::kNone) {
      const bool full = options.open_check == StoreOptions::OpenCheck::kFull;
      std::string result = check_result(*db, full ? "PRAGMA integrity_check" : "PRAGMA quick_check");
      if (result != "ok") {
        st = Status::DataLoss("database " + path + " failed its " + (full ? "integrity" : "quick") +
                              " check: " + result);
        return nullptr;
      }
    }
  } catch (const SqlError& e) {
    st = to_status(e, "opening database " + path);
    return nullptr;
  }
  std::unique_ptr<SqliteStore> store(new SqliteStore(path, options, std::move(db)));
  store->queue_->start([s = store.get()] { s->flush_stale_writers(); });
  st = Status::Ok();
  return store;
}

SqliteStore::SqliteStore(std::string path, const StoreOptions& options, std::unique_ptr<Db> writer)
    : path_(std::move(path)),
      options_(options),
      queue_(std::make_shared<WriteQueue>(
          std::move(writer),
          WriteQueue::Options{options.max_queued_bytes,
                              std::max(std::chrono::milliseconds(1), options.flush_interval / 2), 4096, 32 << 20})),
      readers_(path_, options.busy_timeout, options.max_idle_readers) {}

SqliteStore::~SqliteStore() { close(); }

// --- runs ---

Status SqliteStore::insert_run(const RunRecord& run, std::optional<RunRecord>* existing) {
  auto result = std::make_shared<std::optional<RunRecord>>();
  Status st = queue_->call([&run, result](WriterState& w) { return op_insert_run(w, run, result.get()); });
  if (existing) *existing = st.ok() ? *result : std::nullopt;
  return st;
}

StatusOr<RunRecord> SqliteStore::get_run(const std::string& id) {
  try {
    auto db = readers_.lease();
    ReadTransaction txn(*db);
    auto run = load_run(*db, id);
    if (!run) return Status::NotFound("run " + id + " not found");
    return std::move(*run);
  } catch (const SqlError& e) {
    log_error("get_run " + id, e);
    return to_status(e, "get_run " + id);
  }
}

RunPage SqliteStore::list_runs(const RunQuery& q) {
  std::string where = " WHERE 1 = 1";
  std::vector<Param> params;
  if (q.kind) {
    where += " AND kind = ?";
    params.emplace_back(*q.kind);
  }
  if (q.owner) {
    where += " AND owner = ?";
    params.emplace_back(*q.owner);
  }
  if (q.request_id) {
    where += " AND request_id = ?";
    params.emplace_back(*q.request_id);
  }
  if (!q.states.empty()) {
    where += " AND state IN (";
    for (size_t i = 0; i < q.states.size(); ++i) {
      where += i ? ", ?" : "?";
      params.emplace_back(static_cast<int64_t>(q.states[i]));
    }
    where += ")";
  }
  for (const auto& [k, v] : q.labels) {
    where += " AND EXISTS (SELECT 1 FROM run_labels l WHERE l.run_id = runs.id AND l.key = ? AND l.value = ?)";
    params.emplace_back(k);
    params.emplace_back(v);
  }
  if (q.created_after) {
    where += " AND create_time > ?";
    params.emplace_back(*q.created_after);
  }
  if (q.created_before) {
    where += " AND create_time < ?";
    params.emplace_back(*q.created_before);
  }
  if (q.min_priority) {
    where += " AND priority >= ?";
    params.emplace_back(static_cast<int64_t>(*q.min_priority));
  }
  // Every order ends in a unique key (id), so pages never overlap while the matching set is unchanged.
  const char* order = " ORDER BY create_time DESC, id DESC";
  if (q.order == RunQuery::Order::kCreateTimeAsc) order = " ORDER BY create_time ASC, id ASC";
  if (q.order == RunQuery::Order::kPriorityDesc) order = " ORDER BY priority DESC, create_time ASC, id ASC";

  RunPage page;
  try {
    auto db = readers_.lease();
    ReadTransaction txn(*db);
    {
      Stmt count(db->raw(), "SELECT count(*) FROM runs" + where);
      bind_all(count, params);
      if (count.step()) page.total = count.int64(0);
    }
    if (q.limit > 0) {
      Stmt rows(db->raw(), std::string("SELECT ") + kRunColumns + " FROM runs" + where + order + " LIMIT ? OFFSET ?");
      bind_all(rows, params);
      int next = static_cast<int>(params.size()) + 1;
      rows.bind(next, static_cast<int64_t>(q.limit)).bind(next + 1, std::max<int64_t>(0, q.offset));
      while (rows.step()) page.runs.push_back(read_run_columns(rows));
    }
    for (auto& r : page.runs) load_labels(*db, &r);
  } catch (const SqlError& e) {
    log_error("list_runs", e);
    return {};
  }
  return page;
}

Status SqliteStore::delete_run(const std::string& id) {
  Status st = queue_->call([&id](WriterState& w) { return op_delete_run(w, id); });
  if (st.ok()) {
    std::lock_guard lock(writers_mu_);
    writers_.erase(id);
  }
  return st;
}

// --- queue ---

std::optional<RunRecord> SqliteStore::claim_next_run(const std::vector<std::string>& skip_owners) {
  std::optional<RunRecord> claimed;
  Status st = queue_->call([&](WriterState& w) { return op_claim_next_run(w, skip_owners, &claimed); });
  if (!st.ok()) {
    std::fprintf(stderr, "fsdyn storage: claim_next_run: %s\n", st.message.c_str());
    return std::nullopt;
  }
  return claimed;
}

std::vector<std::string> SqliteStore::requeue_interrupted_runs(std::vector<std::string>* cancelled) {
  std::vector<std::string> requeued, stopped;
  Status st = queue_->call([&](WriterState& w) {
    requeued.clear();
    stopped.clear();
    return op_requeue_interrupted(w, &requeued, &stopped);
  });
  if (!st.ok()) {
    std::fprintf(stderr, "fsdyn storage: requeue_interrupted_runs: %s\n", st.message.c_str());
    return {};
  }
  if (cancelled) *cancelled = stopped;
  return requeued;
}

Status SqliteStore::requeue_run(const std::string& id, const std::string& note) {
  Status st = queue_->call([&](WriterState& w) { return op_requeue_run(w, id, note); });
  if (st.ok()) {
    std::lock_guard lock(writers_mu_);
    writers_.erase(id);
  }
  return st;
}

Status SqliteStore::request_cancel(const std::string& id, RunRecord* after) {
  RunRecord result;
  Status st = queue_->call([&](WriterState& w) { return op_request_cancel(w, id, &result); });
  if (st.ok() && after) *after = std::move(result);
  return st;
}

int64_t SqliteStore::queued_count() {
  try {
    auto db = readers_.lease();
    auto s = db->use("SELECT count(*) FROM runs WHERE state = ?");
    s->bind(1, static_cast<int>(RunState::kQueued));
    return s->step() ? s->int64(0) : 0;
  } catch (const SqlError& e) {
    log_error("queued_count", e);
    return 0;
  }
}

// --- results ---

std::unique_ptr<RunWriter> SqliteStore::begin_results(const std::string& id, const std::vector<ChannelRecord>& channels,
                                                      Status* status) {
  Status local;
  Status& st = status ? *status : local;
  st = validate_channels(channels);
  if (!st.ok()) return nullptr;
  const uint64_t generation = next_generation_.fetch_add(1);
  st = queue_->call([&](WriterState& w) { return op_begin_results(w, id, channels, generation); });
  if (!st.ok()) return nullptr;
  auto buffer =
      std::make_shared<WriterBuffer>(id, generation, static_cast<int>(channels.size()),
                                               options_.chunk_samples, options_.first_chunk_samples);
  {
    std::lock_guard lock(writers_mu_);
    writers_[id] = buffer;
  }
  return std::make_unique<RunWriterImpl>(queue_, std::move(buffer));
}

void SqliteStore::update_progress(const std::string& id, const Progress& progress) {
  Progress p = progress;
  if (p.update_time == 0) p.update_time = now_micros();
  {
    std::lock_guard lock(progress_mu_);
    auto [it, inserted] = pending_progress_.insert_or_assign(id, p);
    if (!inserted) return;  // an update for this run is already queued: it will carry the newest value
  }
  WriteOp op;
  op.apply = [this, id](WriterState& w) {
    Progress newest;
    {
      std::lock_guard lock(progress_mu_);
      auto it = pending_progress_.find(id);
      if (it == pending_progress_.end()) return Status::Ok();
      newest = it->second;
      pending_progress_.erase(it);
    }
    return op_update_progress(w, id, newest);
  };
  if (!queue_->submit(std::move(op), false)) {
    std::lock_guard lock(progress_mu_);
    pending_progress_.erase(id);
  }
}

Status SqliteStore::finish_run(const std::string& id, RunState state, const RunError& error,
                               const std::string& summary) {
  flush_writer_of(id);  // queued before the state change: its samples commit first
  Status st = queue_->call([&](WriterState& w) { return op_finish_run(w, id, state, error, summary); });
  if (st.ok()) {
    std::lock_guard lock(writers_mu_);
    writers_.erase(id);
  }
  return st;
}

void SqliteStore::flush_writer_of(const std::string& id) {
  std::shared_ptr<WriterBuffer> buffer;
  {
    std::lock_guard lock(writers_mu_);
    auto it = writers_.find(id);
    if (it != writers_.end()) buffer = it->second.lock();
  }
  if (!buffer) return;
  std::lock_guard lock(buffer->mu);
  cut_locked(*buffer, *queue_, true);
}

void SqliteStore::flush_stale_writers() {
  const auto now = std::chrono::steady_clock::now();
  std::vector<std::shared_ptr<WriterBuffer>> live;
  {
    std::lock_guard lock(writers_mu_);
    for (auto it = writers_.begin(); it != writers_.end();) {
      if (auto b = it->second.lock()) {
        live.push_back(std::move(b));
        ++it;
      } else {
        it = writers_.erase(it);
      }
    }
  }
  for (auto& b : live) {
    // try_lock: a worker holding its buffer is appending (or waiting for queue space); it cuts full chunks
    // itself and this tick comes back soon. The writer thread must never wait for queue space itself.
    std::unique_lock lock(b->mu, std::try_to_lock);
    if (lock.owns_lock() && !b->t.empty() && now - b->first_row_time >= options_.flush_interval) {
      cut_locked(*b, *queue_, false);
    }
  }
}

// --- reads ---

std::vector<ChannelRecord> SqliteStore::channels(const std::string& id) {
  std::vector<ChannelRecord> out;
  try {
    auto db = readers_.lease();
    auto s = db->use("SELECT name, unit, description, samples FROM channels WHERE run_id = ? ORDER BY channel_index");
    s->bind(1, std::string_view(id));
    while (s->step()) out.push_back({s->text(0), s->text(1), s->text(2), s->int64(3)});
  } catch (const SqlError& e) {
    log_error("channels " + id, e);
    return {};
  }
  return out;
}

std::vector<Chunk> SqliteStore::read_chunks(const std::string& id, int64_t after_seq,
                                            const std::vector<int>& channel_filter, int64_t max_samples) {
  std::vector<Chunk> out;
  // The channel filter is part of the SQL: SQLite evaluates WHERE before it materializes the result columns,
  // so rows of other channels cost no blob I/O (a filter applied after step() would read every blob).
  std::string sql = "SELECT seq, channel_index, samples, t, v FROM chunks WHERE run_id = ? AND seq > ?";
  if (!channel_filter.empty()) {
    sql += " AND channel_index IN (";
    for (size_t i = 0; i < channel_filter.size(); ++i) sql += i ? ", ?" : "?";
    sql += ")";
  }
  sql += " ORDER BY seq";  // served by chunks_seq (run_id, seq)
  try {
    auto db = readers_.lease();
    auto s = db->use(sql);  // one cached statement per filter size
    s->bind(1, std::string_view(id)).bind(2, after_seq);
    for (size_t i = 0; i < channel_filter.size(); ++i) s->bind(static_cast<int>(i) + 3, channel_filter[i]);
    int64_t total = 0;
    while (s->step()) {
      const int64_t n = s->int64(2);
      if (!out.empty() && total + n > max_samples) break;
      Chunk c;
      c.seq = s->int64(0);
      c.channel_index = static_cast<int>(s->int64(1));
      // A malformed chunk (blob size != 8 n) comes back with its seq and no samples, so a stream can pass it.
      if (!unpack_f64le(s->blob(3), static_cast<size_t>(n), &c.t) ||
          !unpack_f64le(s->blob(4), static_cast<size_t>(n), &c.v)) {
        c.t.clear();
        c.v.clear();
      }
      total += n;
      out.push_back(std::move(c));
    }
  } catch (const SqlError& e) {
    log_error("read_chunks " + id, e);
  }
  return out;
}

Status SqliteStore::read_series(const std::string& id, int channel_index, double t0, double t1,
                                std::vector<double>* t, std::vector<double>* v) {
  t->clear();
  v->clear();
  if (std::isnan(t0) || std::isnan(t1)) return Status::InvalidArgument("t0, t1: must not be NaN");
  if (t0 > t1) {
    return Status::InvalidArgument("t0: must be <= t1, got t0 = " + std::to_string(t0) + ", t1 = " + std::to_string(t1));
  }
  try {
    auto db = readers_.lease();
    ReadTransaction txn(*db);
    {
      auto s = db->use("SELECT (SELECT count(*) FROM runs WHERE id = ?1), "
                       "(SELECT count(*) FROM channels WHERE run_id = ?1 AND channel_index = ?2)");
      s->bind(1, std::string_view(id)).bind(2, static_cast<int64_t>(channel_index));
      s->step();
      if (s->int64(0) == 0) return Status::NotFound("run " + id + " not found");
      if (s->int64(1) == 0) {
        return Status::NotFound("run " + id + " has no channel index " + std::to_string(channel_index));
      }
    }
    // Chunks of one channel hold increasing, non-overlapping time ranges (t does not decrease), so the chunks
    // overlapping [t0, t1] are the last one starting before t0 plus those starting in [t0, t1]: two index range
    // scans on chunks_time (run_id, channel_index, t_begin).
    double lower = t0;
    {
      auto s = db->use(
          "SELECT t_begin FROM chunks WHERE run_id = ? AND channel_index = ? AND t_begin < ? "
          "ORDER BY t_begin DESC LIMIT 1");
      s->bind(1, std::string_view(id)).bind(2, static_cast<int64_t>(channel_index)).bind(3, t0);
      if (s->step()) lower = s->real(0);
    }
    // Reserve the output once: an upper bound of the samples kept (edge chunks are trimmed below). Growing
    // the vectors instead costs twice the memory traffic and, on a VM where a page fault is expensive, most
    // of the read time.
    {
      auto n = db->use(
          "SELECT coalesce(sum(samples), 0) FROM chunks WHERE run_id = ? AND channel_index = ? AND t_begin >= ? "
          "AND t_begin <= ?");
      n->bind(1, std::string_view(id)).bind(2, static_cast<int64_t>(channel_index)).bind(3, lower).bind(4, t1);
      if (n->step()) {
        reserve_large(t, static_cast<size_t>(n->int64(0)));
        reserve_large(v, static_cast<size_t>(n->int64(0)));
      }
    }
    // ORDER BY t_begin, id (not seq): the index chunks_time ends in the rowid id, so this order needs no sort,
    // whereas a sort on seq would copy every blob into a temporary b-tree (3x slower). Within a run, id order
    // is seq order: both grow with every insert (a new rowid is always above every existing one).
    auto s = db->use(
        "SELECT seq, samples, t_end, t, v, t_begin FROM chunks WHERE run_id = ? AND channel_index = ? "
        "AND t_begin >= ? AND t_begin <= ? ORDER BY t_begin, id");
    s->bind(1, std::string_view(id)).bind(2, static_cast<int64_t>(channel_index)).bind(3, lower).bind(4, t1);
    std::vector<double> ct;
    while (s->step()) {
      const double t_end = s->real(2);
      if (t_end < t0) continue;  // the chunk before t0 may end before it
      const auto n = static_cast<size_t>(s->int64(1));
      std::string_view tb = s->blob(3), vb = s->blob(4);
      if (tb.size() != 8 * n || vb.size() != 8 * n) {
        t->clear();
        v->clear();
        return Status::DataLoss("run " + id + ": chunk seq " + std::to_string(s->int64(0)) +
                                " has blobs that do not hold " + std::to_string(n) + " float64 samples");
      }
      size_t a = 0, b = n;
      if (s->real(5) < t0 || t_end > t1) {
        // An edge chunk: find the kept range by binary search in its (sorted) time axis.
        ct.clear();
        unpack_f64le(tb, n, &ct);
        a = static_cast<size_t>(std::lower_bound(ct.begin(), ct.end(), t0) - ct.begin());
        b = static_cast<size_t>(std::upper_bound(ct.begin() + static_cast<std::ptrdiff_t>(a), ct.end(), t1) - ct.begin());
      }
      // Decode the kept range straight from the blobs into the output.
      unpack_f64le(tb.substr(8 * a, 8 * (b - a)), b - a, t);
      unpack_f64le(vb.substr(8 * a, 8 * (b - a)), b - a, v);
    }
  } catch (const SqlError& e) {
    t->clear();
    v->clear();
    return to_status(e, "read_series " + id);
  }
  return Status::Ok();
}

std::optional<std::pair<RunState, int64_t>> SqliteStore::state_and_seq(const std::string& id) {
  try {
    auto db = readers_.lease();
    auto s = db->use("SELECT state, last_seq FROM runs WHERE id = ?");
    s->bind(1, std::string_view(id));
    if (!s->step()) return std::nullopt;
    return std::make_pair(static_cast<RunState>(s->int64(0)), s->int64(1));
  } catch (const SqlError& e) {
    log_error("wait_for_change " + id, e);
    return std::nullopt;
  }
}

int64_t SqliteStore::wait_for_change(const std::string& id, int64_t after_seq,
                                     std::chrono::steady_clock::time_point deadline) {
  // Read the commit counter before the run, so a commit between the read and the wait is not missed.
  uint64_t gen = queue_->commit_generation();
  auto initial = state_and_seq(id);
  if (!initial) return -1;
  if (initial->second > after_seq || is_terminal(initial->first)) return initial->second;
  for (;;) {
    if (std::chrono::steady_clock::now() >= deadline) return initial->second;
    uint64_t next = queue_->wait_commit(gen, deadline);
    auto now_state = state_and_seq(id);
    if (!now_state) return -1;
    if (now_state->second > after_seq || now_state->first != initial->first) return now_state->second;
    if (next == gen) return now_state->second;  // deadline passed or the store closed
    gen = next;
  }
}

std::string SqliteStore::integrity_check() {
  try {
    auto db = readers_.lease();
    return check_result(*db, "PRAGMA integrity_check");
  } catch (const SqlError& e) {
    return std::string("integrity check failed to run: ") + e.what();
  }
}

void SqliteStore::close() {
  std::vector<std::shared_ptr<WriterBuffer>> live;
  {
    std::lock_guard lock(writers_mu_);
    for (auto& [id, weak] : writers_) {
      if (auto b = weak.lock()) live.push_back(std::move(b));
    }
  }
  for (auto& b : live) {
    std::lock_guard lock(b->mu);
    cut_locked(*b, *queue_, true);
  }
  queue_->close();
}

}  // namespace fsdyn::storage::detail
