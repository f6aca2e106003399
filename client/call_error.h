// A CallError is what a failed RPC means to a user: the canonical code, the server's message, every field
// violation of a refused spec (google.rpc.BadRequest), and the ErrorInfo reason and metadata, decoded from the
// google.rpc.Status the server puts in the `grpc-status-details-bin` trailer (AIP-193;
// docs/reference/service-conventions.md section 0, item 7).
//
// Invariants: ok() iff code == grpc::StatusCode::OK.
// Thread safety: a value type; no shared state.
#pragma once

#include <grpcpp/support/status.h>

#include <map>
#include <string>
#include <vector>

namespace fsdyn::client {

struct FieldViolation {
  std::string field;        // proto field path, e.g. "rig.p"
  std::string description;  // the rule it breaks
};

struct CallError {
  grpc::StatusCode code = grpc::StatusCode::OK;
  std::string message;
  std::vector<FieldViolation> violations;
  std::string reason;  // ErrorInfo.reason, e.g. SOLVER_DIVERGED
  std::map<std::string, std::string> metadata;

  bool ok() const { return code == grpc::StatusCode::OK; }
};

// Decodes a gRPC status, including its binary details when present. Malformed details are ignored (the
// code and message are still returned).
CallError decode_status(const grpc::Status& status);

// The canonical name of a code: "INVALID_ARGUMENT".
const char* code_name(grpc::StatusCode code);

// The CLI exit code for a failed call (docs/cli.md "Exit codes"): 3 when the server cannot be reached
// (UNAVAILABLE, DEADLINE_EXCEEDED), 2 when the request was refused (INVALID_ARGUMENT, NOT_FOUND,
// ALREADY_EXISTS, FAILED_PRECONDITION, OUT_OF_RANGE, RESOURCE_EXHAUSTED, UNAUTHENTICATED, PERMISSION_DENIED),
// 1 otherwise.
int exit_code_for(const CallError& error);

// Human-readable lines: "error: INVALID_ARGUMENT: message", then one "field: description" line per
// violation, then "reason: X" when set.
std::string format_error(const CallError& error);

}  // namespace fsdyn::client
