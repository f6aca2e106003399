// Submitting a run safely: CreateRun with a request_id (a UUID4 when the caller gives none), retried with
// the same request_id after transient failures, so that a retry never creates a second run (AIP-155; the
// server returns the first run for a repeated request_id).
//
// Invariants: every attempt sends the identical request.
// Thread safety: none needed; each call owns its request.
#pragma once

#include <chrono>
#include <string>

#include "client/call_error.h"
#include "client/connection.h"
#include "fsdyn/v1/runs.pb.h"

namespace fsdyn::client {

struct RetryPolicy {
  int max_attempts = 5;                            // including the first
  std::chrono::milliseconds initial_backoff{100};  // doubled after each failed attempt
  std::chrono::milliseconds max_backoff{2000};
};

// A random version-4 UUID, "xxxxxxxx-xxxx-4xxx-yxxx-xxxxxxxxxxxx".
std::string new_request_id();

// True for the codes after which the same request may be sent again: UNAVAILABLE, DEADLINE_EXCEEDED,
// ABORTED. A refused spec (INVALID_ARGUMENT) or a limit (RESOURCE_EXHAUSTED) is not retried.
bool is_retryable(grpc::StatusCode code);

struct CreateRunResult {
  fsdyn::v1::Run run;
  CallError error;  // ok() on success
  int attempts = 0;
};

// Sends `request` (its request_id filled in when empty) until it succeeds, fails for good, or the attempts
// run out.
CreateRunResult create_run(Connection& conn, fsdyn::v1::CreateRunRequest request, const RetryPolicy& policy = {});

}  // namespace fsdyn::client
