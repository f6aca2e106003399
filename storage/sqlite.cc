#include "storage/sqlite.h"

namespace fsdyn::storage::detail {

Status to_status(const SqlError& e, const std::string& context) {
  std::string message = context + ": " + e.what();
  if (e.code() == SQLITE_CORRUPT || e.code() == SQLITE_NOTADB) return Status::DataLoss(message);
  if (e.code() == SQLITE_FULL) return Status::ResourceExhausted(message, "storage", Status::Exhaustion::kStorageFull);
  return Status::Internal(message);
}

Stmt::Stmt(sqlite3* db, std::string_view sql) : db_(db) {
  int rc = sqlite3_prepare_v3(db, sql.data(), static_cast<int>(sql.size()), SQLITE_PREPARE_PERSISTENT, &stmt_,
                              nullptr);
  if (rc != SQLITE_OK) {
    throw SqlError(rc & 0xff, "prepare failed (" + std::string(sqlite3_errmsg(db)) + "): " + std::string(sql));
  }
}

Stmt::~Stmt() { sqlite3_finalize(stmt_); }

void Stmt::check(int rc, const char* what) {
  if (rc == SQLITE_OK) return;
  throw SqlError(rc & 0xff, std::string(what) + " failed (" + sqlite3_errmsg(db_) + "): " + sqlite3_sql(stmt_));
}

Stmt& Stmt::bind(int i, int64_t v) {
  check(sqlite3_bind_int64(stmt_, i, v), "bind");
  return *this;
}
Stmt& Stmt::bind(int i, double v) {
  check(sqlite3_bind_double(stmt_, i, v), "bind");
  return *this;
}
Stmt& Stmt::bind(int i, std::string_view text) {
  check(sqlite3_bind_text64(stmt_, i, text.data(), text.size(), SQLITE_TRANSIENT, SQLITE_UTF8), "bind");
  return *this;
}
Stmt& Stmt::bind_blob(int i, const void* data, size_t bytes) {
  // A zero-length blob must still be a blob, not NULL: SQLite treats a null pointer as NULL.
  static const char kEmpty = 0;
  check(sqlite3_bind_blob64(stmt_, i, bytes ? data : &kEmpty, bytes, SQLITE_TRANSIENT), "bind");
  return *this;
}
Stmt& Stmt::bind_blob_static(int i, const void* data, size_t bytes) {
  static const char kEmpty = 0;
  check(sqlite3_bind_blob64(stmt_, i, bytes ? data : &kEmpty, bytes, SQLITE_STATIC), "bind");
  return *this;
}
Stmt& Stmt::bind_null(int i) {
  check(sqlite3_bind_null(stmt_, i), "bind");
  return *this;
}

bool Stmt::step() {
  int rc = sqlite3_step(stmt_);
  if (rc == SQLITE_ROW) return true;
  if (rc == SQLITE_DONE) return false;
  // sqlite3_step's extended code is also available from sqlite3_reset; report the message before resetting.
  std::string message = std::string("step failed (") + sqlite3_errmsg(db_) + "): " + sqlite3_sql(stmt_);
  sqlite3_reset(stmt_);
  throw SqlError(rc & 0xff, message);
}

void Stmt::run() {
  while (step()) {
  }
  reset();
}

void Stmt::reset() {
  sqlite3_reset(stmt_);
  sqlite3_clear_bindings(stmt_);
}

std::string Stmt::text(int col) const {
  const auto* p = reinterpret_cast<const char*>(sqlite3_column_text(stmt_, col));
  return p ? std::string(p, static_cast<size_t>(sqlite3_column_bytes(stmt_, col))) : std::string();
}

std::string_view Stmt::blob(int col) const {
  const void* p = sqlite3_column_blob(stmt_, col);
  int n = sqlite3_column_bytes(stmt_, col);
  return p ? std::string_view(static_cast<const char*>(p), static_cast<size_t>(n)) : std::string_view();
}

Db::Db(const std::string& path, bool create) : path_(path) {
  int flags = SQLITE_OPEN_READWRITE | SQLITE_OPEN_NOMUTEX | (create ? SQLITE_OPEN_CREATE : 0);
  int rc = sqlite3_open_v2(path.c_str(), &db_, flags, nullptr);
  if (rc != SQLITE_OK) {
    std::string message = "cannot open database " + path + ": " + (db_ ? sqlite3_errmsg(db_) : sqlite3_errstr(rc));
    sqlite3_close_v2(db_);
    db_ = nullptr;
    throw SqlError(rc & 0xff, message);
  }
  sqlite3_extended_result_codes(db_, 1);
}

Db::~Db() {
  cache_.clear();  // finalize statements before closing
  sqlite3_close_v2(db_);
}

void Db::exec(const std::string& sql) {
  char* err = nullptr;
  int rc = sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &err);
  if (rc != SQLITE_OK) {
    std::string message = std::string("exec failed (") + (err ? err : sqlite3_errstr(rc)) + "): " + sql;
    sqlite3_free(err);
    throw SqlError(rc & 0xff, message);
  }
}

Stmt& Db::cached(const std::string& sql) {
  auto it = cache_.find(sql);
  if (it == cache_.end()) it = cache_.emplace(sql, std::make_unique<Stmt>(db_, sql)).first;
  it->second->reset();
  return *it->second;
}

std::string Db::query_text(const std::string& sql) {
  Stmt& s = cached(sql);
  std::string out = s.step() ? s.text(0) : std::string();
  s.reset();
  return out;
}

ReadTransaction::ReadTransaction(Db& db) : db_(db) { db_.cached("BEGIN").run(); }

ReadTransaction::~ReadTransaction() {
  try {
    db_.cached("COMMIT").run();
  } catch (const SqlError&) {
    // A read transaction has nothing to commit; if COMMIT fails the connection is rolled back instead.
    sqlite3_exec(db_.raw(), "ROLLBACK", nullptr, nullptr, nullptr);
  }
}

}  // namespace fsdyn::storage::detail

namespace fsdyn::storage {

int64_t sqlite_memory_bytes() { return sqlite3_memory_used(); }

}  // namespace fsdyn::storage
