#include "jobs/rig/cfd_liquid_convert.h"

#include <cmath>
#include <string>

#include "jobs/rig/spec_convert.h"
#ifdef FSDYN_HAVE_COUPLE
#include "solvers/couple/rig_cfd.h"
#include "solvers/couple/rig_cfd_equivalents.h"
#endif

namespace fsdyn::jobs::rig_spec {

#ifdef FSDYN_HAVE_COUPLE

namespace {

constexpr int kChannels = 26;  // couple::run_rig_cfd's channels

// base_ok (may be null): the seed fields converted without a violation, so that p's rig is meaningful.
couple::RigCfdParams to_cfd_params(const fsdyn::v1::RigSpec& spec, FieldViolations& v, bool* base_ok = nullptr) {
  fsdyn::rig::RigParams wet;
  FieldViolations base;
  to_params(spec, base, &wet);
  for (const auto& f : base.list()) v.add(f.field, f.description);
  if (base_ok) *base_ok = base.empty();
  const fsdyn::v1::RigCfdLiquid& c = spec.cfd_liquid();
  if (!spec.has_spherical_tank()) v.add("cfd_liquid", "needs spherical_tank (the tanks' radius, fill and density)");
  for (const char* f : {"theta1", "phi1", "theta2", "phi2"}) {
    const auto* d = spec.damping().GetDescriptor()->FindFieldByName(f);
    if (spec.damping().GetReflection()->GetDouble(spec.damping(), d) != 0)
      v.add(std::string("damping.") + f, "must be 0 with cfd_liquid (the liquid's own viscosity damps it)");
  }
  if (spec.spin().ramp_time() != 0 || spec.spin().modulation_amplitude() != 0)
    v.add("spin", "cfd_liquid holds a constant spin rate: ramp_time and modulation_amplitude must be 0");
  if (spec.collar().action() == fsdyn::v1::RigCollar::STOP) v.add("collar.action", "STOP is not supported with cfd_liquid");
  couple::TankLiquidSpec tank;
  tank.shape = slosh::TankShape::sphere(wet.tank_radius > 0 ? wet.tank_radius : 1);
  tank.fill_fraction = spec.spherical_tank().fill_fraction();
  // The density in SI (spec_convert's factor, as for the analogy).
  tank.liquid.density = spec.spherical_tank().liquid_density() *
                        (spec.units() == fsdyn::v1::RigSpec::US ? kSlug / (kFoot * kFoot * kFoot) : 1.0);
  tank.liquid.viscosity = c.viscosity() == 0 ? 1.002e-3 : c.viscosity();
  tank.cells_per_radius = c.cells_per_radius() == 0 ? 12 : c.cells_per_radius();
  tank.cfl = c.cfl() == 0 ? 0.4 : c.cfl();
  couple::RigCfdParams p;
  if (base.empty() && tank.liquid.density > 0 && tank.fill_fraction > 0 && tank.fill_fraction < 1)
    p = couple::dry_rig_from_seed(wet, tank);
  else
    p.tank = tank;
  p.sample_rate = wet.sample_rate;
  p.settle_time = c.has_settle_time() ? c.settle_time() : 1.0;
  p.coupling_step = c.coupling_step() == 0 ? 0.01 : c.coupling_step();
  p.tolerance = c.tolerance() == 0 ? 1e-4 : c.tolerance();
  p.max_iterations = c.max_iterations() == 0 ? 30 : c.max_iterations();
  switch (c.scheme()) {
    case fsdyn::v1::RigCfdLiquid::SCHEME_UNSPECIFIED:
    case fsdyn::v1::RigCfdLiquid::IMPLICIT: p.scheme = couple::RigCfdParams::Scheme::kImplicit; break;
    case fsdyn::v1::RigCfdLiquid::LAGGED: p.scheme = couple::RigCfdParams::Scheme::kLagged; break;
    default: v.add("cfd_liquid.scheme", "unknown scheme " + std::to_string(c.scheme()) + " (IMPLICIT or LAGGED)");
  }
  p.freeze_liquid = c.freeze_liquid();
  return p;
}

}  // namespace

void validate_cfd(const fsdyn::v1::RigSpec& spec, FieldViolations& v) {
  bool base_ok = false;
  const couple::RigCfdParams p = to_cfd_params(spec, v, &base_ok);
  if (!base_ok || !spec.has_spherical_tank()) return;
  FieldViolations raw;
  couple::validate(p, raw);
  // couple::validate names RigCfdParams fields; map them onto the RigSpec paths that set them.
  for (const auto& f : raw.list()) {
    std::string path = f.field;
    if (path == "tank.cells_per_radius") path = "cfd_liquid.cells_per_radius";
    else if (path == "tank.cfl") path = "cfd_liquid.cfl";
    else if (path == "tank.viscosity") path = "cfd_liquid.viscosity";
    else if (path == "tank.radius") path = "spherical_tank.radius";
    else if (path == "tank.density") path = "spherical_tank.liquid_density";
    else if (path == "tank.fill_fraction") path = "spherical_tank.fill_fraction";
    else if (path == "tank_arm") path = "tanks.hinge_radius";
    else if (path == "upper_mass") path = "upper.mass";
    else if (path.starts_with("i_")) path = "upper.inertia." + path.substr(2);
    else if (path == "settle_time" || path == "coupling_step" || path == "tolerance" || path == "max_iterations")
      path = "cfd_liquid." + path;
    v.add(path, f.description);
  }
}

ResourceEstimate estimate_cfd(const fsdyn::v1::RigSpec& spec) {
  FieldViolations ignored;
  const couple::RigCfdParams p = to_cfd_params(spec, ignored);
  ResourceEstimate e;
  const double n = 2.0 * p.tank.cells_per_radius + 2;
  e.cells = 2 * n * n * n;
  // Two flows (~45 doubles a cell, slosh_solver.h estimate_memory_bytes) and their saved copies.
  e.memory_bytes = 2 * 45.0 * 8 * e.cells + 1e6;
  e.steps = std::ceil((p.end_time + p.settle_time) / p.coupling_step);
  e.samples = (std::floor(p.end_time * p.sample_rate) + 2) * kChannels;
  return e;
}

SolverOutcome run_cfd(const fsdyn::v1::RigSpec& spec, SolverContext& ctx) {
  FieldViolations ignored;
  const couple::RigCfdParams p = to_cfd_params(spec, ignored);
  ctx.set_summary({"dry_mass", p.upper_mass, "", "kg"});
  ctx.set_summary({"dry_cg_height", p.cg_height, "", "m"});
  return couple::run_rig_cfd(p, ctx);
}

#else

void validate_cfd(const fsdyn::v1::RigSpec&, FieldViolations& v) {
  v.add("cfd_liquid", "this build has no CFD coupling (solvers/couple is not in FSDYN_SOLVERS)");
}
ResourceEstimate estimate_cfd(const fsdyn::v1::RigSpec&) { return {}; }
SolverOutcome run_cfd(const fsdyn::v1::RigSpec&, SolverContext&) {
  return SolverOutcome::failed("UNSUPPORTED", "no CFD coupling in this build", 0, 0);
}

#endif

}  // namespace fsdyn::jobs::rig_spec
