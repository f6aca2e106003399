#include "client/call_error.h"

#include "proto/status_code_name.h"

#include <fmt/format.h>

#include "google/rpc/error_details.pb.h"
#include "google/rpc/status.pb.h"

namespace fsdyn::client {

CallError decode_status(const grpc::Status& status) {
  CallError e;
  e.code = status.error_code();
  e.message = status.error_message();
  if (status.ok() || status.error_details().empty()) return e;
  google::rpc::Status details;
  if (!details.ParseFromString(status.error_details())) return e;
  if (e.message.empty()) e.message = details.message();
  for (const auto& any : details.details()) {
    google::rpc::BadRequest bad;
    google::rpc::ErrorInfo info;
    if (any.Is<google::rpc::BadRequest>() && any.UnpackTo(&bad)) {
      for (const auto& v : bad.field_violations()) e.violations.push_back({v.field(), v.description()});
    } else if (any.Is<google::rpc::ErrorInfo>() && any.UnpackTo(&info)) {
      e.reason = info.reason();
      for (const auto& [k, v] : info.metadata()) e.metadata[k] = v;
    }
  }
  return e;
}

const char* code_name(grpc::StatusCode code) { return status_code_name(code); }

int exit_code_for(const CallError& error) {
  switch (error.code) {
    case grpc::StatusCode::OK: return 0;
    case grpc::StatusCode::UNAVAILABLE:
    case grpc::StatusCode::DEADLINE_EXCEEDED: return 3;
    case grpc::StatusCode::INVALID_ARGUMENT:
    case grpc::StatusCode::NOT_FOUND:
    case grpc::StatusCode::ALREADY_EXISTS:
    case grpc::StatusCode::FAILED_PRECONDITION:
    case grpc::StatusCode::OUT_OF_RANGE:
    case grpc::StatusCode::RESOURCE_EXHAUSTED:
    case grpc::StatusCode::UNAUTHENTICATED:
    case grpc::StatusCode::PERMISSION_DENIED: return 2;
    default: return 1;
  }
}

std::string format_error(const CallError& error) {
  std::string out = fmt::format("error: {}: {}\n", code_name(error.code), error.message);
  for (const auto& v : error.violations) out += fmt::format("{}: {}\n", v.field, v.description);
  if (!error.reason.empty()) out += fmt::format("reason: {}\n", error.reason);
  return out;
}

}  // namespace fsdyn::client
