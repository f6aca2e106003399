#include "server/api_error.h"

#include <google/protobuf/util/json_util.h>
#include <nlohmann/json.hpp>

#include "google/rpc/error_details.pb.h"
#include "google/rpc/status.pb.h"
#include "proto/status_code_name.h"

namespace fsdyn::server {

namespace {
constexpr const char* kDomain = "fsdyn.v1";

google::rpc::Status to_rpc_status(const ApiError& e) {
  google::rpc::Status st;
  st.set_code(static_cast<int>(e.code));
  st.set_message(e.message);
  google::rpc::ErrorInfo info;
  info.set_reason(e.reason.empty() ? code_name(e.code) : e.reason);
  info.set_domain(kDomain);
  for (const auto& [k, v] : e.metadata) (*info.mutable_metadata())[k] = v;
  st.add_details()->PackFrom(info);
  if (!e.field_violations.empty()) {
    google::rpc::BadRequest bad;
    for (const auto& v : e.field_violations) {
      auto* fv = bad.add_field_violations();
      fv->set_field(v.field);
      fv->set_description(v.description);
    }
    st.add_details()->PackFrom(bad);
  }
  if (!e.quota_subject.empty()) {
    google::rpc::QuotaFailure quota;
    auto* qv = quota.add_violations();
    qv->set_subject(e.quota_subject);
    qv->set_description(e.message);
    st.add_details()->PackFrom(quota);
  }
  return st;
}
}  // namespace

ApiError ApiError::invalid_argument(std::string message, std::vector<FieldViolation> violations) {
  ApiError e;
  e.code = grpc::StatusCode::INVALID_ARGUMENT;
  e.message = std::move(message);
  e.reason = "INVALID_ARGUMENT";
  e.field_violations = std::move(violations);
  return e;
}

ApiError ApiError::not_found(const std::string& id) {
  ApiError e;
  e.code = grpc::StatusCode::NOT_FOUND;
  e.message = "run '" + id + "' not found";
  e.reason = "RUN_NOT_FOUND";
  e.metadata["run"] = id;
  return e;
}

ApiError ApiError::failed_precondition(std::string message, std::string reason) {
  ApiError e;
  e.code = grpc::StatusCode::FAILED_PRECONDITION;
  e.message = std::move(message);
  e.reason = std::move(reason);
  return e;
}

ApiError ApiError::resource_exhausted(std::string limit, std::string message, int http_status) {
  ApiError e;
  e.code = grpc::StatusCode::RESOURCE_EXHAUSTED;
  e.message = std::move(message);
  e.reason = "LIMIT_EXCEEDED";
  e.metadata["limit"] = limit;
  e.quota_subject = std::move(limit);
  e.http_status_override = http_status;
  return e;
}

ApiError ApiError::unavailable(std::string message) {
  ApiError e;
  e.code = grpc::StatusCode::UNAVAILABLE;
  e.message = std::move(message);
  e.reason = "SERVER_DRAINING";
  return e;
}

ApiError ApiError::unauthenticated() {
  ApiError e;
  e.code = grpc::StatusCode::UNAUTHENTICATED;
  e.message = "missing or invalid bearer token (send 'authorization: Bearer <token>')";
  e.reason = "UNAUTHENTICATED";
  return e;
}

ApiError ApiError::internal(std::string message) {
  ApiError e;
  e.code = grpc::StatusCode::INTERNAL;
  e.message = std::move(message);
  e.reason = "INTERNAL";
  return e;
}

ApiError ApiError::data_loss(std::string message) {
  ApiError e;
  e.code = grpc::StatusCode::DATA_LOSS;
  e.message = std::move(message);
  e.reason = "DATA_LOSS";
  return e;
}

grpc::Status to_grpc_status(const ApiError& error) {
  return grpc::Status(error.code, error.message, to_rpc_status(error).SerializeAsString());
}

int http_status_for(grpc::StatusCode code) {
  switch (code) {
    case grpc::StatusCode::OK: return 200;
    case grpc::StatusCode::CANCELLED: return 499;
    case grpc::StatusCode::INVALID_ARGUMENT: return 400;
    case grpc::StatusCode::DEADLINE_EXCEEDED: return 504;
    case grpc::StatusCode::NOT_FOUND: return 404;
    case grpc::StatusCode::ALREADY_EXISTS: return 409;
    case grpc::StatusCode::PERMISSION_DENIED: return 403;
    case grpc::StatusCode::RESOURCE_EXHAUSTED: return 429;
    case grpc::StatusCode::FAILED_PRECONDITION: return 400;
    case grpc::StatusCode::ABORTED: return 409;
    case grpc::StatusCode::OUT_OF_RANGE: return 400;
    case grpc::StatusCode::UNIMPLEMENTED: return 501;
    case grpc::StatusCode::UNAVAILABLE: return 503;
    case grpc::StatusCode::DATA_LOSS: return 500;
    case grpc::StatusCode::UNAUTHENTICATED: return 401;
    default: return 500;
  }
}

const char* code_name(grpc::StatusCode code) { return status_code_name(code); }

std::string to_http_json(const ApiError& error) {
  // The details are the same google.rpc messages as on gRPC, in the protobuf JSON mapping with "@type".
  google::rpc::Status st = to_rpc_status(error);
  std::string details = "[";
  google::protobuf::util::JsonPrintOptions opts;
  for (int i = 0; i < st.details_size(); ++i) {
    std::string one;
    // Any -> JSON needs the type in the generated pool, which it is (linked in).
    if (!google::protobuf::util::MessageToJsonString(st.details(i), &one, opts).ok()) continue;
    if (details.size() > 1) details += ",";
    details += one;
  }
  details += "]";
  const int http = error.http_status_override ? error.http_status_override : http_status_for(error.code);
  std::string out = "{\"error\":{\"code\":";
  out += std::to_string(http);
  out += ",\"status\":\"";
  out += code_name(error.code);
  out += "\",\"message\":";
  // The message may quote the request (a path, a field name) in any bytes: invalid UTF-8 becomes U+FFFD instead
  // of an exception (fuzz/regressions/http_request/invalid_utf8_path_404.txt terminated fsdynd).
  out += nlohmann::json(error.message).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  out += ",\"details\":";
  out += details;
  out += "}}";
  return out;
}

}  // namespace fsdyn::server
