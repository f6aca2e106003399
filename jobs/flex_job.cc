// The `flex` job kind (issue 4): fsdyn.v1.FlexSpec -> fsdyn::flex::FlexParams -> fsdyn::flex::run.
// Validation paths are prefixed "flex." (jobs/job_kind.h); a diverging run ends with SOLVER_DIVERGED and the
// step and time after recording what it computed (solvers/flex/flex.h).
#include <cmath>

#include "jobs/flex/flex_convert.h"
#include "jobs/kinds.h"
#include "solvers/flex/flex.h"

namespace fsdyn::jobs {

JobKind flex_job_kind() {
  JobKind k;
  k.name = "flex";
  k.spec_case = fsdyn::v1::RunSpec::kFlex;
  k.validate = [](const fsdyn::v1::RunSpec& spec, FieldViolations& out) {
    FieldViolations v = out.scoped("flex");
    const fsdyn::flex::FlexParams p = flex::to_params(spec.flex(), v);
    fsdyn::flex::validate(p, v);
  };
  k.estimate = [](const fsdyn::v1::RunSpec& spec) {
    FieldViolations ignored;
    const fsdyn::flex::FlexParams p = flex::to_params(spec.flex(), ignored);
    ResourceEstimate e;
    double dofs = 3;
    for (const auto& b : p.model.beams) dofs += 4.0 * b.elements;
    const double channels = 12 + 4.0 * p.tanks.size() + 2.0 * p.model.beams.size();
    if (p.analysis == fsdyn::flex::FlexParams::Analysis::kModal) {
      e.steps = 1;
      e.samples = 4.0 * p.modal.modes;
      e.memory_bytes = 8.0 * 4 * dofs * dofs * 4 + 8.0 * 30 * dofs * dofs;
    } else {
      e.steps = std::ceil(p.end_time / p.integrator.dt);
      const double out_dt = p.output_interval > 0 ? p.output_interval : p.integrator.dt;
      e.samples = (std::ceil(p.end_time / out_dt) + 2) * channels;
      e.memory_bytes = 8.0 * 30 * dofs * dofs;  // constant tensors of the assembled model
    }
    e.cells = dofs;
    return e;
  };
  k.run = [](const fsdyn::v1::RunSpec& spec, SolverContext& ctx) {
    FieldViolations ignored;
    return fsdyn::flex::run(flex::to_params(spec.flex(), ignored), ctx);
  };
  return k;
}

}  // namespace fsdyn::jobs
