#include "jobs/job_kind.h"

#include <limits>

#include "jobs/prepare.h"

namespace fsdyn::jobs {

StatusOr<PreparedRun> JobKind::prepare(const fsdyn::v1::RunSpec& spec) const {
  StatusOr<PreparedRun> converted = convert(spec);
  if (!converted.ok()) return converted;
  if (!converted->over_bound.ok()) return converted->over_bound;
  if (Status bounded = check_bounded(converted->estimate); !bounded.ok()) return bounded;
  return converted;
}

void JobKind::validate(const fsdyn::v1::RunSpec& spec, FieldViolations& out) const {
  const StatusOr<PreparedRun> converted = convert(spec);
  if (converted.ok()) return;
  for (const auto& v : converted.status().field_violations) out.add(v.field, v.description);
}

ResourceEstimate JobKind::estimate(const fsdyn::v1::RunSpec& spec) const {
  const StatusOr<PreparedRun> converted = convert(spec);
  if (converted.ok()) return converted->estimate;
  constexpr double inf = std::numeric_limits<double>::infinity();
  return {inf, inf, inf, inf, inf};
}

SolverOutcome JobKind::run(const fsdyn::v1::RunSpec& spec, SolverContext& ctx) const {
  StatusOr<PreparedRun> converted = convert(spec);
  if (!converted.ok()) return SolverOutcome::failed("INVALID_SPEC", converted.status().message, 0, 0);
  return converted->run(ctx);
}

}  // namespace fsdyn::jobs
