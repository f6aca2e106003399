// The numbered schema migrations of the PostgreSQL store (docs/storage.md "PostgreSQL: schema and
// migrations"). Append-only, like the SQLite ones (migrations.h): each applies in its own transaction with
// its schema_migrations row, under a transaction-scoped advisory lock, so several front-ends starting on one
// database at once apply each migration exactly once.
// Thread safety: one connection, one caller.
#pragma once

#include "storage/postgres_conn.h"

namespace fsdyn::storage::detail {

int pg_latest_schema_version();
// The highest applied version in the connection's current schema (search_path), 0 for an empty database.
int pg_schema_version(PgConn& c);
// Applies every migration newer than the database's version up to target (-1 = latest). FailedPrecondition
// when the database is newer than this build; Internal (naming the migration) when one fails.
Status pg_migrate(PgConn& c, int target_version = -1);

}  // namespace fsdyn::storage::detail
