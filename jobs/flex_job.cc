// The `flex` job kind (issue 4): fsdyn.v1.FlexSpec -> fsdyn::flex::FlexParams -> fsdyn::flex::run.
// Validation paths are prefixed "flex." (jobs/job_kind.h); a diverging run ends with SOLVER_DIVERGED and the
// step and time after recording what it computed (solvers/flex/flex.h).
#include <cmath>

#include "jobs/flex/flex_convert.h"
#include "jobs/kinds.h"
#include "solvers/flex/flex.h"
#ifdef FSDYN_HAVE_COUPLE
#include "solvers/couple/slosh_liquid.h"
#endif

namespace fsdyn::jobs {

namespace {

double or_default(double v, double d) { return v == 0 ? d : v; }

// FlexSpec -> FlexParams with the SLOSH liquid (FlexLiquid.slosh): flex::to_params knows the other models;
// the SLOSH tanks are converted as NONE there and completed here (docs/flex.md, coupled mode).
fsdyn::flex::FlexParams to_params_with_slosh(const fsdyn::v1::FlexSpec& spec, FieldViolations& out) {
  fsdyn::v1::FlexSpec plain = spec;
  for (auto& t : *plain.mutable_tanks())
    if (t.liquid().model() == fsdyn::v1::FlexLiquid::SLOSH) t.mutable_liquid()->set_model(fsdyn::v1::FlexLiquid::NONE);
  fsdyn::flex::FlexParams p = flex::to_params(plain, out);
  bool any = false;
  for (int i = 0; i < spec.tanks_size() && i < int(p.tanks.size()); ++i) {
    const auto& l = spec.tanks(i).liquid();
    if (l.model() != fsdyn::v1::FlexLiquid::SLOSH) continue;
    any = true;
    auto& ts = p.tanks[std::size_t(i)];
    ts.liquid = fsdyn::flex::LiquidKind::kSlosh;
    const auto& s = l.slosh();
    fsdyn::flex::SloshLiquidSpec d;
    ts.slosh.cells_per_radius = s.cells_per_radius() == 0 ? d.cells_per_radius : s.cells_per_radius();
    ts.slosh.fill_fraction = or_default(s.fill_fraction(), d.fill_fraction);
    ts.slosh.density = or_default(s.density(), d.density);
    ts.slosh.viscosity = or_default(s.viscosity(), d.viscosity);
    ts.slosh.tank_radius = or_default(s.tank_radius(), d.tank_radius);
    ts.slosh.cfl = or_default(s.cfl(), d.cfl);
    switch (s.coupling()) {
      case fsdyn::v1::FlexSloshLiquid::COUPLING_UNSPECIFIED:
      case fsdyn::v1::FlexSloshLiquid::MASS_PROPERTIES:
        ts.slosh.coupling = fsdyn::flex::SloshLiquidSpec::Coupling::kMassProperties;
        break;
      case fsdyn::v1::FlexSloshLiquid::TRACTION: ts.slosh.coupling = fsdyn::flex::SloshLiquidSpec::Coupling::kTraction; break;
      default:
        out.add("tanks[" + std::to_string(i) + "].liquid.slosh.coupling",
                "unknown coupling mode " + std::to_string(s.coupling()) + " (MASS_PROPERTIES or TRACTION)");
    }
  }
#ifdef FSDYN_HAVE_COUPLE
  if (any) p.liquid_factory = couple::slosh_liquid_factory();
#else
  (void)any;  // flex::validate reports SLOSH tanks without a factory
#endif
  return p;
}

// Cells of the flow grid of one SLOSH tank: the sphere's bounding box plus one cell each side.
double slosh_cells(const fsdyn::flex::TankSpec& t) {
  if (t.liquid != fsdyn::flex::LiquidKind::kSlosh) return 0;
  const double n = 2.0 * t.slosh.cells_per_radius + 2;
  return n * n * n;
}

}  // namespace

JobKind flex_job_kind() {
  JobKind k;
  k.name = "flex";
  k.spec_case = fsdyn::v1::RunSpec::kFlex;
  k.validate = [](const fsdyn::v1::RunSpec& spec, FieldViolations& out) {
    FieldViolations v = out.scoped("flex");
    const fsdyn::flex::FlexParams p = to_params_with_slosh(spec.flex(), v);
    fsdyn::flex::validate(p, v);
  };
  k.estimate = [](const fsdyn::v1::RunSpec& spec) {
    FieldViolations ignored;
    const fsdyn::flex::FlexParams p = to_params_with_slosh(spec.flex(), ignored);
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
    // Coupled liquids: their flow grids (~45 doubles a cell, slosh_solver.h estimate_memory_bytes) and 3
    // extra channels each.
    for (const auto& t : p.tanks) {
      e.cells += slosh_cells(t);
      e.memory_bytes += 45.0 * 8 * slosh_cells(t);
      if (t.liquid == fsdyn::flex::LiquidKind::kSlosh) e.samples += 5.0 * e.samples / std::max(channels, 1.0);
    }
    return e;
  };
  k.run = [](const fsdyn::v1::RunSpec& spec, SolverContext& ctx) {
    FieldViolations ignored;
    return fsdyn::flex::run(to_params_with_slosh(spec.flex(), ignored), ctx);
  };
  return k;
}

}  // namespace fsdyn::jobs
