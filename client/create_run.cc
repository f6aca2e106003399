#include "client/create_run.h"

#include <fmt/format.h>

#include <random>
#include <thread>

namespace fsdyn::client {

std::string new_request_id() {
  thread_local std::mt19937_64 rng{std::random_device{}()};
  const uint64_t hi = rng(), lo = rng();
  // RFC 4122 section 4.4: version 4 in bits 12-15 of time_hi, variant 10 in the top bits of clock_seq.
  const uint64_t h = (hi & 0xFFFFFFFFFFFF0FFFULL) | 0x0000000000004000ULL;
  const uint64_t l = (lo & 0x3FFFFFFFFFFFFFFFULL) | 0x8000000000000000ULL;
  return fmt::format("{:08x}-{:04x}-{:04x}-{:04x}-{:012x}", h >> 32, (h >> 16) & 0xFFFF, h & 0xFFFF, l >> 48,
                     l & 0xFFFFFFFFFFFFULL);
}

bool is_retryable(grpc::StatusCode code) {
  return code == grpc::StatusCode::UNAVAILABLE || code == grpc::StatusCode::DEADLINE_EXCEEDED ||
         code == grpc::StatusCode::ABORTED;
}

CreateRunResult create_run(Connection& conn, fsdyn::v1::CreateRunRequest request, const RetryPolicy& policy) {
  if (request.request_id().empty()) request.set_request_id(new_request_id());
  CreateRunResult result;
  auto backoff = policy.initial_backoff;
  for (int attempt = 1; attempt <= std::max(1, policy.max_attempts); ++attempt) {
    result.attempts = attempt;
    auto ctx = conn.context();
    result.run.Clear();
    const grpc::Status status = conn.runs().CreateRun(ctx.get(), request, &result.run);
    result.error = decode_status(status);
    if (status.ok() || !is_retryable(status.error_code()) || attempt == policy.max_attempts) break;
    std::this_thread::sleep_for(backoff);
    backoff = std::min(backoff * 2, policy.max_backoff);
  }
  return result;
}

}  // namespace fsdyn::client
