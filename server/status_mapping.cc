#include "server/status_mapping.h"

#include <google/protobuf/util/json_util.h>
#include <nlohmann/json.hpp>

#include "google/rpc/error_details.pb.h"
#include "google/rpc/status.pb.h"

namespace fsdyn::server {

namespace {
constexpr const char* kDomain = "fsdyn.v1";

google::rpc::Status to_rpc_status(const Status& s) {
  google::rpc::Status st;
  st.set_code(static_cast<int>(s.code));
  st.set_message(s.message);
  google::rpc::ErrorInfo info;
  info.set_reason(s.reason.empty() ? code_name(s.code) : s.reason);
  info.set_domain(kDomain);
  for (const auto& [k, v] : s.metadata) (*info.mutable_metadata())[k] = v;
  st.add_details()->PackFrom(info);
  if (!s.field_violations.empty()) {
    google::rpc::BadRequest bad;
    for (const auto& v : s.field_violations) {
      auto* fv = bad.add_field_violations();
      fv->set_field(v.field);
      fv->set_description(v.description);
    }
    st.add_details()->PackFrom(bad);
  }
  if (!s.quota_subject.empty()) {
    google::rpc::QuotaFailure quota;
    auto* qv = quota.add_violations();
    qv->set_subject(s.quota_subject);
    qv->set_description(s.message);
    st.add_details()->PackFrom(quota);
  }
  return st;
}

// The google.api HTTP mapping of the canonical codes (google/rpc/code.proto comments).
int canonical_http_status(Status::Code code) {
  switch (code) {
    case Status::Code::kOk: return 200;
    case Status::Code::kCancelled: return 499;
    case Status::Code::kInvalidArgument: return 400;
    case Status::Code::kDeadlineExceeded: return 504;
    case Status::Code::kNotFound: return 404;
    case Status::Code::kAlreadyExists: return 409;
    case Status::Code::kPermissionDenied: return 403;
    case Status::Code::kResourceExhausted: return 429;
    case Status::Code::kFailedPrecondition: return 400;
    case Status::Code::kAborted: return 409;
    case Status::Code::kOutOfRange: return 400;
    case Status::Code::kUnimplemented: return 501;
    case Status::Code::kUnavailable: return 503;
    case Status::Code::kDataLoss: return 500;
    case Status::Code::kUnauthenticated: return 401;
    case Status::Code::kUnknown:
    case Status::Code::kInternal: return 500;
  }
  return 500;
}

std::string json_body(const Status& s, int http_status) {
  // The details are the same google.rpc messages as on gRPC, in the protobuf JSON mapping with "@type".
  google::rpc::Status st = to_rpc_status(s);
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
  std::string out = "{\"error\":{\"code\":";
  out += std::to_string(http_status);
  out += ",\"status\":\"";
  out += code_name(s.code);
  out += "\",\"message\":";
  // The message may quote the request (a path, a field name) in any bytes: invalid UTF-8 becomes U+FFFD instead
  // of an exception (fuzz/regressions/http_request/invalid_utf8_path_404.txt terminated fsdynd).
  out += nlohmann::json(s.message).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  out += ",\"details\":";
  out += details;
  out += "}}";
  return out;
}
}  // namespace

grpc::Status to_grpc_status(const Status& status) {
  if (status.ok()) return grpc::Status::OK;
  return grpc::Status(static_cast<grpc::StatusCode>(status.code), status.message, to_rpc_status(status).SerializeAsString());
}

int http_status_of(const Status& status) {
  if (status.code == Status::Code::kResourceExhausted) {
    switch (status.exhaustion) {
      case Status::Exhaustion::kTooLarge: return 413;
      case Status::Exhaustion::kStorageFull: return 507;
      case Status::Exhaustion::kTooMany:
      case Status::Exhaustion::kNone: return 429;
    }
  }
  if (status.reason == "UNSUPPORTED_MEDIA_TYPE") return 415;
  return canonical_http_status(status.code);
}

std::string to_http_json(const Status& status) { return json_body(status, http_status_of(status)); }

HttpError to_http(const Status& status) { return {http_status_of(status), to_http_json(status)}; }

HttpError http_transport_error(int httplib_status, const std::string& method, const std::string& path, size_t max_body_bytes) {
  if (httplib_status == 413) {
    const Status s = Status::ResourceExhausted("request body is larger than the limit of max_request_bytes = " +
                                                   std::to_string(max_body_bytes) + " bytes",
                                               "max_request_bytes", Status::Exhaustion::kTooLarge)
                         .with_reason("LIMIT_EXCEEDED")
                         .with_metadata("limit", "max_request_bytes");
    return to_http(s);
  }
  if (httplib_status == 404)
    return to_http(Status::NotFound("no route for " + method + " " + path + " (see /v1/openapi.json)").with_reason("NO_ROUTE"));
  // cpp-httplib's own refusal (400 malformed request, 414 URI too long, ...): its status stands.
  return {httplib_status, json_body(Status(Status::Code::kUnknown, "HTTP error " + std::to_string(httplib_status)), httplib_status)};
}

}  // namespace fsdyn::server
