// What every JobKind::prepare (jobs/job_kind.h) does the same way: turn collected field violations into the
// INVALID_ARGUMENT Status, check that an estimate is bounded (docs/design.md "Bounded runs"), and wrap a
// converted solver input and its runner into a PreparedRun. Thread safety: pure functions.
#pragma once

#include <memory>
#include <string>
#include <utility>

#include "base/status_or.h"
#include "jobs/job_kind.h"

namespace fsdyn::jobs {

// Bytes one stored sample takes: its time and its value, float64 each (storage/ chunks, docs/storage.md).
inline constexpr double kBytesPerStoredSample = 16;

// INVALID_ARGUMENT carrying every violation of `v` (REQUIRES: !v.empty()).
Status invalid_spec(const FieldViolations& v);

// RESOURCE_EXHAUSTED (413) naming `subject`: the run is over a bound the job itself knows.
Status too_large(const std::string& subject, const std::string& message);

// Refuses an estimate with a figure that is not a finite, non-negative number (an end time of 1e308 s, a
// grid of 1e300 cells), naming the figure ("steps").
Status check_bounded(const ResourceEstimate& e);

// The PreparedRun of `input` (moved into the run, shared so that the PreparedRun stays copyable) run by
// `runner(const Input&, SolverContext&)`; fills estimate.stored_bytes from its samples. `over_bound`: the
// kind's bound the run is over, if any (too_large(...)).
template <typename Input, typename Runner>
PreparedRun prepared(ResourceEstimate estimate, Input input, Runner runner, Status over_bound = Status::Ok()) {
  estimate.stored_bytes = estimate.samples * kBytesPerStoredSample;
  auto held = std::make_shared<const Input>(std::move(input));
  return PreparedRun{estimate, std::move(over_bound), [held, runner](SolverContext& ctx) { return runner(*held, ctx); }};
}

}  // namespace fsdyn::jobs
