#include "storage/postgres_rows.h"

#include <map>

#include "storage/codec.h"
#include "storage/run_rows.h"

namespace fsdyn::storage::detail {

RunRecord read_pg_run(const PgResult& r, int i) {
  RunRecord run;
  run.id = r.text(i, 0);
  run.kind = r.text(i, 1);
  run.title = r.text(i, 2);
  run.spec = r.text(i, 3);
  run.request_id = r.is_null(i, 4) ? std::string() : r.text(i, 4);
  run.owner = r.text(i, 5);
  run.priority = static_cast<int>(r.i64(i, 6));
  run.state = static_cast<RunState>(r.i64(i, 7));
  run.create_time = r.i64(i, 8);
  run.start_time = r.i64(i, 9);
  run.end_time = r.i64(i, 10);
  run.max_wall_time_ms = r.i64(i, 11);
  run.attempt = static_cast<int>(r.i64(i, 12));
  run.progress.sim_time = r.f64(i, 13);
  run.progress.fraction = r.f64(i, 14);
  run.progress.step = r.i64(i, 15);
  run.progress.eta_seconds = r.f64(i, 16);
  run.progress.update_time = r.i64(i, 17);
  run.error.code = static_cast<int>(r.i64(i, 18));
  run.error.reason = r.text(i, 19);
  run.error.message = r.text(i, 20);
  run.error.metadata = decode_string_map(r.bytes(i, 21)).value_or(std::map<std::string, std::string>{});
  run.summary = r.text(i, 22);
  run.last_seq = r.i64(i, 23);
  run.note = r.text(i, 24);
  run.batch_job = r.text(i, 25);
  run.batch_marker = r.text(i, 26);
  run.request_hash = r.text(i, 27);
  return run;
}

std::string pg_text_array(const std::vector<std::string>& items) {
  std::string out = "{";
  for (size_t i = 0; i < items.size(); ++i) {
    if (i) out += ',';
    out += '"';
    for (char ch : items[i]) {
      if (ch == '"' || ch == '\\') out += '\\';
      out += ch;
    }
    out += '"';
  }
  return out + "}";
}

void load_pg_labels(PgConn& c, std::vector<RunRecord>* runs) {
  if (runs->empty()) return;
  std::vector<std::string> ids;
  std::map<std::string, RunRecord*> by_id;
  for (auto& r : *runs) {
    ids.push_back(r.id);
    by_id[r.id] = &r;
  }
  PgResult l = c.exec("SELECT run_id, key, value FROM run_labels WHERE run_id = ANY($1::text[])",
                      PgParams().text(pg_text_array(ids)));
  for (int i = 0; i < l.rows(); ++i) {
    auto it = by_id.find(l.text(i, 0));
    if (it != by_id.end()) it->second->labels[l.text(i, 1)] = l.text(i, 2);
  }
}

std::optional<RunRecord> load_pg_run(PgConn& c, const std::string& id) {
  PgResult r = c.exec(std::string("SELECT ") + kRunColumns + " FROM runs WHERE id = $1", PgParams().text(id));
  if (r.rows() == 0) return std::nullopt;
  std::vector<RunRecord> one{read_pg_run(r, 0)};
  load_pg_labels(c, &one);
  return std::move(one[0]);
}

}  // namespace fsdyn::storage::detail
