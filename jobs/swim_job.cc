// The `swim` job kind (issue 7): fsdyn.v1.SwimSpec -> fsdyn::swim::SwimParams -> fsdyn::swim::run_swim.
// Validation paths are prefixed "swim." (jobs/job_kind.h). A Newton failure ends the run diverged with the
// step and time after the last accepted state has been recorded (solvers/swim/swim.h).
#include <cmath>

#include "jobs/kinds.h"
#include "jobs/prepare.h"
#include "jobs/swim/swim_convert.h"
#include "solvers/swim/swim.h"

namespace fsdyn::jobs {

namespace {

ResourceEstimate estimate(const fsdyn::swim::SwimParams& p) {
  ResourceEstimate e;
  e.steps = std::ceil(p.end_time / p.time_step);
  const double channels = static_cast<double>(fsdyn::swim::swim_channels(p.elements).size());
  e.samples = (std::floor(e.steps / p.output_every) + 2) * channels;
  const double panels = static_cast<double>(p.panels_per_element) * p.elements;
  // Influence matrices, their per-pair caches and one derivative pair per joint at a time (doubles).
  e.memory_bytes = 8.0 * panels * panels * 12 + 8.0 * 4 * p.elements * p.elements * p.elements;
  e.cells = p.elements + 2;
  return e;
}

StatusOr<PreparedRun> convert(const fsdyn::v1::RunSpec& spec) {
  FieldViolations v;
  FieldViolations scoped = v.scoped("swim");
  fsdyn::swim::SwimParams p = swim::to_params(spec.swim(), scoped);
  fsdyn::swim::validate(p, scoped);
  if (!v.empty()) return invalid_spec(v);
  const ResourceEstimate e = estimate(p);  // before p moves into the run
  return prepared(e, std::move(p), [](const fsdyn::swim::SwimParams& in, SolverContext& ctx) {
    return fsdyn::swim::run_swim(in, ctx);
  });
}

}  // namespace

JobKind swim_job_kind() { return JobKind{"swim", fsdyn::v1::RunSpec::kSwim, convert}; }

}  // namespace fsdyn::jobs
