// The errors RunService and the transports answer, as the one Status of every layer (base/status.h): each
// builds a Status with the ErrorInfo reason and metadata clients key on (docs/api.md "Errors"). They pick a
// canonical code, never a transport's: server/status_mapping.h turns a Status into gRPC and HTTP answers.
#pragma once

#include <string>
#include <vector>

#include "base/status.h"

namespace fsdyn::server::api {

// INVALID_ARGUMENT with every problem as a field violation (BadRequest).
inline Status invalid_argument(std::string message, std::vector<FieldViolation> violations = {}) {
  return Status::InvalidArgument(std::move(message), std::move(violations)).with_reason("INVALID_ARGUMENT");
}

inline Status internal(std::string message) { return Status::Internal(std::move(message)).with_reason("INTERNAL"); }
inline Status data_loss(std::string message) { return Status::DataLoss(std::move(message)).with_reason("DATA_LOSS"); }

// NOT_FOUND RUN_NOT_FOUND naming the run (metadata run): the same words for an absent run and for another
// user's (docs/operations.md "Ownership").
inline Status run_not_found(const std::string& id) {
  return Status::NotFound("run '" + id + "' not found").with_reason("RUN_NOT_FOUND").with_metadata("run", id);
}

inline Status failed_precondition(std::string message, std::string reason) {
  return Status::FailedPrecondition(std::move(message)).with_reason(std::move(reason));
}

// RESOURCE_EXHAUSTED LIMIT_EXCEEDED naming the limit (QuotaFailure subject, metadata limit); `what` says
// whether it is too large (413), too many (429) or storage full (507).
inline Status limit_exceeded(const std::string& limit, std::string message, Status::Exhaustion what) {
  return Status::ResourceExhausted(std::move(message), limit, what).with_reason("LIMIT_EXCEEDED").with_metadata("limit", limit);
}

// UNAVAILABLE SERVER_DRAINING: the server is shutting down.
inline Status draining(std::string message) { return Status::Unavailable(std::move(message)).with_reason("SERVER_DRAINING"); }

inline Status unauthenticated() {
  return Status::Unauthenticated("missing or invalid bearer token (send 'authorization: Bearer <token>')")
      .with_reason("UNAUTHENTICATED");
}

}  // namespace fsdyn::server::api
