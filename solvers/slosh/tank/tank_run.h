// A sloshing run in a curved tank with the seed's motion and sensors (issue 6): builds the flow solver's
// parameters (slosh_params.h) from the tank, the spin-up and the fluids, sets the initial state of the
// spin-up family (initial_state.h), and runs SloshSolver step by step into a SolverContext, recording at
// every sample the wall heights of the sensors (wall_sensor.h, channels "h_wall.<name>" and
// "h_inside.<name>", h / R), the spin rate, the liquid volume error, mass centre, relative kinetic energy,
// dissipation rate, wall force and moment, and the deviation from the steady paraboloid at the final spin
// rate (sphere tanks only). Spec: docs/reference/sloshing-cfd.md 5, 7.2, 7.4, 8.2 item 7.
//
// Outcome: completed at end_time; stopped when ctx.stop_requested() (checked every step); diverged with
// the step and time when the solver's state became non-finite, after recording the last state.
// Thread safety: one run per call; the solver uses OpenMP threads inside a step.
#pragma once

#include <string>
#include <vector>

#include "solvers/common/physical_constants.h"
#include "solvers/common/solver_context.h"
#include "solvers/slosh/geometry/tank_shape.h"
#include "solvers/slosh/slosh_params.h"
#include "solvers/slosh/tank/spin_up.h"

namespace fsdyn::slosh {

struct TankSensor {
  std::string name;        // [a-z0-9_]+
  double azimuth_rad = 0;  // 0 inboard, pi outboard, pi/2 trailing
};

struct TankRunSpec {
  TankShape shape = TankShape::sphere(0.0741);
  double fill_fraction = 0.5;                 // [-] (0, 1)
  // [m] initial surface perturbation a cos(pi (x - x0) / Lx) across the grid box (x0, Lx: its x extent),
  // antisymmetric about the tank centre: excites the first sloshing mode (test A11); 0: flat.
  double initial_wave_amplitude = 0;
  SpinUpSpec spin_up;
  Fluid liquid{1260, 1260 * 1.18e-3};         // glycerin (spec 9 item 25): rho 1260, nu 1.18e-3 m^2/s
  Fluid gas{kAirDensity, kAirViscosity};     // air
  int cells_per_radius = 16;                  // [-] grid: cubic cells, R / cells_per_radius
  // [-] cut cells with a smaller open fraction are closed: tiny cells destabilise the flow solver
  // (solvers/slosh/REQUESTS.md item 6); 0.01 changes the sphere's volume by < 3e-4 at 8 cells per radius.
  double small_cell_fraction = 0.01;
  double end_time = 1;                        // [s]
  double sample_interval = 0.01;              // [s]
  double cfl = 0.4;
  // [-] OpenMP threads inside a step: > 0 at most that many, 0 automatic (SloshParams::threads,
  // thread_policy.h: by grid size, capped by the idle cores of a loaded machine).
  int threads = 0;
  std::vector<TankSensor> sensors;
};

// The flow solver's parameters for this run, with its initial state (exact flat fill in the cut cells,
// the impulsive spin-up's relative velocity).
SloshParams make_tank_params(const TankRunSpec& spec);

// The same without the cut-cell geometry and the initial state (cheap): grid, fluids, fill, motion, numerics.
// Enough for an estimate (jobs/slosh_job.cc) and the base of make_tank_params.
SloshParams tank_grid_params(const TankRunSpec& spec);

// The channels run_tank records, in the order of its rows (the one list; the job's estimate counts it).
std::vector<ChannelInfo> tank_channels(const TankRunSpec& spec);

SolverOutcome run_tank(const TankRunSpec& spec, SolverContext& ctx);

}  // namespace fsdyn::slosh
