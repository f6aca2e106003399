// SloshParams is everything a sloshing run needs (issue 5; docs/reference/sloshing-cfd.md 1, 7, 8.2): the grid
// over the container's bounding box and, optionally, its cut-cell geometry; the two fluids; the initial
// liquid; the walls; the container motion; numerics; outputs. validate() names every violation by the
// proto field path of fsdyn.v1.SloshSpec (proto/fsdyn/v1/slosh.proto), relative to that message.
//
// Conventions: SI units; container frame; the vertical (for fill levels and probes) is y in 2D (nz = 1)
// and z in 3D. The default gravity (0, -g_n, 0) suits 2D; 3D runs set (0, 0, -g_n) (g_n: kStandardGravity).
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "solvers/common/field_violations.h"
#include "solvers/common/physical_constants.h"
#include "solvers/slosh/container_motion.h"
#include "solvers/slosh/geometry/cut_cells.h"

namespace fsdyn::slosh {

struct Fluid {
  double density = 1000;   // kg/m^3
  double viscosity = 1e-3; // dynamic, Pa s
};

// An axis-aligned block of liquid (the broken-dam column).
struct LiquidBlock {
  Vec3 lo{0, 0, 0}, hi{0, 0, 0};
};

struct Fill {
  enum class Kind { kLevel, kBlocks, kFull };
  Kind kind = Kind::kLevel;
  // kLevel: free surface at vertical coordinate `level` plus a standing-wave perturbation
  // wave_amplitude cos(wave_mode pi (x - x0) / Lx) (spec 7.2 A8).
  double level = 0;
  double wave_amplitude = 0;
  int wave_mode = 1;
  std::vector<LiquidBlock> blocks;  // kBlocks: union of blocks
};

// One side of the box: no-slip (with a tangential wall velocity, for the lid-driven cavity) or free-slip.
struct Wall {
  bool no_slip = true;
  Vec3 velocity{0, 0, 0};
};

struct Probe {
  std::string name;
  double x = 0, y = 0;  // horizontal position (y used in 3D only), m
};

struct SloshParams {
  GridBox box;                                 // cells, spacing, origin
  std::optional<CutCellGeometry> geometry;     // curved tanks (issue 6); a box fills the grid when empty
  Fluid liquid{kWaterDensity, kWaterViscosity};
  Fluid gas{kAirDensity, kAirViscosity};
  // Surface tension coefficient, N/m (0: none). Height-function curvature, balanced-force CSF and the
  // capillary time-step limit (surface_tension.h); the limit must stay above min_dt on this grid.
  double surface_tension = 0;
  // Verification only (not in the proto): the interface curvature (1/m) at interface-cell centres instead
  // of the height functions, e.g. the exact 1/R of a static drop (tests/slosh/surface_tension_test.cc).
  std::function<double(const Vec3&)> prescribed_curvature;
  Fill fill;
  // Walls in the order x-, x+, y-, y+, z-, z+.
  std::array<Wall, 6> walls{};
  MotionSpec motion;
  // Optional initial state (curved tanks, spin-ups; spec 1.8): the liquid fraction of each cell's open
  // volume (overrides `fill` when non-empty, size = cell count) and the initial relative velocity v0(x)
  // sampled at face centres (zero when empty).
  std::vector<double> initial_volume_fraction;
  std::function<Vec3(const Vec3&)> initial_velocity;

  // Numerics (spec 8.2 item 4).
  double end_time = 1;          // s
  double cfl = 0.4;             // advective Courant number (VOF split advection needs <= 0.5)
  double max_dt = 0.01;         // s
  double min_dt = 1e-9;         // s; below it the run fails with TIME_STEP_UNDERFLOW
  double pressure_tolerance = 1e-10;  // max |div u| h / U_ref after the projection
  int max_pressure_iterations = 200;
  int64_t max_steps = 2000000;
  // OpenMP threads in a step: > 0 at most that many, 0 automatic (1 below 100000 cells, else every core);
  // either is capped by the idle cores of the machine (thread_policy.h; docs/slosh.md, Threads).
  int threads = 0;
  // false: no cap by the machine's load (benchmarks that measure the scaling itself). Not in the proto.
  bool cap_threads_by_load = true;
  double steady_tolerance = 0;  // > 0: stop when max |du/dt| / (U_ref / T_ref) falls below it

  // Outputs.
  double sample_interval = 0;   // s; 0: every step
  std::vector<Probe> probes;
  double field_interval = 0;    // s; 0: no field files
  std::string field_prefix = "slosh";

  // Appends every violation, with paths relative to SloshSpec.
  void validate(FieldViolations& out) const;

  // Limits checked by validate() (and by the job adapter's estimate).
  static constexpr int64_t kMaxCells = 20'000'000;
  // m: the largest container edge (box length, height, width; tank radius and length). The solver is for
  // laboratory and vehicle tanks; at 1e308 m the hydrostatic pressure and the first velocity overflow
  // (docs/slosh.md "Ranges").
  static constexpr double kMaxContainerSize = 100;
};

}  // namespace fsdyn::slosh
