// PRAGMA integrity_check of a database file, opened read-write as a second process would (the crash and
// fault tests check a database a SIGKILLed fsdynd left behind). "ok" when it is intact, SQLite's findings or
// error message otherwise.
#pragma once

#include <sqlite3.h>

#include <string>

namespace fsdyn::integration {

inline std::string integrity_check(const std::string& db_path) {
  sqlite3* db = nullptr;
  if (sqlite3_open_v2(db_path.c_str(), &db, SQLITE_OPEN_READWRITE, nullptr) != SQLITE_OK) {
    std::string m = db ? sqlite3_errmsg(db) : "open failed";
    sqlite3_close(db);
    return m;
  }
  sqlite3_busy_timeout(db, 5000);
  sqlite3_stmt* st = nullptr;
  std::string result;
  if (sqlite3_prepare_v2(db, "PRAGMA integrity_check", -1, &st, nullptr) == SQLITE_OK) {
    while (sqlite3_step(st) == SQLITE_ROW) result += reinterpret_cast<const char*>(sqlite3_column_text(st, 0));
  } else {
    result = sqlite3_errmsg(db);
  }
  sqlite3_finalize(st);
  sqlite3_close(db);
  return result;
}

}  // namespace fsdyn::integration
