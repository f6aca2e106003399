// Initial states of the seed's tank runs (docs/reference/sloshing-cfd.md 1.8 and 6.2): the liquid fraction of a
// plane free surface in a curved tank, and the initial relative velocity of each spin-up family.
//   capped, ramp, table: relative velocity v = 0 (capped: solid-body rotation at Omega_f under the lid,
//                        which is relative rest; ramp/table: at rest with Omega(0) = 0);
//   impulsive:           v = -Omega_f e_z x (x - x_axis) inside (the liquid at rest while the wall jumps),
//                        v = 0 on the wall (the solver's no-slip condition supplies it).
// The liquid fraction is that of the open volume of each cell (REQUESTS.md item 2): liquid volume in the
// cell / (cell_open dx dy dz), in [0, 1], 0 in closed cells.
//
// Method: the liquid region {inside the tank} n {n . x <= s} is convex. Cells are classified exactly (the
// tank's signed distance, the plane's distance, and all corners inside); cut cells are split recursively
// as in cut_cell_builder.h; a leaf cut by the wall only or by the plane only is integrated exactly against
// that plane (plane_volume), a leaf cut by both takes the product of the two fractions (error only along
// the contact line, O(leaf^3) per leaf).
//
// Invariants: see above. Thread safety: pure functions.
#pragma once

#include <vector>

#include "solvers/slosh/geometry/cut_cells.h"
#include "solvers/slosh/geometry/tank_shape.h"
#include "solvers/slosh/tank/spin_up.h"

namespace fsdyn::slosh {

// Liquid fraction per cell for liquid where normal . x <= offset (normal a unit vector, m).
std::vector<double> half_space_liquid_fraction(const TankShape& shape, const CutCellGeometry& geometry,
                                               const Point3& normal, double offset, int max_depth = 3);

// Flat horizontal surface (z up) enclosing the fill fraction f of the tank.
std::vector<double> flat_fill_liquid_fraction(const TankShape& shape, const CutCellGeometry& geometry,
                                              double fill_fraction, int max_depth = 3);

// Liquid volume (m^3) of a liquid-fraction field: sum of c * cell_open * dx dy dz.
double liquid_volume(const CutCellGeometry& geometry, const std::vector<double>& liquid_fraction);

// The initial relative velocity (m/s, container frame) at x for the spin-up family of `spec` (spec 1.8).
Point3 initial_relative_velocity(const SpinUpSpec& spec, const Point3& x);

}  // namespace fsdyn::slosh
