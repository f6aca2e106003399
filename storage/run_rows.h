// The mapping between RunRecord and its rows (runs + run_labels), shared by the writer and the readers.
// Invariants: kRunColumns and read_run_columns agree on column order. Thread safety: none (per Db).
#pragma once

#include <optional>
#include <string>

#include "storage/sqlite.h"
#include "storage/store.h"

namespace fsdyn::storage::detail {

// Comma-separated column list for "SELECT <kRunColumns> FROM runs ...", in the order read_run_columns reads.
extern const char* const kRunColumns;

// Reads the kRunColumns starting at column 0 of the current row of s (labels are not read).
RunRecord read_run_columns(const Stmt& s);
// Loads the run's labels into run->labels.
void load_labels(Db& db, RunRecord* run);
// The whole record (row + labels), or nullopt.
std::optional<RunRecord> load_run(Db& db, const std::string& id);

// Microseconds since the Unix epoch, now.
Micros now_micros();

}  // namespace fsdyn::storage::detail
