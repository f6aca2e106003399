// The one place where a fsdyn::Status (base/status.h) becomes a transport's answer: a grpc::Status whose
// grpc-status-details-bin holds a google.rpc.Status (ErrorInfo, BadRequest, QuotaFailure; AIP-193), or an
// HTTP status with the JSON body {"error": {code, status, message, details}} carrying the same details with
// "@type". Nothing else in the server picks a gRPC or HTTP code (docs/api.md "Errors").
//
// HTTP statuses: the google.api mapping of the canonical code (INVALID_ARGUMENT 400, NOT_FOUND 404, ...),
// except RESOURCE_EXHAUSTED by what ran out (Status::Exhaustion: 413 too large, 429 too many, 507 storage
// full) and the reason UNSUPPORTED_MEDIA_TYPE (415: a body that is not JSON).
#pragma once

#include <string>

#include <grpcpp/support/status.h>

#include "base/status.h"

namespace fsdyn::server {

grpc::Status to_grpc_status(const Status& status);

int http_status_of(const Status& status);

// {"error": {"code": <http_status_of>, "status": "NOT_FOUND", "message": "...", "details": [...]}}.
std::string to_http_json(const Status& status);

// An HTTP answer: the status line's code and the JSON body.
struct HttpError {
  int status = 500;
  std::string body;
};
HttpError to_http(const Status& status);

// The answer to a request cpp-httplib refused before any route ran, with the status it chose: 404 (no route)
// is NOT_FOUND NO_ROUTE, 413 (body over max_body_bytes) RESOURCE_EXHAUSTED max_request_bytes; any other
// keeps cpp-httplib's status (400 for a malformed request, 414, ...) under UNKNOWN.
HttpError http_transport_error(int httplib_status, const std::string& method, const std::string& path, size_t max_body_bytes);

}  // namespace fsdyn::server
