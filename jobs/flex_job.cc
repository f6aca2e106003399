// The `flex` job kind (issue 4): fsdyn.v1.FlexSpec -> fsdyn::flex::FlexParams (jobs/flex/flex_convert.h, one
// conversion, SLOSH tanks included) -> fsdyn::flex::run. Validation paths are prefixed "flex."
// (jobs/job_kind.h); a diverging run ends with SOLVER_DIVERGED and the step and time after recording what it
// computed (solvers/flex/flex.h).
#include <algorithm>
#include <cmath>

#include "jobs/flex/flex_convert.h"
#include "jobs/kinds.h"
#include "jobs/prepare.h"
#include "solvers/flex/flex.h"
#ifdef FSDYN_HAVE_COUPLE
#include "solvers/couple/slosh_liquid.h"
#endif

namespace fsdyn::jobs {

namespace {

// Cells of the flow grid of one SLOSH tank: the sphere's bounding box plus one cell each side.
double slosh_cells(const fsdyn::flex::TankSpec& t) {
  if (t.liquid != fsdyn::flex::LiquidKind::kSlosh) return 0;
  const double n = 2.0 * t.slosh.cells_per_radius + 2;
  return n * n * n;
}

ResourceEstimate estimate(const fsdyn::flex::FlexParams& p) {
  ResourceEstimate e;
  double dofs = 3;
  for (const auto& b : p.model.beams) dofs += 4.0 * b.elements;
  // 12 rigid and energy channels, per tank 3 displacements and a liquid output, per beam 2 tip deflections
  // (solvers/flex/flex.cc "Channels"); a coupled tank adds 5 liquid outputs (below).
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
  // Coupled liquids: their flow grids (~45 doubles a cell, slosh_solver.h estimate_memory_bytes) and 5
  // extra channels each.
  for (const auto& t : p.tanks) {
    e.cells += slosh_cells(t);
    e.memory_bytes += 45.0 * 8 * slosh_cells(t);
    if (t.liquid == fsdyn::flex::LiquidKind::kSlosh) e.samples += 5.0 * e.samples / std::max(channels, 1.0);
  }
  return e;
}

StatusOr<PreparedRun> convert(const fsdyn::v1::RunSpec& spec) {
  FieldViolations v;
  FieldViolations scoped = v.scoped("flex");
  fsdyn::flex::FlexParams p = flex::to_params(spec.flex(), scoped);
#ifdef FSDYN_HAVE_COUPLE
  const bool coupled = std::any_of(p.tanks.begin(), p.tanks.end(),
                                   [](const auto& t) { return t.liquid == fsdyn::flex::LiquidKind::kSlosh; });
  if (coupled) p.liquid_factory = couple::slosh_liquid_factory();
#endif
  // Without fsdyn_couple, flex::validate reports SLOSH tanks without a factory.
  fsdyn::flex::validate(p, scoped);
  if (!v.empty()) return invalid_spec(v);
  const ResourceEstimate e = estimate(p);  // before p moves into the run
  return prepared(e, std::move(p), [](const fsdyn::flex::FlexParams& in, SolverContext& ctx) {
    return fsdyn::flex::run(in, ctx);
  });
}

}  // namespace

JobKind flex_job_kind() { return JobKind{"flex", fsdyn::v1::RunSpec::kFlex, convert}; }

}  // namespace fsdyn::jobs
