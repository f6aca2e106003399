// The `slosh` job kind (jobs/kinds.h): SloshSpec (proto/fsdyn/v1/slosh.proto) -> the sloshing solver
// (solvers/slosh). Box containers go to SloshSolver directly (jobs/slosh/slosh_convert.h); sphere and
// cylinder tanks to the curved-tank runner of issue 6 (solvers/slosh/tank/tank_run.h) through the tank
// part's converters (jobs/slosh/tank_convert.h). Every violation is reported with its path, prefixed
// "slosh.". Stateless; safe to call from several worker threads.
#include <algorithm>
#include <cmath>

#include "jobs/kinds.h"
#include "jobs/slosh/slosh_convert.h"
#include "jobs/slosh/tank_convert.h"
#include "solvers/slosh/slosh_solver.h"
#include "solvers/slosh/tank/tank_run.h"

namespace fsdyn::jobs {
namespace {

using fsdyn::v1::SloshSpec;

// --- curved tanks (conversion owned by the tank part, issue 6) ---
double tank_radius(const SloshSpec& s) { return s.has_sphere() ? s.sphere().radius() : s.cylinder().radius(); }

fsdyn::slosh::TankRunSpec tank_spec(const SloshSpec& s) {
  fsdyn::slosh::TankRunSpec t;
  t.shape = s.has_sphere() ? slosh_tank::to_shape(s.sphere()) : slosh_tank::to_shape(s.cylinder());
  t.fill_fraction = s.has_sphere() ? s.sphere().fill_fraction() : s.cylinder().fill_fraction();
  const auto& g = s.motion().gravity();
  const double gmag = s.motion().has_gravity() ? std::sqrt(g.x() * g.x() + g.y() * g.y() + g.z() * g.z()) : 9.81;
  t.spin_up = slosh_tank::to_spin_up(s.motion().spin_up(), gmag);
  if (s.has_liquid()) t.liquid = {s.liquid().density(), s.liquid().viscosity()};
  if (s.has_gas()) t.gas = {s.gas().density(), s.gas().viscosity()};
  if (s.grid().nx() > 0) t.cells_per_radius = s.grid().nx();
  t.end_time = s.end_time();
  if (s.output().sample_interval() > 0) t.sample_interval = s.output().sample_interval();
  if (s.numerics().cfl() > 0) t.cfl = s.numerics().cfl();
  t.threads = s.numerics().threads();
  for (const auto& w : slosh_tank::to_wall_sensors(s.wall_sensors())) t.sensors.push_back({w.name, w.azimuth_rad});
  return t;
}

void validate_tank(const SloshSpec& s, FieldViolations& v) {
  if (s.has_sphere()) {
    FieldViolations sv = v.scoped("sphere");
    slosh_tank::validate_sphere(s.sphere(), sv);
  } else {
    FieldViolations cv = v.scoped("cylinder");
    slosh_tank::validate_cylinder(s.cylinder(), cv);
  }
  FieldViolations mv = v.scoped("motion.spin_up");
  slosh_tank::validate_spin_up(s.motion().spin_up(), tank_radius(s), mv);
  FieldViolations wv = v.scoped("wall_sensors");
  slosh_tank::validate_wall_sensors(s.wall_sensors(), wv);
  v.require_positive("end_time", s.end_time());
  if (s.grid().nx() < 0 || s.grid().nx() > 256)
    v.add("grid.nx", "cells per tank radius must be in [0, 256] (0: default 16), got " + std::to_string(s.grid().nx()));
  // Surface tension is implemented for box containers; the curved-tank runs (slosh_tank) do not pass it on.
  if (s.surface_tension() != 0)
    v.add("surface_tension", "surface tension is supported in box containers only (not sphere/cylinder); must be 0");
}

// --- box containers (this part) ---
void validate_box(const SloshSpec& s, FieldViolations& v) {
  if (s.motion().has_spin_up()) v.add("motion.spin_up", "spin-up motions need a sphere or cylinder container");
  if (s.wall_sensors_size() > 0) v.add("wall_sensors", "wall sensors need a sphere or cylinder container");
  if (s.fill().full() && (s.fill().blocks_size() > 0 || s.fill().depth() != 0))
    v.add("fill.full", "a full container takes no depth or blocks");
  fsdyn::slosh::to_params(s).validate(v);
}

void validate(const fsdyn::v1::RunSpec& spec, FieldViolations& out) {
  FieldViolations v = out.scoped("slosh");
  const SloshSpec& s = spec.slosh();
  switch (s.container_case()) {
    case SloshSpec::kBox: validate_box(s, v); break;
    case SloshSpec::kSphere:
    case SloshSpec::kCylinder: validate_tank(s, v); break;
    case SloshSpec::CONTAINER_NOT_SET: v.add("container", "one of box, sphere, cylinder is required"); break;
  }
}

ResourceEstimate estimate(const fsdyn::v1::RunSpec& spec) {
  const SloshSpec& s = spec.slosh();
  ResourceEstimate e;
  fsdyn::slosh::SloshParams p;
  if (s.has_box()) {
    p = fsdyn::slosh::to_params(s);
  } else {
    p = fsdyn::slosh::make_tank_params(tank_spec(s));
  }
  e.cells = double(p.box.nx) * p.box.ny * p.box.nz;
  e.memory_bytes = fsdyn::slosh::SloshSolver::estimate_memory_bytes(p);
  // Steps: the body-force limit sqrt(2 cfl h / g) or max_dt, whichever is smaller (the CFL limit of the
  // flow itself is not known before the run; max_steps bounds it).
  double h = std::min(p.box.dx, p.box.dy);
  if (p.box.nz > 1) h = std::min(h, p.box.dz);
  const auto& g = p.motion.gravity;
  const double gm = std::sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
  double dt = p.max_dt;
  if (gm > 0) dt = std::min(dt, std::sqrt(2 * p.cfl * h / gm));
  e.steps = std::min(double(p.max_steps), std::ceil(p.end_time / dt));
  const double rows = p.sample_interval > 0 ? p.end_time / p.sample_interval + 2 : e.steps + 1;
  e.samples = rows * (27 + p.probes.size());
  return e;
}

SolverOutcome run(const fsdyn::v1::RunSpec& spec, SolverContext& ctx) {
  const SloshSpec& s = spec.slosh();
  if (!s.has_box()) return fsdyn::slosh::run_tank(tank_spec(s), ctx);
  fsdyn::slosh::SloshSolver solver(fsdyn::slosh::to_params(s));
  return solver.run(ctx);
}

}  // namespace

JobKind slosh_job_kind() {
  return JobKind{"slosh", fsdyn::v1::RunSpec::kSlosh, validate, estimate, run};
}

}  // namespace fsdyn::jobs
