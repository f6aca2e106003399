#include "storage/postgres_conn.h"

#include <endian.h>

#include <bit>
#include <cmath>
#include <cstdio>
#include <cstring>

namespace fsdyn::storage::detail {
namespace {

// PostgreSQL type oids of the columns the store reads (pg_type.h).
constexpr Oid kInt2 = 21, kInt4 = 23, kInt8 = 20, kFloat8 = 701;

std::string trimmed(const char* m) {
  std::string s = m ? m : "";
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
  return s;
}

// Maps SQLSTATE classes to the codes the Store contract names (store.h "kResourceExhausted from storage
// means the database is full").
Status status_of(const std::string& sqlstate, std::string message) {
  if (sqlstate == "53100") return Status::ResourceExhausted("the database is full: " + message);  // disk_full
  if (sqlstate == "23505") return Status::AlreadyExists(std::move(message));                     // unique_violation
  if (sqlstate.rfind("08", 0) == 0 || sqlstate == "57P01" || sqlstate == "57P03" || sqlstate.empty()) {
    return Status::Unavailable("PostgreSQL unavailable: " + message);  // connection exceptions, shutdown
  }
  return Status::Internal(std::move(message));
}

}  // namespace

struct PgConn::CallArrays {
  std::vector<const char*> values;
  std::vector<int> lengths, formats;
};

Status to_status(const PgError& e, const std::string& what) {
  Status s = e.status();
  s.message = what + ": " + s.message;
  return s;
}

PgParams& PgParams::text(std::string_view v) {
  Entry e;
  e.owned.assign(v.data(), v.size());
  e.length = static_cast<int>(v.size());
  entries_.push_back(std::move(e));
  return *this;
}

PgParams& PgParams::i64(int64_t v) { return text(std::to_string(v)); }

PgParams& PgParams::f64(double v) {
  if (std::isnan(v)) return text("NaN");
  if (std::isinf(v)) return text(v > 0 ? "Infinity" : "-Infinity");
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return text(buf);
}

PgParams& PgParams::bytes(const void* data, size_t n) {
  Entry e;
  // libpq sends a binary parameter of length 0 fine, but needs a non-null pointer for it.
  e.external = n ? static_cast<const char*>(data) : "";
  e.length = static_cast<int>(n);
  e.binary = true;
  entries_.push_back(std::move(e));
  return *this;
}

PgParams& PgParams::null() {
  Entry e;
  e.is_null = true;
  entries_.push_back(std::move(e));
  return *this;
}

PgResult& PgResult::operator=(PgResult&& o) noexcept {
  if (this != &o) {
    if (r_) PQclear(r_);
    r_ = o.r_;
    o.r_ = nullptr;
  }
  return *this;
}

int64_t PgResult::i64(int row, int col) const {
  const char* p = PQgetvalue(r_, row, col);
  switch (PQftype(r_, col)) {
    case kInt2: {
      uint16_t v;
      std::memcpy(&v, p, 2);
      return static_cast<int16_t>(be16toh(v));
    }
    case kInt4: {
      uint32_t v;
      std::memcpy(&v, p, 4);
      return static_cast<int32_t>(be32toh(v));
    }
    case kInt8: {
      uint64_t v;
      std::memcpy(&v, p, 8);
      return static_cast<int64_t>(be64toh(v));
    }
    default:
      throw PgError(Status::Internal("column " + std::to_string(col) + " is not an integer (type oid " +
                                     std::to_string(PQftype(r_, col)) + ")"), "");
  }
}

double PgResult::f64(int row, int col) const {
  if (PQftype(r_, col) != kFloat8) {
    throw PgError(Status::Internal("column " + std::to_string(col) + " is not float8"), "");
  }
  uint64_t v;
  std::memcpy(&v, PQgetvalue(r_, row, col), 8);
  return std::bit_cast<double>(be64toh(v));
}

int64_t PgResult::affected() const {
  const char* n = PQcmdTuples(r_);
  return (n && *n) ? std::stoll(n) : 0;
}

PgConn::PgConn(const std::string& conninfo) {
  c_ = PQconnectdb(conninfo.c_str());
  if (PQstatus(c_) != CONNECTION_OK) {
    std::string m = trimmed(PQerrorMessage(c_));
    PQfinish(c_);
    c_ = nullptr;
    throw PgError(Status::Unavailable("cannot connect to PostgreSQL: " + m), "08001");
  }
  // Quiet the NOTICE messages of CREATE ... IF NOT EXISTS (they would go to stderr).
  PQsetNoticeProcessor(c_, [](void*, const char*) {}, nullptr);
}

PgConn::~PgConn() {
  if (c_) PQfinish(c_);
}

PgResult PgConn::check(PGresult* r, const std::string& sql) {
  const ExecStatusType s = r ? PQresultStatus(r) : PGRES_FATAL_ERROR;
  if (s == PGRES_COMMAND_OK || s == PGRES_TUPLES_OK) return PgResult(r);
  const char* state = r ? PQresultErrorField(r, PG_DIAG_SQLSTATE) : nullptr;
  std::string sqlstate = state ? state : "";
  std::string message = trimmed(r ? PQresultErrorMessage(r) : PQerrorMessage(c_));
  if (message.empty()) message = trimmed(PQerrorMessage(c_));
  if (r) PQclear(r);
  if (PQstatus(c_) != CONNECTION_OK) sqlstate = "08006";  // connection_failure: the pool drops this one
  // The statement's first words name what failed (the server's message rarely does).
  std::string head = sql.substr(0, 48);
  for (char& ch : head) ch = (ch == '\n') ? ' ' : ch;
  throw PgError(status_of(sqlstate, message + " [in: " + head + "...]"), sqlstate);
}


const std::string& PgConn::prepare(const std::string& sql) {
  auto it = prepared_.find(sql);
  if (it == prepared_.end()) {
    std::string name("s");
    name += std::to_string(prepared_.size());
    check(PQprepare(c_, name.c_str(), sql.c_str(), 0, nullptr), sql);
    it = prepared_.emplace(sql, std::move(name)).first;
  }
  return it->second;
}

PgResult PgConn::exec(const std::string& sql, const PgParams& params) {
  const std::string& name = prepare(sql);
  CallArrays a = arrays_of(params);
  return check(PQexecPrepared(c_, name.c_str(), params.size(), a.values.data(), a.lengths.data(), a.formats.data(),
                              /*resultFormat=*/1),
               sql);
}

void PgConn::exec_each(const std::string& sql, const PgParams& params,
                       const std::function<void(const PgResult&)>& on_row) {
  const std::string& name = prepare(sql);
  CallArrays a = arrays_of(params);
  if (!PQsendQueryPrepared(c_, name.c_str(), params.size(), a.values.data(), a.lengths.data(), a.formats.data(), 1)) {
    check(nullptr, sql);
  }
  PQsetSingleRowMode(c_);
  // Every result must be read before the connection can run anything else, whatever happens on the way.
  std::exception_ptr failure;
  while (PGresult* r = PQgetResult(c_)) {
    if (failure) {
      PQclear(r);
      continue;
    }
    try {
      if (PQresultStatus(r) == PGRES_SINGLE_TUPLE) {
        PgResult row(r);
        on_row(row);
      } else {
        check(r, sql);  // PGRES_TUPLES_OK (the end) or an error, which throws
      }
    } catch (...) {
      failure = std::current_exception();
    }
  }
  if (failure) std::rethrow_exception(failure);
}

PgResult PgConn::exec_once(const std::string& sql, const PgParams& params) {
  CallArrays a = arrays_of(params);
  return check(PQexecParams(c_, sql.c_str(), params.size(), nullptr, a.values.data(), a.lengths.data(),
                            a.formats.data(), 1),
               sql);
}

void PgConn::exec_script(const std::string& sql) { check(PQexec(c_, sql.c_str()), sql); }

PgConn::CallArrays PgConn::arrays_of(const PgParams& params) {
  CallArrays a;
  for (const auto& e : params.entries_) {
    a.values.push_back(e.is_null ? nullptr : (e.binary ? e.external : e.owned.c_str()));
    a.lengths.push_back(e.length);
    a.formats.push_back(e.binary ? 1 : 0);
  }
  return a;
}

PgTransaction::~PgTransaction() {
  if (!done_ && PQstatus(c_.raw()) == CONNECTION_OK) PQclear(PQexec(c_.raw(), "ROLLBACK"));
}

PgPool::~PgPool() = default;

PgPool::Lease PgPool::lease() {
  {
    std::lock_guard lock(mu_);
    if (!idle_.empty()) {
      auto c = std::move(idle_.back());
      idle_.pop_back();
      return Lease(this, std::move(c));
    }
  }
  return Lease(this, std::make_unique<PgConn>(conninfo_));
}

void PgPool::give_back(std::unique_ptr<PgConn> c) {
  // A connection that broke, or was left inside a transaction by an exception, is closed, not reused.
  if (!c->healthy()) return;
  std::lock_guard lock(mu_);
  if (static_cast<int>(idle_.size()) < max_idle_) idle_.push_back(std::move(c));
}

}  // namespace fsdyn::storage::detail
