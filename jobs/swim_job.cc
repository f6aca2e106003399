// The `swim` job kind (issue 7): fsdyn.v1.SwimSpec -> fsdyn::swim::SwimParams -> fsdyn::swim::run_swim.
// Validation paths are prefixed "swim." (jobs/job_kind.h). A Newton failure ends the run diverged with the
// step and time after the last accepted state has been recorded (solvers/swim/swim.h).
#include <cmath>

#include "jobs/kinds.h"
#include "jobs/swim/swim_convert.h"
#include "solvers/swim/swim.h"

namespace fsdyn::jobs {

JobKind swim_job_kind() {
  JobKind k;
  k.name = "swim";
  k.spec_case = fsdyn::v1::RunSpec::kSwim;
  k.validate = [](const fsdyn::v1::RunSpec& spec, FieldViolations& out) {
    FieldViolations v = out.scoped("swim");
    const fsdyn::swim::SwimParams p = swim::to_params(spec.swim(), v);
    fsdyn::swim::validate(p, v);
  };
  k.estimate = [](const fsdyn::v1::RunSpec& spec) {
    FieldViolations ignored;
    const fsdyn::swim::SwimParams p = swim::to_params(spec.swim(), ignored);
    ResourceEstimate e;
    e.steps = std::ceil(p.end_time / p.time_step);
    const double channels = static_cast<double>(fsdyn::swim::swim_channels(p.elements).size());
    e.samples = (std::floor(e.steps / p.output_every) + 2) * channels;
    const double panels = static_cast<double>(p.panels_per_element) * p.elements;
    // Influence matrices, their per-pair caches and one derivative pair per joint at a time (doubles).
    e.memory_bytes = 8.0 * panels * panels * 12 + 8.0 * 4 * p.elements * p.elements * p.elements;
    e.cells = p.elements + 2;
    return e;
  };
  k.run = [](const fsdyn::v1::RunSpec& spec, SolverContext& ctx) {
    FieldViolations ignored;
    return fsdyn::swim::run_swim(swim::to_params(spec.swim(), ignored), ctx);
  };
  return k;
}

}  // namespace fsdyn::jobs
