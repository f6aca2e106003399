#include "solvers/slosh/tank/tank_run.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "solvers/common/run_driver.h"

#include "solvers/slosh/geometry/cut_cell_builder.h"
#include "solvers/slosh/slosh_solver.h"
#include "solvers/slosh/tank/initial_state.h"
#include "solvers/slosh/tank/wall_sensor.h"

namespace fsdyn::slosh {

SloshParams tank_grid_params(const TankRunSpec& s) {
  SloshParams p;
  p.box = bounding_grid(s.shape, s.cells_per_radius, 1);
  p.liquid = s.liquid;
  p.gas = s.gas;
  p.fill.kind = Fill::Kind::kLevel;
  p.fill.level = s.shape.fill_height(s.fill_fraction);
  p.fill.wave_amplitude = s.initial_wave_amplitude;
  p.fill.wave_mode = 1;
  p.motion = spin_up_motion(s.spin_up, s.end_time);
  p.end_time = s.end_time;
  p.cfl = s.cfl;
  p.threads = std::max(s.threads, 0);  // 0: automatic (thread_policy.h)
  p.sample_interval = s.sample_interval;
  return p;
}

SloshParams make_tank_params(const TankRunSpec& s) {
  SloshParams p = tank_grid_params(s);
  p.geometry = build_cut_cells(s.shape, p.box, {.max_depth = 3, .min_fraction = s.small_cell_fraction});
  // The exact liquid fraction of the open volume for a flat surface (initial_state.h); the solver's own
  // level fill counts the full cell, which differs in cut cells.
  if (s.initial_wave_amplitude == 0)
    p.initial_volume_fraction = flat_fill_liquid_fraction(s.shape, *p.geometry, s.fill_fraction);
  // Impulsive spin-up: the liquid at rest in the inertial frame, v = -Omega x r (spec 1.8).
  if (s.spin_up.kind == SpinUpSpec::Kind::kImpulsive) {
    const SpinUpSpec spin = s.spin_up;
    p.initial_velocity = [spin](const Vec3& x) { return initial_relative_velocity(spin, x); };
  }
  return p;
}

std::vector<ChannelInfo> tank_channels(const TankRunSpec& s) {
  std::vector<ChannelInfo> ch = {{"spin_rate", "rad/s", "spin rate Omega(t) about the vertical"}};
  for (const auto& x : s.sensors) {
    ch.push_back({"h_wall." + x.name, "1", "free-surface height / R at the wall"});
    ch.push_back({"h_inside." + x.name, "1", "free-surface height / R two cells inside the wall"});
  }
  for (const char* n : {"volume_error", "mass_centre_x", "mass_centre_y", "mass_centre_z", "kinetic_energy",
                        "dissipation_rate", "force_x", "force_y", "force_z", "moment_x", "moment_y", "moment_z",
                        "paraboloid_deviation_max", "paraboloid_deviation_rms"}) {
    const std::string name = n;
    const char* unit = name.starts_with("mass") ? "m" : name.starts_with("kinetic") ? "J" : name.starts_with("dissip") ? "W"
                     : name.starts_with("force") ? "N" : name.starts_with("moment") ? "N m" : "1";
    ch.push_back({name, unit, name.starts_with("parab") ? "|z - z_paraboloid| / R at the final spin rate" : "diagnostic"});
  }
  return ch;
}

SolverOutcome run_tank(const TankRunSpec& s, SolverContext& ctx) {
  RunDriver driver(ctx, s.end_time, s.sample_interval);  // from the start: wall_time includes the setup
  const SloshParams params = make_tank_params(s);
  SloshSolver solver(params);
  const CutCellGeometry& geo = *params.geometry;
  const ContainerMotion motion(params.motion);
  const bool sphere = s.shape.kind() == TankKind::kSphere;
  const double omega_f = final_spin_rate(s.spin_up);
  const SteadyParaboloid steady = SteadyParaboloid::from_rig(omega_f, s.shape.reference_length(), s.spin_up.arm,
                                                             std::max(s.spin_up.gravity, 1e-12), s.fill_fraction);

  ctx.declare_channels(tank_channels(s));

  double max_volume_error = 0;
  std::vector<double> last_inside(s.sensors.size(), 0.0);
  auto record = [&]() {
    const std::vector<double> p = solver.pressure();
    FlowSnapshot snap{.geometry = &geo, .liquid_fraction = solver.volume_fraction(), .pressure = p,
                      .face_velocity = {solver.velocity(0), solver.velocity(1), solver.velocity(2)},
                      .liquid_density = s.liquid.density, .gas_density = s.gas.density,
                      .liquid_viscosity = s.liquid.viscosity, .gas_viscosity = s.gas.viscosity};
    const Diagnostics d = solver.diagnostics();
    max_volume_error = std::max(max_volume_error, std::abs(d.volume_error));
    std::vector<double> row = {motion.at(solver.time()).omega[2]};
    for (std::size_t i = 0; i < s.sensors.size(); ++i) {
      const WallHeight h = wall_height(s.shape, snap, s.sensors[i].azimuth_rad);
      row.push_back(h.at_wall);
      row.push_back(h.inside);
      last_inside[i] = h.inside;
    }
    const WallLoad load = wall_load(s.shape, snap);
    const SurfaceDeviation dev = sphere ? paraboloid_deviation(s.shape, snap, steady) : SurfaceDeviation{};
    row.insert(row.end(), {d.volume_error, d.mass_centre[0], d.mass_centre[1], d.mass_centre[2],
                           relative_kinetic_energy(snap), dissipation_rate(snap), load.force[0], load.force[1],
                           load.force[2], load.moment[0], load.moment[1], load.moment[2], dev.max, dev.rms});
    ctx.record(solver.time(), row);
  };

  // The summary of every ending.
  auto finish = [&](SolverOutcome outcome) {
    ctx.set_summary({"steps", double(solver.steps()), "", "1"});
    ctx.set_summary({"cells", double(params.box.cell_count()), "", "1"});
    // Cells with open volume (the others lie outside the tank), the threads of the last step, and where the
    // CPU time went, per stage of the step (stage_profile.h).
    ctx.set_summary({"open_cells", double(std::count_if(geo.cell_open.begin(), geo.cell_open.end(),
                                                        [](double o) { return o > 0; })), "", "1"});
    ctx.set_summary({"threads", double(solver.threads_in_use()), "", "1"});
    for (int i = 0; i < kStageCount; ++i)
      ctx.set_summary({std::string("stage_cpu.") + stage_key(Stage(i)), solver.profile().cpu_seconds[i], "", "s"});
    ctx.set_summary({"max_volume_error", max_volume_error, "", "1"});
    for (std::size_t i = 0; i < s.sensors.size(); ++i) {
      ctx.set_summary({"final_h_inside." + s.sensors[i].name, last_inside[i], "", "1"});
      if (sphere)
        ctx.set_summary({"steady_h_inside." + s.sensors[i].name,
                         steady.wall_height(s.sensors[i].azimuth_rad, 1 - 2.0 / s.cells_per_radius), "", "1"});
    }
    return outcome;
  };
  record();
  while (const std::optional<double> next = driver.next_step(solver.time(), solver.steps())) {
    if (!solver.step(*next)) {
      record();
      SolverOutcome out;
      if (solver.failure_reason() == "SOLVER_DIVERGED")
        out = SolverOutcome::diverged(solver.failure_message() + " at step " + std::to_string(solver.steps()) +
                                          ", t = " + std::to_string(solver.time()) + " s",
                                      solver.steps(), solver.time());
      else
        out = SolverOutcome::failed(solver.failure_reason(), solver.failure_message(), solver.steps(), solver.time());
      return finish(driver.finish(out));
    }
    if (driver.sample_due(solver.time())) record();
    driver.progress(solver.time(), solver.steps());
  }
  return finish(driver.finish(driver.outcome()));
}

}  // namespace fsdyn::slosh
