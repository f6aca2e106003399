// Sensors of the seed's tank runs, read from the flow solver's fields (docs/reference/sloshing-cfd.md 5.4,
// 7.4 and 8.2 item 7): the free-surface height at the wall at a sensor azimuth, as the seed's
// photopotentiometers measured it (h / r above the equatorial plane), and integral diagnostics.
//
// Wall height: the sensor path at azimuth psi is the wall curve in the vertical half-plane through the
// tank axis at azimuth psi (a meridian of a sphere), moved inward by an inset delta. Along it the liquid
// fraction, interpolated trilinearly from cell centres with open-volume weights (closed cells excluded),
// is scanned from the bottom; the first crossing of 1/2 locates the surface, refined as a height function
// along the path (the integral of c over +-4 cells about the crossing). Heights are read at insets
// 1.5 dx and 3 dx and extrapolated linearly to the wall (`at_wall`); `inside` is the reading 2 dx inside,
// which a code with a 90 degree contact angle distorts least (spec section 9 item 14). The analytic
// reference for `inside` is SteadyParaboloid::wall_height(psi, 1 - 2 dx / R).
// Azimuth convention: psi = 0 inboard (-x, towards the spin axis), 180 deg outboard, 90 deg trailing (-y).
//
// The liquid fraction c is that of each cell's open volume (REQUESTS.md item 2).
// Invariants: none. Thread safety: pure functions of the snapshot.
#pragma once

#include <array>
#include <span>

#include "solvers/common/physical_constants.h"
#include "solvers/slosh/geometry/cut_cells.h"
#include "solvers/slosh/geometry/tank_shape.h"
#include "solvers/slosh/tank/steady_paraboloid.h"

namespace fsdyn::slosh {

// Read-only view of the fields at one instant. Optional spans may be empty.
struct FlowSnapshot {
  const CutCellGeometry* geometry = nullptr;
  std::span<const double> liquid_fraction;              // [cells] in [0, 1], of the open volume
  std::span<const double> pressure;                     // [cells] Pa, full pressure (optional)
  std::array<std::span<const double>, 3> face_velocity; // [d-faces] m/s relative, GridBox face order (optional)
  double liquid_density = kWaterDensity, gas_density = kAirDensity;      // kg/m^3
  double liquid_viscosity = 1e-3, gas_viscosity = 1.8e-5;  // Pa s
};

struct WallHeight {
  double at_wall = 0;  // h / L_ref at the wall (extrapolated); NaN if no surface on the path
  double inside = 0;   // h / L_ref on the path 2 cells inside the wall
};

// Requires: snapshot.geometry and liquid_fraction set; psi in rad.
WallHeight wall_height(const TankShape& shape, const FlowSnapshot& snapshot, double psi);

struct LiquidInertia {
  double volume = 0;                  // m^3
  double mass = 0;                    // kg
  Point3 centre{0, 0, 0};             // m, container frame
  std::array<double, 9> inertia{};    // kg m^2 about the container centre, row-major
};
LiquidInertia liquid_inertia(const FlowSnapshot& snapshot);

struct WallLoad {
  Point3 force{0, 0, 0};   // N, force of the fluid on the tank (pressure + wall shear)
  Point3 moment{0, 0, 0};  // N m, about the container centre
};
// Pressure on the cut-cell walls, p n_w A_w at the wall point nearest the cell centre, plus the wall shear
// mu u_t / d of the cell-centre velocity at distance d from the wall (first order). Requires pressure.
WallLoad wall_load(const TankShape& shape, const FlowSnapshot& snapshot);

// Relative kinetic energy (J): sum over active faces of rho_f u^2 / 2 times the face's open control volume.
double relative_kinetic_energy(const FlowSnapshot& snapshot);
// Viscous dissipation rate (W): sum of 2 mu S:S over open cells, S from central differences of the
// cell-centre velocity (face averages).
double dissipation_rate(const FlowSnapshot& snapshot);

struct SurfaceDeviation {
  double max = 0, rms = 0;  // |z_numerical - z_analytic| / R
  int columns = 0;          // vertical columns compared
};
// Deviation of the free surface from the analytic paraboloid (sphere only), by vertical columns: the
// column's mean surface height is -L_open / 2 + L_liquid (the tank is symmetric about z = 0), compared with
// the paraboloid at the column centre, over columns where the analytic surface stays 2 cells from the wall.
SurfaceDeviation paraboloid_deviation(const TankShape& sphere, const FlowSnapshot& snapshot,
                                      const SteadyParaboloid& reference);

}  // namespace fsdyn::slosh
