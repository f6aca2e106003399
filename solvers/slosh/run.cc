// SloshSolver::run: the time loop against a SolverContext (solvers/common/solver_context.h): channels,
// samples at sample_interval (time steps are shortened to land on sample times), VTK fields at
// field_interval, progress, stop, and the FAILED outcomes of issue 5 item 4 (divergence, time-step
// underflow), which record the last computed state and keep its fields.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#ifdef _OPENMP
#include <omp.h>
#endif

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
#ifdef _OPENMP
  if (params_.threads > 0) omp_set_num_threads(params_.threads);
#endif
  const auto wall0 = std::chrono::steady_clock::now();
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
  double next_sample = params_.sample_interval > 0 ? params_.sample_interval : 0;
  double next_field = params_.field_interval;
  const double T = params_.end_time;
  SolverOutcome outcome = SolverOutcome::completed(0, 0);
  bool done = false;
  int64_t total_pressure_iterations = 0;
  while (!done) {
    if (t_ >= T * (1 - 1e-12)) { outcome = SolverOutcome::completed(step_, t_); break; }
    if (ctx.stop_requested()) { outcome = SolverOutcome::stopped(step_, t_); break; }
    if (step_ >= params_.max_steps) {
      outcome = SolverOutcome::failed("STEP_LIMIT", "max_steps reached before end_time", step_, t_);
      break;
    }
    double limit = T - t_;
    if (params_.sample_interval > 0) limit = std::min(limit, next_sample - t_);
    if (want_fields) limit = std::min(limit, next_field - t_);
    limit = std::max(limit, 1e-14);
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
    const bool at_end = t_ >= T * (1 - 1e-12);
    if (params_.sample_interval <= 0 || t_ >= next_sample - 1e-12 * std::max(1.0, T) || at_end) {
      record();
      while (params_.sample_interval > 0 && next_sample <= t_ + 1e-12 * std::max(1.0, T)) next_sample += params_.sample_interval;
    }
    if (want_fields && (t_ >= next_field - 1e-12 * std::max(1.0, T) || at_end)) {
      write_fields(ctx, field_index++, fields);
      while (next_field <= t_ + 1e-12 * std::max(1.0, T)) next_field += params_.field_interval;
    }
    ctx.report_progress(t_, std::min(1.0, t_ / T), step_);
    if (params_.steady_tolerance > 0) {
      double change = 0;
      for (int d = 0; d < grid_.dim(); ++d)
        for (std::size_t f = 0; f < u_[d].size(); ++f) change = std::max(change, std::abs(u_[d][f] - u_before[d][f]));
      double lmax = 0;
      for (int d = 0; d < grid_.dim(); ++d) lmax = std::max(lmax, grid_.n(d) * grid_.h(d));
      const double us = velocity_scale();
      if (change / info_.dt * lmax / (us * us) < params_.steady_tolerance) {
        record();
        ctx.set_summary({"steady", t_, "", "s"});
        outcome = SolverOutcome::completed(step_, t_);
        done = true;
      }
    }
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  ctx.set_summary({"steps", double(step_), "", "1"});
  ctx.set_summary({"end_time", t_, "", "s"});
  ctx.set_summary({"wall_time", wall, "", "s"});
  ctx.set_summary({"cells", double(grid_.cell_count()), "", "1"});
  ctx.set_summary({"us_per_cell_step", step_ > 0 ? wall * 1e6 / (double(step_) * grid_.cell_count()) : 0.0, "", "us"});
  ctx.set_summary({"max_volume_error", max_volume_error, "", "1"});
  ctx.set_summary({"mean_pressure_iterations", step_ > 0 ? double(total_pressure_iterations) / step_ : 0.0, "", "1"});
  if (!fields.empty()) ctx.set_summary({"fields", 0, params_.field_prefix + ".pvd", ""});
  return outcome;
}

}  // namespace fsdyn::slosh
