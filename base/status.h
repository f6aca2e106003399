// Status is the outcome of every fallible call in fsdyn, in every layer (storage, jobs, server, client): a
// canonical code, a message, and the structured details a client needs to act on it (AIP-193: the ErrorInfo
// reason and metadata, every field violation of a bad input, the limit that was hit). It knows nothing of
// gRPC or HTTP: server/status_mapping.h is the one place that turns it into a grpc::Status or an HTTP answer.
//
// Codes are the gRPC canonical codes with their numbers (google/rpc/code.proto), so a code stored in a run's
// error (storage::RunError::code) and a Status code are the same number.
#pragma once

#include <map>
#include <string>
#include <utility>
#include <vector>

#include "base/field_violation.h"

namespace fsdyn {

class Status {
 public:
  enum class Code {
    kOk = 0,
    kCancelled = 1,
    kUnknown = 2,
    kInvalidArgument = 3,
    kDeadlineExceeded = 4,
    kNotFound = 5,
    kAlreadyExists = 6,
    kPermissionDenied = 7,
    kResourceExhausted = 8,
    kFailedPrecondition = 9,
    kAborted = 10,
    kOutOfRange = 11,
    kUnimplemented = 12,
    kInternal = 13,
    kUnavailable = 14,
    kDataLoss = 15,
    kUnauthenticated = 16,
  };

  // Which resource a kResourceExhausted names; it decides the HTTP status (server/status_mapping.h).
  enum class Exhaustion {
    kNone,
    kTooLarge,     // one request or run is over a size limit (HTTP 413)
    kTooMany,      // a rate or count limit: queue full, too many runs (HTTP 429)
    kStorageFull,  // the disk or the database's size cap (HTTP 507)
  };

  Status() = default;
  Status(Code c, std::string m) : code(c), message(std::move(m)) {}

  Code code = Code::kOk;
  std::string message;
  std::string reason;                            // ErrorInfo.reason, UPPER_SNAKE_CASE (e.g. SOLVER_DIVERGED)
  std::map<std::string, std::string> metadata;   // ErrorInfo.metadata (e.g. step, time)
  std::vector<FieldViolation> field_violations;  // BadRequest: every problem of a bad input
  std::string quota_subject;                     // QuotaFailure: the limit that was hit (e.g. "max_cells")
  Exhaustion exhaustion = Exhaustion::kNone;

  bool ok() const { return code == Code::kOk; }

  // Adds ErrorInfo details and returns *this, for one-line construction:
  //   return Status::FailedPrecondition("run is SUCCEEDED").with_reason("RUN_ENDED");
  Status& with_reason(std::string r) & { reason = std::move(r); return *this; }
  Status&& with_reason(std::string r) && { reason = std::move(r); return std::move(*this); }
  Status& with_metadata(const std::string& key, std::string value) & { metadata[key] = std::move(value); return *this; }
  Status&& with_metadata(const std::string& key, std::string value) && {
    metadata[key] = std::move(value);
    return std::move(*this);
  }

  static Status Ok() { return {}; }
  static Status Cancelled(std::string m) { return {Code::kCancelled, std::move(m)}; }
  static Status InvalidArgument(std::string m, std::vector<FieldViolation> violations = {}) {
    Status s(Code::kInvalidArgument, std::move(m));
    s.field_violations = std::move(violations);
    return s;
  }
  static Status DeadlineExceeded(std::string m) { return {Code::kDeadlineExceeded, std::move(m)}; }
  static Status NotFound(std::string m) { return {Code::kNotFound, std::move(m)}; }
  static Status AlreadyExists(std::string m) { return {Code::kAlreadyExists, std::move(m)}; }
  static Status PermissionDenied(std::string m) { return {Code::kPermissionDenied, std::move(m)}; }
  // `subject` names the limit (QuotaFailure.subject); `what` picks the HTTP status.
  static Status ResourceExhausted(std::string m, std::string subject = {}, Exhaustion what = Exhaustion::kTooMany) {
    Status s(Code::kResourceExhausted, std::move(m));
    s.quota_subject = std::move(subject);
    s.exhaustion = what;
    return s;
  }
  static Status FailedPrecondition(std::string m) { return {Code::kFailedPrecondition, std::move(m)}; }
  static Status Aborted(std::string m) { return {Code::kAborted, std::move(m)}; }
  static Status OutOfRange(std::string m) { return {Code::kOutOfRange, std::move(m)}; }
  static Status Unimplemented(std::string m) { return {Code::kUnimplemented, std::move(m)}; }
  static Status Internal(std::string m) { return {Code::kInternal, std::move(m)}; }
  static Status Unavailable(std::string m) { return {Code::kUnavailable, std::move(m)}; }
  static Status DataLoss(std::string m) { return {Code::kDataLoss, std::move(m)}; }
  static Status Unauthenticated(std::string m) { return {Code::kUnauthenticated, std::move(m)}; }
};

// "NOT_FOUND", ... (the canonical names, as google.rpc.Code spells them).
const char* code_name(Status::Code code);

}  // namespace fsdyn
