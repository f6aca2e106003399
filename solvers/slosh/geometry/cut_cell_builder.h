// Builds the CutCellGeometry (cut_cells.h) of a TankShape on a Cartesian grid: the volume fraction of every
// cell inside the container, the open fraction of every face, and, for every open cell that touches the
// wall (cut cells, and open cells closed on a side by a wall lying on a grid face), the wall normal and area.
// Spec: docs/reference/sloshing-cfd.md section 8.2 item 2 (embedded-boundary cut cells, volume and face
// apertures).
//
// Method: a cell (or face) whose centre lies farther from the wall than its half-diagonal is entirely
// inside or outside (the shape's signed distance is exact); one whose corners are all inside is inside (the
// shapes are convex). A cut cell is split recursively into 2^d
// children `max_depth` times; a cut leaf is integrated exactly against the tangent plane of the wall at the
// leaf centre (plane_volume / line_area, Scardovelli & Zaleski 2000). The error of a leaf is the sagitta of
// the wall over it, so the total volume error falls as (leaf size / radius)^2: second order in the leaf
// size, and the leaf size is the cell size / 2^max_depth.
//
// Wall data by the divergence theorem over the open part of each cut cell (Basilisk embed.h):
//   $\sum_f a_f |f| \hat n_f + \hat n_w A_w = 0$,
// so the wall normal and area are those that make every cell discretely watertight; a test compares them
// with the exact normal and the exact total area.
//
// Invariants: every fraction is in [0, 1]; a face of a closed cell (cell_open == 0) has aperture 0; in 2D
// (nz == 1) the fractions are those of the shape's section in the mid-plane of the layer, the z apertures
// equal cell_open and the wall area is the wall length times dz.
// Thread safety: pure functions.
#pragma once

#include "solvers/slosh/geometry/cut_cells.h"
#include "solvers/slosh/geometry/tank_shape.h"

namespace fsdyn::slosh {

struct CutCellOptions {
  int max_depth = 3;            // [-] recursive halvings of a cut cell; leaves are dx / 2^max_depth, 0..8
  double min_fraction = 1e-9;   // [-] a cell with a smaller open fraction is closed (set to 0), [0, 0.5)
};

// The grid over the shape's bounding box with `cells_per_length` cells per reference length (R for spheres
// and cylinders, Lz/2 for a box) and `pad_cells` closed cells around it. Cubic cells.
// In 2D (two_d = true) the grid has nz = 1 and dz = dx, centred on z = 0.
GridBox bounding_grid(const TankShape& shape, int cells_per_length, int pad_cells = 1, bool two_d = false);

CutCellGeometry build_cut_cells(const TankShape& shape, const GridBox& box, const CutCellOptions& options = {});

// The fraction of the axis-aligned box centred at `centre` with edge lengths `size` that lies inside the
// shape, by the method above (size[d] = 0 on an inactive axis: a face, or a 2D section).
double box_inside_fraction(const TankShape& shape, const Point3& centre, const Point3& size, int depth);

// Sum of cell_open * cell volume (m^3): the discrete container volume.
double open_volume(const CutCellGeometry& g);
// Sum of wall_area (m^2).
double wall_area_total(const CutCellGeometry& g);

}  // namespace fsdyn::slosh
