// The database schema as a numbered list of migrations, each applied once in its own transaction and recorded
// in the table schema_migrations(version, name, applied_time) (docs/storage.md "Migrations").
//
// Invariants: migrations are append-only: a released migration is never edited or renumbered (the version
// numbers are persisted in every database); version N+1 assumes exactly the schema left by 1..N.
// Thread safety: functions act on the Db they are given (one thread at a time). Two processes migrating one
// file serialize on BEGIN IMMEDIATE; the loser re-reads the recorded versions and skips what is done.
#pragma once

#include <string>

#include "storage/sqlite.h"
#include "storage/store.h"

namespace fsdyn::storage::detail {

struct Migration {
  int version;
  const char* name;
  const char* sql;
};

// Newest schema version this build knows.
int latest_schema_version();

// Highest version recorded in db (0 for a new file). Throws SqlError.
int schema_version(Db& db);

// Applies migrations up to target_version (latest_schema_version() by default). FailedPrecondition when the
// database records a version newer than this build knows (it was written by a newer fsdyn; it is left
// untouched), Internal (naming the migration) when one fails; that migration is rolled back.
Status migrate(Db& db, int target_version = -1);

}  // namespace fsdyn::storage::detail
