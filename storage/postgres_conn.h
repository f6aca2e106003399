// A thin RAII layer over libpq for the PostgreSQL store (docs/storage.md "PostgreSQL"): a connection with
// its own cache of prepared statements, parameters (text scalars, binary bytea), results read in the binary
// format (bytea without hex decoding, integers and floats from network byte order), and a pool of
// connections shared by the store's threads.
//
// Errors: every failed call throws PgError carrying the Status it maps to (connection lost -> Unavailable,
// disk full -> ResourceExhausted, unique violation -> AlreadyExists, anything else -> Internal), the SQLSTATE
// and the server's message; callers catch it at the Store method boundary.
// Thread safety: a PgConn is used by one thread at a time (the pool leases it); PgPool is thread-safe.
#pragma once

#include <libpq-fe.h>

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "storage/store.h"

namespace fsdyn::storage::detail {

class PgError : public std::runtime_error {
 public:
  PgError(Status status, std::string sqlstate) : std::runtime_error(status.message), status_(std::move(status)), sqlstate_(std::move(sqlstate)) {}
  const Status& status() const { return status_; }
  const std::string& sqlstate() const { return sqlstate_; }

 private:
  Status status_;
  std::string sqlstate_;
};

// The Status of e with `what` (the operation) in front of its message.
Status to_status(const PgError& e, const std::string& what);

// Statement parameters in $1, $2, ... order: scalars as text, byte strings as binary bytea.
class PgParams {
 public:
  PgParams& text(std::string_view v);
  PgParams& i64(int64_t v);
  PgParams& f64(double v);  // NaN and infinities as PostgreSQL spells them
  PgParams& bytes(const void* data, size_t n);  // not copied: must outlive the call
  PgParams& bytes(std::string_view v) { return bytes(v.data(), v.size()); }
  PgParams& null();
  int size() const { return static_cast<int>(entries_.size()); }

 private:
  friend class PgConn;
  struct Entry {
    std::string owned;             // text values
    const char* external = nullptr;  // binary values (not copied)
    int length = 0;
    bool binary = false, is_null = false;
  };
  std::vector<Entry> entries_;
};

// A result in the binary format. Column accessors take (row, column).
class PgResult {
 public:
  explicit PgResult(PGresult* r = nullptr) : r_(r) {}
  PgResult(PgResult&& o) noexcept : r_(o.r_) { o.r_ = nullptr; }
  PgResult& operator=(PgResult&& o) noexcept;
  ~PgResult() { if (r_) PQclear(r_); }
  int rows() const { return r_ ? PQntuples(r_) : 0; }
  bool is_null(int row, int col) const { return PQgetisnull(r_, row, col) != 0; }
  std::string_view bytes(int row, int col) const {
    return {PQgetvalue(r_, row, col), static_cast<size_t>(PQgetlength(r_, row, col))};
  }
  std::string text(int row, int col) const { return std::string(bytes(row, col)); }
  int64_t i64(int row, int col) const;   // int2, int4 or int8 columns
  double f64(int row, int col) const;    // float8 columns
  // The number of rows an UPDATE/DELETE/INSERT touched.
  int64_t affected() const;

 private:
  PGresult* r_;
};

class PgConn {
 public:
  // Connects; throws PgError (Unavailable) naming the server on failure.
  explicit PgConn(const std::string& conninfo);
  ~PgConn();
  PgConn(const PgConn&) = delete;
  PgConn& operator=(const PgConn&) = delete;

  // Runs sql (prepared once per connection and cached by its text) with params; throws on error.
  PgResult exec(const std::string& sql, const PgParams& params = {});
  // Runs sql (prepared, as exec) in libpq's single-row mode: on_row gets each row as it arrives, as a
  // one-row result, so a large answer (a 1 M-sample read is 16 MB of blobs) is never all in memory, and the
  // row buffers are reused from the heap instead of faulting in fresh pages. Throws as exec does, after
  // draining the connection (also when on_row throws).
  void exec_each(const std::string& sql, const PgParams& params, const std::function<void(const PgResult&)>& on_row);
  // Runs sql without preparing it (statements whose text varies, e.g. list_runs filters).
  PgResult exec_once(const std::string& sql, const PgParams& params = {});
  // Runs one or more statements with no parameters (migrations, BEGIN/COMMIT).
  void exec_script(const std::string& sql);
  bool healthy() const { return PQstatus(c_) == CONNECTION_OK && PQtransactionStatus(c_) == PQTRANS_IDLE; }
  PGconn* raw() { return c_; }

 private:
  PgResult check(PGresult* r, const std::string& sql);
  const std::string& prepare(const std::string& sql);  // the cached statement name
  struct CallArrays;                                     // libpq's parallel parameter arrays
  static CallArrays arrays_of(const PgParams& params);
  PGconn* c_ = nullptr;
  std::unordered_map<std::string, std::string> prepared_;  // sql -> statement name
};

// One transaction on a connection: BEGIN now, ROLLBACK in the destructor unless commit() ran.
class PgTransaction {
 public:
  explicit PgTransaction(PgConn& c, const char* begin = "BEGIN") : c_(c) { c_.exec_script(begin); }
  ~PgTransaction();
  void commit() {
    c_.exec_script("COMMIT");
    done_ = true;
  }

 private:
  PgConn& c_;
  bool done_ = false;
};

class PgPool {
 public:
  PgPool(std::string conninfo, int max_idle) : conninfo_(std::move(conninfo)), max_idle_(max_idle) {}
  ~PgPool();

  class Lease {
   public:
    Lease(PgPool* pool, std::unique_ptr<PgConn> c) : pool_(pool), c_(std::move(c)) {}
    Lease(Lease&&) = default;
    ~Lease() { if (c_) pool_->give_back(std::move(c_)); }
    PgConn* operator->() { return c_.get(); }
    PgConn& operator*() { return *c_; }

   private:
    PgPool* pool_;
    std::unique_ptr<PgConn> c_;
  };
  // An idle connection, or a new one (throws PgError when the server cannot be reached).
  Lease lease();
  const std::string& conninfo() const { return conninfo_; }

 private:
  void give_back(std::unique_ptr<PgConn> c);
  const std::string conninfo_;
  const int max_idle_;
  std::mutex mu_;
  std::vector<std::unique_ptr<PgConn>> idle_;
};

}  // namespace fsdyn::storage::detail
