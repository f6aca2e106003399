// The `slosh` job kind (jobs/kinds.h): SloshSpec (proto/fsdyn/v1/slosh.proto) -> the sloshing solver
// (solvers/slosh). Box containers go to SloshSolver directly (jobs/slosh/slosh_convert.h); sphere and
// cylinder tanks to the curved-tank runner of issue 6 (solvers/slosh/tank/tank_run.h) through the tank
// part's converters (jobs/slosh/tank_convert.h). Every violation is reported with its path, prefixed
// "slosh.". Stateless; safe to call from several worker threads.
#include <algorithm>
#include <cmath>

#include "jobs/kinds.h"
#include "jobs/prepare.h"
#include "jobs/slosh/slosh_convert.h"
#include "jobs/slosh/tank_convert.h"
#include "solvers/common/physical_constants.h"
#include "solvers/common/unset.h"
#include "solvers/slosh/slosh_channels.h"
#include "solvers/slosh/slosh_solver.h"
#include "solvers/slosh/tank/tank_run.h"

namespace fsdyn::jobs {
namespace {

using fsdyn::v1::SloshSpec;

// --- curved tanks (conversion owned by the tank part, issue 6) ---
double tank_radius(const SloshSpec& s) { return s.has_sphere() ? s.sphere().radius() : s.cylinder().radius(); }

// |g| of a tank run, m/s^2: the spec's gravity vector's length, or standard gravity. The one value both the
// validation and the run of the spin-up use.
double tank_gravity(const SloshSpec& s) {
  if (!s.motion().has_gravity()) return kStandardGravity;
  const auto& g = s.motion().gravity();
  return std::sqrt(g.x() * g.x() + g.y() * g.y() + g.z() * g.z());
}

fsdyn::slosh::TankRunSpec tank_spec(const SloshSpec& s) {
  fsdyn::slosh::TankRunSpec t;
  t.shape = s.has_sphere() ? slosh_tank::to_shape(s.sphere()) : slosh_tank::to_shape(s.cylinder());
  t.fill_fraction = s.has_sphere() ? s.sphere().fill_fraction() : s.cylinder().fill_fraction();
  t.spin_up = slosh_tank::to_spin_up(s.motion().spin_up(), tank_gravity(s));
  if (s.has_liquid()) t.liquid = {s.liquid().density(), s.liquid().viscosity()};
  if (s.has_gas()) t.gas = {s.gas().density(), s.gas().viscosity()};
  t.cells_per_radius = unset_or(s.grid().nx(), t.cells_per_radius);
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
  slosh_tank::validate_spin_up(s.motion().spin_up(), tank_radius(s), tank_gravity(s), mv);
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
void validate_box(const SloshSpec& s, const fsdyn::slosh::SloshParams& p, FieldViolations& v) {
  if (s.motion().has_spin_up()) v.add("motion.spin_up", "spin-up motions need a sphere or cylinder container");
  if (s.wall_sensors_size() > 0) v.add("wall_sensors", "wall sensors need a sphere or cylinder container");
  if (s.fill().full() && (s.fill().blocks_size() > 0 || s.fill().depth() != 0))
    v.add("fill.full", "a full container takes no depth or blocks");
  p.validate(v);
}

// Cells, memory, steps and samples of the flow solver on `p` recording `channels` channels. Steps: at least
// end_time over the largest step the body force allows, sqrt(2 cfl h / g), or max_dt (the CFL limit of the
// flow itself is not known before the run); the run stops at max_steps, so a run that needs more is over
// that bound (*over_bound, naming `max_steps_subject`), and no run takes more.
ResourceEstimate estimate_flow(const fsdyn::slosh::SloshParams& p, double channels, const std::string& max_steps_subject,
                               Status* over_bound) {
  ResourceEstimate e;
  e.cells = double(p.box.nx) * p.box.ny * p.box.nz;
  e.memory_bytes = fsdyn::slosh::SloshSolver::estimate_memory_bytes(p);
  double h = std::min(p.box.dx, p.box.dy);
  if (p.box.nz > 1) h = std::min(h, p.box.dz);
  const auto& g = p.motion.gravity;
  const double gm = std::sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
  double dt = p.max_dt;
  if (gm > 0) dt = std::min(dt, std::sqrt(2 * p.cfl * h / gm));
  const double fewest_steps = std::ceil(p.end_time / dt);
  if (!(fewest_steps <= double(p.max_steps)))
    *over_bound = too_large(max_steps_subject, "end_time " + FieldViolations::format(p.end_time) + " s needs at least " +
                                                   FieldViolations::format(fewest_steps) + " steps of at most " +
                                                   FieldViolations::format(dt) + " s, over " + max_steps_subject +
                                                   " = " + std::to_string(p.max_steps));
  e.steps = double(p.max_steps);
  const double rows = p.sample_interval > 0 ? std::min(p.end_time / p.sample_interval + 2, e.steps + 1) : e.steps + 1;
  e.samples = rows * channels;
  return e;
}

StatusOr<PreparedRun> convert_box(const SloshSpec& s) {
  fsdyn::slosh::SloshParams p = fsdyn::slosh::to_params(s);
  FieldViolations v;
  FieldViolations scoped = v.scoped("slosh");
  validate_box(s, p, scoped);
  if (!v.empty()) return invalid_spec(v);
  Status over_bound;
  const ResourceEstimate e =
      estimate_flow(p, double(fsdyn::slosh::slosh_channels(p).size()), "slosh.numerics.max_steps", &over_bound);
  return prepared(
      e, std::move(p),
      [](const fsdyn::slosh::SloshParams& in, SolverContext& ctx) {
        fsdyn::slosh::SloshSolver solver(in);
        return solver.run(ctx);
      },
      std::move(over_bound));
}

StatusOr<PreparedRun> convert_tank(const SloshSpec& s) {
  FieldViolations v;
  FieldViolations scoped = v.scoped("slosh");
  validate_tank(s, scoped);
  if (!v.empty()) return invalid_spec(v);
  fsdyn::slosh::TankRunSpec t = tank_spec(s);
  Status over_bound;
  const ResourceEstimate e = estimate_flow(fsdyn::slosh::tank_grid_params(t),
                                           double(fsdyn::slosh::tank_channels(t).size()), "max_steps", &over_bound);
  return prepared(e, std::move(t), fsdyn::slosh::run_tank, std::move(over_bound));
}

StatusOr<PreparedRun> convert(const fsdyn::v1::RunSpec& spec) {
  const SloshSpec& s = spec.slosh();
  switch (s.container_case()) {
    case SloshSpec::kBox: return convert_box(s);
    case SloshSpec::kSphere:
    case SloshSpec::kCylinder: return convert_tank(s);
    case SloshSpec::CONTAINER_NOT_SET: break;
  }
  FieldViolations v;
  v.add("slosh.container", "one of box, sphere, cylinder is required");
  return invalid_spec(v);
}

}  // namespace

JobKind slosh_job_kind() { return JobKind{"slosh", fsdyn::v1::RunSpec::kSlosh, convert}; }

}  // namespace fsdyn::jobs
