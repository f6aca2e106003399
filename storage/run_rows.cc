#include "storage/run_rows.h"

#include <chrono>

#include "storage/codec.h"

namespace fsdyn::storage::detail {

const char* const kRunColumns =
    "id, kind, title, spec, request_id, owner, priority, state, create_time, start_time, end_time, "
    "max_wall_time_ms, attempt, progress_sim_time, progress_fraction, progress_step, progress_eta, "
    "progress_update_time, error_code, error_reason, error_message, error_metadata, summary, last_seq, note, batch_job, batch_marker, request_hash";

RunRecord read_run_columns(const Stmt& s) {
  RunRecord r;
  r.id = s.text(0);
  r.kind = s.text(1);
  r.title = s.text(2);
  r.spec = std::string(s.blob(3));
  r.request_id = s.is_null(4) ? std::string() : s.text(4);
  r.owner = s.text(5);
  r.priority = static_cast<int>(s.int64(6));
  r.state = static_cast<RunState>(s.int64(7));
  r.create_time = s.int64(8);
  r.start_time = s.int64(9);
  r.end_time = s.int64(10);
  r.max_wall_time_ms = s.int64(11);
  r.attempt = static_cast<int>(s.int64(12));
  r.progress.sim_time = s.real(13);
  r.progress.fraction = s.real(14);
  r.progress.step = s.int64(15);
  r.progress.eta_seconds = s.real(16);
  r.progress.update_time = s.int64(17);
  r.error.code = static_cast<int>(s.int64(18));
  r.error.reason = s.text(19);
  r.error.message = s.text(20);
  // Written only by encode_string_map; a malformed value (foreign writer) reads as no metadata.
  r.error.metadata = decode_string_map(s.blob(21)).value_or(std::map<std::string, std::string>{});
  r.summary = std::string(s.blob(22));
  r.last_seq = s.int64(23);
  r.note = s.text(24);
  r.batch_job = s.text(25);
  r.batch_marker = s.text(26);
  r.request_hash = s.text(27);
  return r;
}

void load_labels(Db& db, RunRecord* run) {
  auto s = db.use("SELECT key, value FROM run_labels WHERE run_id = ?");
  s->bind(1, std::string_view(run->id));
  run->labels.clear();
  while (s->step()) run->labels[s->text(0)] = s->text(1);
}

std::optional<RunRecord> load_run(Db& db, const std::string& id) {
  std::optional<RunRecord> out;
  {
    auto s = db.use(std::string("SELECT ") + kRunColumns + " FROM runs WHERE id = ?");
    s->bind(1, std::string_view(id));
    if (!s->step()) return std::nullopt;
    out = read_run_columns(*s);
  }
  load_labels(db, &*out);
  return out;
}

Micros now_micros() {
  using namespace std::chrono;
  return duration_cast<microseconds>(system_clock::now().time_since_epoch()).count();
}

}  // namespace fsdyn::storage::detail
