// ApiError is a failed API call, independent of transport: a canonical code, a message, and the structured
// details of AIP-193 (field violations, the ErrorInfo reason and metadata, a quota violation). The gRPC
// service turns it into a grpc::Status with a google.rpc.Status in grpc-status-details-bin; the HTTP gateway
// into {"error": {code, status, message, details}} with the matching HTTP status.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include <grpcpp/support/status.h>

#include "solvers/common/field_violations.h"

namespace fsdyn::server {

struct ApiError {
  grpc::StatusCode code = grpc::StatusCode::UNKNOWN;
  std::string message;
  std::string reason;                            // ErrorInfo.reason, UPPER_SNAKE_CASE
  std::map<std::string, std::string> metadata;   // ErrorInfo.metadata
  std::vector<FieldViolation> field_violations;  // BadRequest
  std::string quota_subject;                     // QuotaFailure: the limit that was hit
  int http_status_override = 0;                  // e.g. 413 for an oversized run (else from code)

  static ApiError invalid_argument(std::string message, std::vector<FieldViolation> violations = {});
  static ApiError not_found(const std::string& id);
  static ApiError failed_precondition(std::string message, std::string reason);
  static ApiError resource_exhausted(std::string limit, std::string message, int http_status);
  static ApiError unavailable(std::string message);
  static ApiError unauthenticated();
  static ApiError internal(std::string message);
  static ApiError data_loss(std::string message);
};

// The result of an API call: a value or an error.
template <typename T>
class ApiResult {
 public:
  ApiResult(T value) : value_(std::move(value)) {}          // NOLINT: implicit by design
  ApiResult(ApiError error) : error_(std::move(error)) {}   // NOLINT
  bool ok() const { return !error_.has_value(); }
  const T& value() const { return *value_; }
  T& value() { return *value_; }
  const ApiError& error() const { return *error_; }

 private:
  std::optional<T> value_;
  std::optional<ApiError> error_;
};

// gRPC status with a serialized google.rpc.Status (BadRequest, ErrorInfo, QuotaFailure) as details.
grpc::Status to_grpc_status(const ApiError& error);

// HTTP status for a gRPC code (the google.api mapping: INVALID_ARGUMENT 400, NOT_FOUND 404, ...).
int http_status_for(grpc::StatusCode code);
const char* code_name(grpc::StatusCode code);

// {"error": {"code": <http>, "status": "...", "message": "...", "details": [...]}} (AIP-193 JSON form).
std::string to_http_json(const ApiError& error);

}  // namespace fsdyn::server
