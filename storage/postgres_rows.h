// The mapping between RunRecord and its PostgreSQL rows (runs + run_labels), the twin of run_rows.h: the
// same column list (kRunColumns), read from binary-format results.
// Thread safety: none (per connection).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "storage/postgres_conn.h"
#include "storage/store.h"

namespace fsdyn::storage::detail {

// Reads the kRunColumns (run_rows.h) starting at column 0 of row `row` (labels are not read).
RunRecord read_pg_run(const PgResult& r, int row);
// Loads the labels of every run in *runs with one query.
void load_pg_labels(PgConn& c, std::vector<RunRecord>* runs);
// The whole record (row + labels), or nullopt.
std::optional<RunRecord> load_pg_run(PgConn& c, const std::string& id);
// A text[] literal ({"a","b"}) for an ANY($n::text[]) parameter.
std::string pg_text_array(const std::vector<std::string>& items);

}  // namespace fsdyn::storage::detail
