// The results half of PgStore (postgres_store.h): begin_results, the chunk writes of PgRunWriter, progress
// and finish_run (docs/storage.md "PostgreSQL: writing results").
#include <cmath>
#include <limits>

#include "storage/codec.h"
#include "storage/postgres_store.h"
#include "storage/write_ops.h"

namespace fsdyn::storage::detail {
namespace {

void put_be32(std::string* out, uint32_t v) {
  for (int shift = 24; shift >= 0; shift -= 8) out->push_back(static_cast<char>((v >> shift) & 0xff));
}

// A one-dimensional bytea[] in PostgreSQL's binary array format (ndim, has-null flag, element type oid, then
// the dimension and lower bound, then each element as its length and bytes; all integers big-endian).
std::string bytea_array(const std::vector<std::pair<const void*, size_t>>& items) {
  constexpr uint32_t kByteaOid = 17;
  std::string out;
  size_t total = 20;
  for (const auto& [p, n] : items) total += 4 + n;
  out.reserve(total);
  put_be32(&out, 1);
  put_be32(&out, 0);
  put_be32(&out, kByteaOid);
  put_be32(&out, static_cast<uint32_t>(items.size()));
  put_be32(&out, 1);
  for (const auto& [p, n] : items) {
    put_be32(&out, static_cast<uint32_t>(n));
    out.append(static_cast<const char*>(p), n);
  }
  return out;
}

// Inserts one chunk batch in one statement (one round trip however many channels). Its seq numbers come
// from the UPDATE of runs.last_seq, which matches only while the batch's writer is the run's current one
// (writer_generation) and the run is RUNNING or CANCELLING: a retired writer's chunks are dropped, and seq
// numbers stay strictly increasing across front-ends. The value arrays travel as one binary bytea[]. (Every
// data-modifying CTE runs whether or not the final SELECT reads it.)
constexpr const char* kInsertChunks = R"sql(
WITH s AS (
  UPDATE runs SET last_seq = last_seq + $3::bigint
  WHERE id = $1 AND writer_generation = $2::bigint AND state IN (2, 3)
  RETURNING last_seq - $3::bigint AS base),
ins AS (
  INSERT INTO chunks(run_id, seq, channel_index, samples, t_begin, t_end, t, v)
  SELECT $1, s.base + c.k, (c.k - 1)::integer, $4::integer, $5::float8, $6::float8, $7::bytea, c.v
  FROM s, unnest($8::bytea[]) WITH ORDINALITY AS c(v, k)
  RETURNING 1),
ch AS (
  UPDATE channels SET samples = samples + $4::integer WHERE run_id = $1 AND EXISTS (SELECT 1 FROM s) RETURNING 1)
SELECT count(*) FROM ins
)sql";

Status insert_chunk_batch(PgConn& c, const ChunkBatch& b, std::set<std::string>* touched) {
  if (b.t.empty()) return Status::Ok();
  const size_t n = b.t.size();
  // NaN bounds become open ones, as in SQLite (write_ops.cc), so that range reads still find the chunk.
  const double t_begin = std::isnan(b.t.front()) ? -std::numeric_limits<double>::infinity() : b.t.front();
  const double t_end = std::isnan(b.t.back()) ? std::numeric_limits<double>::infinity() : b.t.back();
  std::string t_packed;
  std::vector<std::string> v_packed;
  const void* t_bytes = b.t.data();
  std::vector<std::pair<const void*, size_t>> values;
  if constexpr (!host_is_packed_f64le()) {
    pack_f64le(b.t.data(), n, &t_packed);
    t_bytes = t_packed.data();
    v_packed.resize(b.v.size());
  }
  for (size_t ch = 0; ch < b.v.size(); ++ch) {
    const void* v_bytes = b.v[ch].data();
    if constexpr (!host_is_packed_f64le()) {
      pack_f64le(b.v[ch].data(), n, &v_packed[ch]);
      v_bytes = v_packed[ch].data();
    }
    values.emplace_back(v_bytes, 8 * n);
  }
  const std::string array = bytea_array(values);
  PgResult r = c.exec(kInsertChunks, PgParams()
                                         .text(b.run_id)
                                         .i64(static_cast<int64_t>(b.generation))
                                         .i64(static_cast<int64_t>(b.v.size()))
                                         .i64(static_cast<int64_t>(n))
                                         .f64(t_begin)
                                         .f64(t_end)
                                         .bytes(t_bytes, 8 * n)
                                         .bytes(array));
  if (r.i64(0, 0) > 0) touched->insert(b.run_id);  // 0: a retired writer's batch, dropped
  return Status::Ok();
}

}  // namespace

void pg_cut_locked(WriterBuffer& b, PgWriteQueue& queue, bool backpressure) {
  if (b.t.empty()) return;
  b.cut_any = true;
  auto batch = std::make_shared<ChunkBatch>();
  batch->run_id = b.run_id;
  batch->generation = b.generation;
  batch->t = std::move(b.t);
  batch->v = std::move(b.v);
  b.t.clear();
  b.t.reserve(static_cast<size_t>(b.chunk_samples));
  b.v.assign(static_cast<size_t>(b.channels), {});
  for (auto& col : b.v) col.reserve(static_cast<size_t>(b.chunk_samples));
  PgWriteOp op;
  op.bytes = batch->bytes();
  op.apply = [batch](PgConn& c, std::set<std::string>* touched) { return insert_chunk_batch(c, *batch, touched); };
  std::weak_ptr<WriterBuffer> weak = b.weak_from_this();
  op.done = [weak](const Status& st) {
    if (st.ok()) return;
    if (auto buffer = weak.lock()) {
      std::lock_guard lock(buffer->failure_mu);
      if (buffer->failure.ok()) buffer->failure = st;
    }
  };
  queue.submit(std::move(op), backpressure);  // refused only after close: the samples are then dropped
}

PgRunWriter::PgRunWriter(std::shared_ptr<PgWriteQueue> queue, std::shared_ptr<WriterBuffer> buffer)
    : queue_(std::move(queue)), buffer_(std::move(buffer)) {
  std::lock_guard lock(buffer_->mu);
  buffer_->t.reserve(static_cast<size_t>(buffer_->chunk_samples));
  buffer_->v.assign(static_cast<size_t>(buffer_->channels), {});
  for (auto& col : buffer_->v) col.reserve(static_cast<size_t>(buffer_->chunk_samples));
}

PgRunWriter::~PgRunWriter() { flush(true); }

void PgRunWriter::append_row(double t, const double* values, int count) {
  WriterBuffer& b = *buffer_;
  std::lock_guard lock(b.mu);
  if (b.t.empty()) b.first_row_time = std::chrono::steady_clock::now();
  b.t.push_back(t);
  const int given = count < b.channels ? (count < 0 ? 0 : count) : b.channels;
  for (int c = 0; c < given; ++c) b.v[static_cast<size_t>(c)].push_back(values[c]);
  for (int c = given; c < b.channels; ++c) b.v[static_cast<size_t>(c)].push_back(std::numeric_limits<double>::quiet_NaN());
  samples_ += b.channels;
  if (static_cast<int>(b.t.size()) >= (b.cut_any ? b.chunk_samples : b.first_chunk_samples)) {
    pg_cut_locked(b, *queue_, true);
  }
}

void PgRunWriter::flush(bool wait) {
  {
    std::lock_guard lock(buffer_->mu);
    pg_cut_locked(*buffer_, *queue_, true);
  }
  if (wait) queue_->barrier();
}

Status PgRunWriter::status() const {
  std::lock_guard lock(buffer_->failure_mu);
  return buffer_->failure;
}

std::unique_ptr<RunWriter> PgStore::begin_results(const std::string& id, const std::vector<ChannelRecord>& channels,
                                                  Status* status) {
  Status local;
  Status& st = status ? *status : local;
  st = closed_ ? closed_error() : validate_channels(channels);
  if (!st.ok()) return nullptr;
  int64_t generation = 0;
  try {
    auto c = pool_.lease();
    PgTransaction txn(*c);
    StatusOr<RunState> state = lock_run(*c, id);
    if (!state.ok()) {
      st = state.status();
      return nullptr;
    }
    if (*state != RunState::kRunning && *state != RunState::kCancelling) {
      st = Status::FailedPrecondition(std::string("run ") + id + " is " + to_string(*state) +
                                      "; results can only be written for a RUNNING run");
      return nullptr;
    }
    c->exec("DELETE FROM chunks WHERE run_id = $1", PgParams().text(id));
    c->exec("DELETE FROM channels WHERE run_id = $1", PgParams().text(id));
    for (size_t i = 0; i < channels.size(); ++i) {
      c->exec("INSERT INTO channels(run_id, channel_index, name, unit, description, samples) "
              "VALUES($1, $2::integer, $3, $4, $5, 0)",
              PgParams().text(id).i64(static_cast<int64_t>(i)).text(channels[i].name).text(channels[i].unit)
                  .text(channels[i].description));
    }
    // A new generation retires any earlier writer of the run, in this process or another.
    generation = c->exec("UPDATE runs SET writer_generation = nextval('writer_generations') WHERE id = $1 "
                         "RETURNING writer_generation", PgParams().text(id)).i64(0, 0);
    txn.commit();
  } catch (const PgError& e) {
    st = to_status(e, "begin_results " + id);
    return nullptr;
  }
  auto buffer = std::make_shared<WriterBuffer>(id, static_cast<uint64_t>(generation), static_cast<int>(channels.size()),
                                               options_.chunk_samples, options_.first_chunk_samples);
  {
    std::lock_guard lock(writers_mu_);
    writers_[id] = buffer;
  }
  st = Status::Ok();
  return std::make_unique<PgRunWriter>(queue_, std::move(buffer));
}

void PgStore::update_progress(const std::string& id, const Progress& progress) {
  Progress p = progress;
  {
    std::lock_guard lock(progress_mu_);
    auto [it, inserted] = pending_progress_.insert_or_assign(id, p);
    if (!inserted) return;  // an update for this run is already queued: it will carry the newest value
  }
  PgWriteOp op;
  op.apply = [this, id](PgConn& c, std::set<std::string>*) {
    Progress newest;
    {
      std::lock_guard lock(progress_mu_);
      auto it = pending_progress_.find(id);
      if (it == pending_progress_.end()) return Status::Ok();
      newest = it->second;
      pending_progress_.erase(it);
    }
    PgParams params;
    params.text(id).f64(newest.sim_time).f64(newest.fraction).i64(newest.step).f64(newest.eta_seconds).i64(newest.update_time);
    c.exec("UPDATE runs SET progress_sim_time = $2::float8, progress_fraction = $3::float8, progress_step = $4::bigint, "
           "progress_eta = $5::float8, progress_update_time = CASE WHEN $6::bigint = 0 THEN fsdyn_now_us() ELSE "
           "$6::bigint END WHERE id = $1 AND state IN (2, 3)",
           params);
    return Status::Ok();
  };
  if (!queue_->submit(std::move(op), false)) {
    std::lock_guard lock(progress_mu_);
    pending_progress_.erase(id);
  }
}

void pg_write_end(PgConn& c, const std::string& id, RunState final_state, const RunError& error,
                  const std::string& summary) {
  const std::string metadata = encode_string_map(error.metadata);
  c.exec("UPDATE runs SET state = $2::smallint, end_time = fsdyn_now_us(), error_code = $3::integer, "
         "error_reason = $4, error_message = $5, error_metadata = $6, summary = $7, lease_owner = '', "
         "lease_expires = 0, writer_generation = 0 WHERE id = $1",
         PgParams().text(id).i64(static_cast<int64_t>(final_state)).i64(error.code).text(error.reason)
             .text(error.message).bytes(metadata).bytes(summary));
}

Status PgStore::finish_run(const std::string& id, RunState final_state, const RunError& error,
                           const std::string& summary) {
  if (!is_terminal(final_state)) {
    return Status::InvalidArgument(std::string("state: must be SUCCEEDED, FAILED or CANCELLED, got ") +
                                   to_string(final_state));
  }
  if (closed_) return closed_error();
  drain_writes_of(id);
  try {
    auto c = pool_.lease();
    PgTransaction txn(*c);
    StatusOr<RunState> state = lock_run(*c, id);
    if (!state.ok()) return state.status();
    if (*state != RunState::kRunning && *state != RunState::kCancelling) {
      return Status::FailedPrecondition("run " + id + " is " + to_string(*state) +
                                        "; only a RUNNING or CANCELLING run can be finished");
    }
    pg_write_end(*c, id, final_state, error, summary);
    pg_notify_change(*c, id);
    txn.commit();
  } catch (const PgError& e) {
    return to_status(e, "finish_run " + id);
  }
  leases_->release(id);
  forget_writer(id);
  return Status::Ok();
}

void PgStore::drain_writes_of(const std::string& id) {
  std::shared_ptr<WriterBuffer> buffer;
  {
    std::lock_guard lock(writers_mu_);
    auto it = writers_.find(id);
    if (it != writers_.end()) buffer = it->second.lock();
  }
  if (buffer) {
    std::lock_guard lock(buffer->mu);
    pg_cut_locked(*buffer, *queue_, true);
  }
  queue_->barrier();
}

void PgStore::forget_writer(const std::string& id) {
  std::lock_guard lock(writers_mu_);
  writers_.erase(id);
}

void PgStore::flush_stale_writers() {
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
    // try_lock: a worker holding its buffer is appending; the writer thread must never wait for it.
    std::unique_lock lock(b->mu, std::try_to_lock);
    if (lock.owns_lock() && !b->t.empty() && now - b->first_row_time >= options_.flush_interval) {
      pg_cut_locked(*b, *queue_, false);
    }
  }
}

}  // namespace fsdyn::storage::detail
