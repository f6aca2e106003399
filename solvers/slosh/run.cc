// SloshSolver::run: the time loop against a SolverContext (solvers/common/solver_context.h): channels,
// samples at sample_interval (time steps are shortened to land on sample times), VTK fields at
// field_interval, progress, stop, and the FAILED outcomes of issue 5 item 4 (divergence, time-step
// underflow), which record the last computed state and keep its fields.
#include <algorithm>
#include <optional>
#include <cmath>
#include <cstdio>


#include "solvers/common/run_driver.h"
#include "solvers/slosh/slosh_channels.h"
#include "solvers/slosh/slosh_solver.h"
#include "solvers/slosh/vtk_writer.h"

namespace fsdyn::slosh {

void SloshSolver::write_fields(SolverContext& ctx, int index,
                               std::vector<std::pair<double, std::string>>& written) const {
  const std::string dir = ctx.artifact_dir();
  if (dir.empty()) return;
  char name[256];
  std::snprintf(name, sizeof name, "%s_%05d.vti", params_.field_prefix.c_str(), index);
  const std::vector<double> p = pressure();
  std::vector<double> v[3];
  CellFieldSet set;
  set.volume_fraction = &c_;
  set.pressure = &p;
  for (int d = 0; d < grid_.dim(); ++d) {
    v[d] = cell_velocity(d);
    set.velocity[d] = &v[d];
  }
  if (!write_vti(dir + "/" + name, grid_, set)) {
    ctx.log(std::string("slosh: cannot write ") + name);
    return;
  }
  written.emplace_back(t_, name);
  write_pvd(dir + "/" + params_.field_prefix + ".pvd", written);
}

SolverOutcome SloshSolver::run(SolverContext& ctx) {
  RunDriver driver(ctx, params_.end_time, params_.sample_interval);  // from the start: wall_time includes the setup
  apply_thread_policy();
  ctx.declare_channels(slosh_channels(params_));
  double max_volume_error = 0;
  auto record = [&]() {
    const Diagnostics d = diagnostics();
    max_volume_error = std::max(max_volume_error, std::abs(d.volume_error));
    std::vector<double> row = {info_.dt, d.liquid_volume, d.volume_error, d.mass_centre[0], d.mass_centre[1],
                               d.mass_centre[2]};
    for (double v : d.inertia) row.push_back(v);
    for (const Vec3* v : {&d.pressure_force, &d.viscous_force, &d.pressure_moment, &d.viscous_moment})
      row.insert(row.end(), v->begin(), v->end());
    row.push_back(d.kinetic_energy);
    row.push_back(d.max_speed);
    row.push_back(info_.pressure_iterations);
    for (const auto& p : params_.probes) row.push_back(surface_height(p.x, p.y));
    ctx.record(t_, row);
  };
  std::vector<std::pair<double, std::string>> fields;
  int field_index = 0;
  const bool want_fields = params_.field_interval > 0 && !ctx.artifact_dir().empty();
  record();
  if (want_fields) write_fields(ctx, field_index++, fields);
  // Steady once max |du/dt| L / U^2 falls below steady_tolerance (SloshParams::steady_tolerance).
  auto steady_since = [&](const std::array<std::vector<double>, 3>& u_before, double dt) {
    double change = 0;
    for (int d = 0; d < grid_.dim(); ++d)
      for (std::size_t f = 0; f < u_[d].size(); ++f) change = std::max(change, std::abs(u_[d][f] - u_before[d][f]));
    double lmax = 0;
    for (int d = 0; d < grid_.dim(); ++d) lmax = std::max(lmax, grid_.n(d) * grid_.h(d));
    const double us = velocity_scale();
    return change / dt * lmax / (us * us) < params_.steady_tolerance;
  };
  double next_field = params_.field_interval;
  const double field_tolerance = RunDriver::kLandingTolerance * std::max(1.0, params_.end_time);
  SolverOutcome outcome = SolverOutcome::completed(0, 0);
  int64_t total_pressure_iterations = 0;
  while (true) {
    const std::optional<double> next = driver.next_step(t_, step_);
    if (!next) { outcome = driver.outcome(); break; }
    if (step_ >= params_.max_steps) {
      outcome = SolverOutcome::failed("STEP_LIMIT", "max_steps reached before end_time", step_, t_);
      break;
    }
    double limit = *next;
    if (want_fields) limit = std::max(std::min(limit, next_field - t_), RunDriver::kMinLandingStep);
    std::array<std::vector<double>, 3> u_before;
    if (params_.steady_tolerance > 0) u_before = u_;
    if (!step(limit)) {
      record();
      if (want_fields) write_fields(ctx, field_index++, fields);
      if (failure_reason_ == "SOLVER_DIVERGED")
        outcome = SolverOutcome::diverged(failure_message_ + " at step " + std::to_string(step_) + ", t = " +
                                              std::to_string(t_) + " s",
                                          step_, t_);
      else
        outcome = SolverOutcome::failed(failure_reason_, failure_message_, step_, t_);
      break;
    }
    total_pressure_iterations += info_.pressure_iterations;
    if (driver.sample_due(t_)) record();
    if (want_fields && (t_ >= next_field - field_tolerance || driver.at_end(t_))) {
      write_fields(ctx, field_index++, fields);
      while (next_field <= t_ + field_tolerance) next_field += params_.field_interval;
    }
    driver.progress(t_, step_);
    if (params_.steady_tolerance > 0 && steady_since(u_before, info_.dt)) {
      record();
      ctx.set_summary({"steady", t_, "", "s"});
      outcome = SolverOutcome::completed(step_, t_);
      break;
    }
  }
  const double wall = driver.wall_seconds();
  ctx.set_summary({"steps", double(step_), "", "1"});
  ctx.set_summary({"end_time", t_, "", "s"});
  ctx.set_summary({"cells", double(grid_.cell_count()), "", "1"});
  ctx.set_summary({"us_per_cell_step", step_ > 0 ? wall * 1e6 / (double(step_) * grid_.cell_count()) : 0.0, "", "us"});
  ctx.set_summary({"max_volume_error", max_volume_error, "", "1"});
  ctx.set_summary({"mean_pressure_iterations", step_ > 0 ? double(total_pressure_iterations) / step_ : 0.0, "", "1"});
  if (!fields.empty()) ctx.set_summary({"fields", 0, params_.field_prefix + ".pvd", ""});
  return driver.finish(outcome);
}

}  // namespace fsdyn::slosh
