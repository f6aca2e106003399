#include "storage/write_ops.h"

#include <cmath>
#include <limits>
#include <set>

#include "storage/codec.h"
#include "storage/run_rows.h"

namespace fsdyn::storage::detail {
namespace {

constexpr const char* kResetProgress =
    "progress_sim_time = 0, progress_fraction = 0, progress_step = 0, progress_eta = -1, progress_update_time = 0";

// gRPC canonical code CANCELLED, used as the error of a run cancelled before or without its worker.
constexpr int kCancelledCode = 1;

std::optional<RunState> run_state(Db& db, const std::string& id) {
  auto s = db.use("SELECT state FROM runs WHERE id = ?");
  s->bind(1, std::string_view(id));
  if (!s->step()) return std::nullopt;
  return static_cast<RunState>(s->int64(0));
}

Status not_found(const std::string& id) { return Status::NotFound("run " + id + " not found"); }

Status wrong_state(const std::string& id, RunState state, const std::string& what) {
  return Status::FailedPrecondition("run " + id + " is " + to_string(state) + "; " + what);
}

int64_t cached_last_seq(WriterState& w, const std::string& id) {
  auto it = w.last_seq.find(id);
  if (it != w.last_seq.end()) return it->second;
  auto s = w.db.use("SELECT last_seq FROM runs WHERE id = ?");
  s->bind(1, std::string_view(id));
  int64_t seq = s->step() ? s->int64(0) : 0;
  w.last_seq[id] = seq;
  return seq;
}

void forget_run(WriterState& w, const std::string& id) {
  w.active_writer.erase(id);
  w.last_seq.erase(id);
}

}  // namespace

Status validate_channels(const std::vector<ChannelRecord>& channels) {
  if (channels.empty()) return Status::InvalidArgument("channels: at least one channel must be declared");
  std::string problems;
  std::set<std::string> seen;
  for (size_t i = 0; i < channels.size(); ++i) {
    const std::string path = "channels[" + std::to_string(i) + "].name";
    if (channels[i].name.empty()) {
      problems += (problems.empty() ? "" : "; ") + path + ": must not be empty";
    } else if (!seen.insert(channels[i].name).second) {
      problems += (problems.empty() ? "" : "; ") + path + ": duplicate channel name \"" + channels[i].name + "\"";
    }
  }
  return problems.empty() ? Status::Ok() : Status::InvalidArgument(problems);
}

Status op_insert_run(WriterState& w, const RunRecord& run, std::optional<RunRecord>* existing) {
  std::string problems;
  if (run.id.empty()) problems = "run.id: must not be empty";
  if (run.kind.empty()) problems += std::string(problems.empty() ? "" : "; ") + "run.kind: must not be empty";
  if (!problems.empty()) return Status::InvalidArgument(problems);
  if (existing) existing->reset();
  if (!run.request_id.empty()) {
    std::string found;
    {
      auto s = w.db.use("SELECT id FROM runs WHERE request_id = ?");
      s->bind(1, std::string_view(run.request_id));
      if (s->step()) found = s->text(0);
    }
    if (!found.empty()) {
      if (existing) *existing = load_run(w.db, found);
      return Status::Ok();
    }
  }
  if (run_state(w.db, run.id)) return Status::AlreadyExists("run " + run.id + " already exists");
  {
    auto s = w.db.use(
        "INSERT INTO runs(id, kind, title, spec, request_id, owner, priority, state, create_time, "
        "max_wall_time_ms, note, request_hash) VALUES(?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
    s->bind(1, std::string_view(run.id)).bind(2, std::string_view(run.kind)).bind(3, std::string_view(run.title));
    s->bind_blob(4, run.spec.data(), run.spec.size());
    if (run.request_id.empty()) {
      s->bind_null(5);
    } else {
      s->bind(5, std::string_view(run.request_id));
    }
    s->bind(6, std::string_view(run.owner)).bind(7, run.priority).bind(8, static_cast<int>(RunState::kQueued));
    s->bind(9, run.create_time ? run.create_time : now_micros()).bind(10, run.max_wall_time_ms);
    s->bind(11, std::string_view(run.note)).bind(12, std::string_view(run.request_hash));
    s->run();
  }
  for (const auto& [k, v] : run.labels) {
    auto s = w.db.use("INSERT INTO run_labels(run_id, key, value) VALUES(?, ?, ?)");
    s->bind(1, std::string_view(run.id)).bind(2, std::string_view(k)).bind(3, std::string_view(v));
    s->run();
  }
  return Status::Ok();
}

Status op_prune_request_ids(WriterState& w, Micros created_before, int64_t* pruned) {
  auto s = w.db.use(
      "UPDATE runs SET request_id = NULL, request_hash = '' WHERE request_id IS NOT NULL AND create_time < ?");
  s->bind(1, created_before);
  s->run();
  *pruned = sqlite3_changes(w.db.raw());
  return Status::Ok();
}

Status op_claim_next_run(WriterState& w, const std::vector<std::string>& skip_owners,
                         std::optional<RunRecord>* claimed) {
  claimed->reset();
  std::string id;
  if (skip_owners.empty()) {
    // Served by the runs_queue index (state, priority DESC, create_time, id): one seek, no sort. A run
    // submitted to a batch job (batch_job set) waits for its worker instead.
    auto s = w.db.use("SELECT id FROM runs WHERE state = ? AND batch_job = '' ORDER BY priority DESC, create_time ASC, id ASC "
                      "LIMIT 1");
    s->bind(1, static_cast<int>(RunState::kQueued));
    if (!s->step()) return Status::Ok();
    id = s->text(0);
  } else {
    // The same index walk, passing over the skipped owners' runs; not cached: the IN list varies in length.
    std::string sql = "SELECT id FROM runs WHERE state = ? AND batch_job = '' AND owner NOT IN (";
    for (size_t i = 0; i < skip_owners.size(); ++i) sql += i ? ", ?" : "?";
    sql += ") ORDER BY priority DESC, create_time ASC, id ASC LIMIT 1";
    Stmt s(w.db.raw(), sql);
    s.bind(1, static_cast<int>(RunState::kQueued));
    for (size_t i = 0; i < skip_owners.size(); ++i) s.bind(static_cast<int>(i) + 2, std::string_view(skip_owners[i]));
    if (!s.step()) return Status::Ok();
    id = s.text(0);
  }
  {
    auto s = w.db.use(std::string("UPDATE runs SET state = ?, start_time = ?, end_time = 0, attempt = attempt + 1, ") +
                      kResetProgress + " WHERE id = ?");
    s->bind(1, static_cast<int>(RunState::kRunning)).bind(2, now_micros()).bind(3, std::string_view(id));
    s->run();
  }
  *claimed = load_run(w.db, id);
  return Status::Ok();
}

Status op_requeue_interrupted(WriterState& w, std::vector<std::string>* requeued, std::vector<std::string>* cancelled) {
  std::vector<std::pair<std::string, RunState>> found;
  {
    // Runs of batch jobs run on without this process; their executor follows them (docs/operations.md).
    auto s = w.db.use("SELECT id, state FROM runs WHERE state IN (?, ?) AND batch_job = '' ORDER BY create_time, id");
    s->bind(1, static_cast<int>(RunState::kRunning)).bind(2, static_cast<int>(RunState::kCancelling));
    while (s->step()) found.emplace_back(s->text(0), static_cast<RunState>(s->int64(1)));
  }
  for (const auto& [id, state] : found) {
    if (state == RunState::kRunning) {
      auto s = w.db.use(std::string("UPDATE runs SET state = ?, start_time = 0, ") + kResetProgress +
                        ", note = 'requeued after restart (was RUNNING)' WHERE id = ?");
      s->bind(1, static_cast<int>(RunState::kQueued)).bind(2, std::string_view(id));
      s->run();
      requeued->push_back(id);
    } else {
      // The user asked for this run to stop; running it again would be wrong (docs/storage.md "Queue").
      auto s = w.db.use(
          "UPDATE runs SET state = ?, end_time = ?, error_code = ?, error_reason = 'CANCELLED', "
          "error_message = 'cancelled: the server stopped while the cancellation was in progress', "
          "note = 'cancelled at restart (was CANCELLING)' WHERE id = ?");
      s->bind(1, static_cast<int>(RunState::kCancelled)).bind(2, now_micros()).bind(3, kCancelledCode);
      s->bind(4, std::string_view(id));
      s->run();
      if (cancelled) cancelled->push_back(id);
    }
    w.active_writer.erase(id);
  }
  return Status::Ok();
}

Status op_requeue_run(WriterState& w, const std::string& id, const std::string& note) {
  auto state = run_state(w.db, id);
  if (!state) return not_found(id);
  if (*state != RunState::kRunning) return wrong_state(id, *state, "only a RUNNING run can be requeued");
  for (const char* sql : {"DELETE FROM chunks WHERE run_id = ?", "DELETE FROM channels WHERE run_id = ?"}) {
    auto s = w.db.use(sql);
    s->bind(1, std::string_view(id));
    s->run();
  }
  auto s = w.db.use(std::string("UPDATE runs SET state = ?, start_time = 0, ") + kResetProgress +
                    ", note = ? WHERE id = ?");
  s->bind(1, static_cast<int>(RunState::kQueued)).bind(2, std::string_view(note)).bind(3, std::string_view(id));
  s->run();
  w.active_writer.erase(id);
  return Status::Ok();
}

Status op_request_cancel(WriterState& w, const std::string& id, RunRecord* after) {
  auto state = run_state(w.db, id);
  if (!state) return not_found(id);
  switch (*state) {
    case RunState::kQueued: {
      auto s = w.db.use(
          "UPDATE runs SET state = ?, end_time = ?, error_code = ?, error_reason = 'CANCELLED', "
          "error_message = 'cancelled while queued' WHERE id = ?");
      s->bind(1, static_cast<int>(RunState::kCancelled)).bind(2, now_micros()).bind(3, kCancelledCode);
      s->bind(4, std::string_view(id));
      s->run();
      break;
    }
    case RunState::kRunning: {
      auto s = w.db.use("UPDATE runs SET state = ? WHERE id = ?");
      s->bind(1, static_cast<int>(RunState::kCancelling)).bind(2, std::string_view(id));
      s->run();
      break;
    }
    case RunState::kCancelling:
    case RunState::kCancelled:
      break;  // idempotent (docs/reference/service-conventions.md 2.3)
    case RunState::kSucceeded:
    case RunState::kFailed:
      return wrong_state(id, *state, "a finished run cannot be cancelled");
  }
  if (after) *after = *load_run(w.db, id);
  return Status::Ok();
}

Status op_begin_results(WriterState& w, const std::string& id, const std::vector<ChannelRecord>& channels,
                        uint64_t generation) {
  auto state = run_state(w.db, id);
  if (!state) return not_found(id);
  if (*state != RunState::kRunning && *state != RunState::kCancelling) {
    return wrong_state(id, *state, "results can only be written for a RUNNING run");
  }
  for (const char* sql : {"DELETE FROM chunks WHERE run_id = ?", "DELETE FROM channels WHERE run_id = ?"}) {
    auto s = w.db.use(sql);
    s->bind(1, std::string_view(id));
    s->run();
  }
  for (size_t i = 0; i < channels.size(); ++i) {
    auto s = w.db.use(
        "INSERT INTO channels(run_id, channel_index, name, unit, description, samples) VALUES(?, ?, ?, ?, ?, 0)");
    s->bind(1, std::string_view(id)).bind(2, static_cast<int64_t>(i)).bind(3, std::string_view(channels[i].name));
    s->bind(4, std::string_view(channels[i].unit)).bind(5, std::string_view(channels[i].description));
    s->run();
  }
  w.active_writer[id] = generation;
  return Status::Ok();
}

Status op_update_progress(WriterState& w, const std::string& id, const Progress& p) {
  auto s = w.db.use(
      "UPDATE runs SET progress_sim_time = ?, progress_fraction = ?, progress_step = ?, progress_eta = ?, "
      "progress_update_time = ? WHERE id = ? AND state IN (?, ?)");
  s->bind(1, p.sim_time).bind(2, p.fraction).bind(3, p.step).bind(4, p.eta_seconds);
  s->bind(5, p.update_time ? p.update_time : now_micros()).bind(6, std::string_view(id));
  s->bind(7, static_cast<int>(RunState::kRunning)).bind(8, static_cast<int>(RunState::kCancelling));
  s->run();
  return Status::Ok();
}

Status op_finish_run(WriterState& w, const std::string& id, RunState final_state, const RunError& error,
                     const std::string& summary) {
  if (!is_terminal(final_state)) {
    return Status::InvalidArgument(std::string("state: must be SUCCEEDED, FAILED or CANCELLED, got ") +
                                   to_string(final_state));
  }
  auto state = run_state(w.db, id);
  if (!state) return not_found(id);
  if (*state != RunState::kRunning && *state != RunState::kCancelling) {
    return wrong_state(id, *state, "only a RUNNING or CANCELLING run can be finished");
  }
  auto s = w.db.use(
      "UPDATE runs SET state = ?, end_time = ?, error_code = ?, error_reason = ?, error_message = ?, "
      "error_metadata = ?, summary = ? WHERE id = ?");
  std::string metadata = encode_string_map(error.metadata);
  s->bind(1, static_cast<int>(final_state)).bind(2, now_micros()).bind(3, error.code);
  s->bind(4, std::string_view(error.reason)).bind(5, std::string_view(error.message));
  s->bind_blob(6, metadata.data(), metadata.size()).bind_blob(7, summary.data(), summary.size());
  s->bind(8, std::string_view(id));
  s->run();
  w.active_writer.erase(id);
  return Status::Ok();
}

Status op_delete_run(WriterState& w, const std::string& id) {
  auto state = run_state(w.db, id);
  if (!state) return not_found(id);
  if (*state == RunState::kRunning || *state == RunState::kCancelling) {
    return wrong_state(id, *state, "cancel it and wait for it to end before deleting it");
  }
  // Labels, channels and chunks go with it (ON DELETE CASCADE, foreign_keys = ON on the write connection).
  auto s = w.db.use("DELETE FROM runs WHERE id = ?");
  s->bind(1, std::string_view(id));
  s->run();
  forget_run(w, id);
  return Status::Ok();
}

Status op_insert_chunks(WriterState& w, const ChunkBatch& b) {
  auto active = w.active_writer.find(b.run_id);
  if (active == w.active_writer.end() || active->second != b.generation || b.t.empty()) {
    w.dropped_chunks += static_cast<int64_t>(b.v.size());
    return Status::Ok();
  }
  const size_t n = b.t.size();
  // NaN cannot be stored in a REAL column (SQLite turns it into NULL); an unordered bound becomes open.
  double t_begin = std::isnan(b.t.front()) ? -std::numeric_limits<double>::infinity() : b.t.front();
  double t_end = std::isnan(b.t.back()) ? std::numeric_limits<double>::infinity() : b.t.back();
  std::string t_packed, v_packed;
  const void* t_bytes = b.t.data();
  if constexpr (!host_is_packed_f64le()) {
    pack_f64le(b.t.data(), n, &t_packed);
    t_bytes = t_packed.data();
  }
  int64_t seq = cached_last_seq(w, b.run_id);
  for (size_t c = 0; c < b.v.size(); ++c) {
    const void* v_bytes = b.v[c].data();
    if constexpr (!host_is_packed_f64le()) {
      v_packed.clear();
      pack_f64le(b.v[c].data(), n, &v_packed);
      v_bytes = v_packed.data();
    }
    auto s = w.db.use(
        "INSERT INTO chunks(run_id, channel_index, seq, samples, t_begin, t_end, t, v) VALUES(?, ?, ?, ?, ?, ?, ?, ?)");
    s->bind(1, std::string_view(b.run_id)).bind(2, static_cast<int64_t>(c)).bind(3, seq + 1 + static_cast<int64_t>(c));
    s->bind(4, static_cast<int64_t>(n)).bind(5, t_begin).bind(6, t_end);
    s->bind_blob_static(7, t_bytes, 8 * n).bind_blob_static(8, v_bytes, 8 * n);
    s->run();
  }
  int64_t last = seq + static_cast<int64_t>(b.v.size());
  {
    auto s = w.db.use("UPDATE channels SET samples = samples + ? WHERE run_id = ?");
    s->bind(1, static_cast<int64_t>(n)).bind(2, std::string_view(b.run_id));
    s->run();
  }
  {
    auto s = w.db.use("UPDATE runs SET last_seq = ? WHERE id = ?");
    s->bind(1, last).bind(2, std::string_view(b.run_id));
    s->run();
  }
  w.last_seq[b.run_id] = last;
  return Status::Ok();
}

}  // namespace fsdyn::storage::detail
