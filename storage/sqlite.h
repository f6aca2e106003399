// A Db is one SQLite connection with a cache of prepared statements; a Stmt is one prepared statement.
// Storage-internal (fsdyn::storage::detail): the public interface is store.h.
//
// Errors: every failing SQLite call throws SqlError (code + message naming the statement). The exceptions
// never leave storage/: the store catches them at each operation boundary and turns them into a Status
// (to_status), so library users see no exceptions (docs/design.md "How the code should read").
// Invariants: a Stmt is reset and its bindings cleared before it is handed out again by Db::cached.
// Thread safety: none. A Db and its Stmts belong to one thread at a time (the writer thread, or the reader
// that leased it from the ReaderPool); connections are opened with SQLITE_OPEN_NOMUTEX.
#pragma once

#include <sqlite3.h>

#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <unordered_map>

#include "storage/store.h"

namespace fsdyn::storage::detail {

class SqlError : public std::runtime_error {
 public:
  SqlError(int code, const std::string& what) : std::runtime_error(what), code_(code) {}
  int code() const { return code_; }  // primary SQLite result code (SQLITE_BUSY, SQLITE_CORRUPT, ...)

 private:
  int code_;
};

// SQLITE_CORRUPT/NOTADB -> DataLoss, anything else -> Internal; the message is prefixed with context.
Status to_status(const SqlError& e, const std::string& context);

class Stmt {
 public:
  Stmt(sqlite3* db, std::string_view sql);
  ~Stmt();
  Stmt(const Stmt&) = delete;
  Stmt& operator=(const Stmt&) = delete;

  // Binders take 1-based parameter indexes, as SQLite does. Text and blobs are copied (SQLITE_TRANSIENT)
  // except bind_blob_static, whose buffer must outlive the next step()/reset().
  Stmt& bind(int i, int64_t v);
  Stmt& bind(int i, int v) { return bind(i, static_cast<int64_t>(v)); }
  Stmt& bind(int i, double v);
  Stmt& bind(int i, std::string_view text);
  Stmt& bind_blob(int i, const void* data, size_t bytes);
  Stmt& bind_blob_static(int i, const void* data, size_t bytes);
  Stmt& bind_null(int i);

  // Returns true while a row is available; false when done. Throws SqlError otherwise.
  bool step();
  // Runs a statement that returns no rows (or ignores them), then resets it.
  void run();
  void reset();

  int64_t int64(int col) const { return sqlite3_column_int64(stmt_, col); }
  double real(int col) const { return sqlite3_column_double(stmt_, col); }
  std::string text(int col) const;
  std::string_view blob(int col) const;  // valid until the next step()/reset()
  bool is_null(int col) const { return sqlite3_column_type(stmt_, col) == SQLITE_NULL; }

 private:
  void check(int rc, const char* what);
  sqlite3* db_;
  sqlite3_stmt* stmt_ = nullptr;
};

// A Stmt borrowed from a Db's cache for one use: reset (ending its implicit read transaction) when the lease
// goes out of scope, whatever path leaves the scope.
class StmtLease {
 public:
  explicit StmtLease(Stmt& s) : s_(&s) {}
  ~StmtLease() { s_->reset(); }
  StmtLease(const StmtLease&) = delete;
  StmtLease& operator=(const StmtLease&) = delete;
  Stmt* operator->() { return s_; }
  Stmt& operator*() { return *s_; }

 private:
  Stmt* s_;
};

class Db {
 public:
  // Opens path read-write (creating it when create is true). Throws SqlError naming the file on failure.
  Db(const std::string& path, bool create);
  ~Db();
  Db(const Db&) = delete;
  Db& operator=(const Db&) = delete;

  // Runs one or more statements without parameters.
  void exec(const std::string& sql);
  // A prepared statement for sql, prepared on first use and kept: reset with bindings cleared.
  Stmt& cached(const std::string& sql);
  // The same statement as a lease that resets it at scope exit; the usual way to run a query.
  StmtLease use(const std::string& sql) { return StmtLease(cached(sql)); }
  // Runs a single-value query (e.g. "PRAGMA user_version") and returns its first column as text.
  std::string query_text(const std::string& sql);
  int64_t changes() const { return sqlite3_changes64(db_); }
  sqlite3* raw() { return db_; }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  sqlite3* db_ = nullptr;
  std::unordered_map<std::string, std::unique_ptr<Stmt>> cache_;
};

// RAII transaction for a reader: BEGIN (deferred, i.e. a WAL snapshot from the first read) ... COMMIT, so that
// the statements of one read see one state of the database. Read transactions are kept short on purpose: a
// long one stops WAL checkpoints (docs/reference/service-conventions.md 3.3, checkpoint starvation).
class ReadTransaction {
 public:
  explicit ReadTransaction(Db& db);
  ~ReadTransaction();

 private:
  Db& db_;
};

}  // namespace fsdyn::storage::detail
