#include "solvers/slosh/geometry/cut_cell_builder.h"

#include <algorithm>
#include <cassert>
#include <cmath>

#include "solvers/slosh/geometry/plane_cut.h"

namespace fsdyn::slosh {

// Fraction of the axis-aligned box centred at c with edge lengths h (h[d] = 0 on inactive axes: a face or
// a 2D section) that lies inside the shape. Recursive halving on the active axes, tangent-plane leaves.
double box_inside_fraction(const TankShape& shape, const Point3& c, const Point3& h, int depth) {
  const double phi = shape.signed_distance(c);
  const double half_diag = 0.5 * std::sqrt(h[0] * h[0] + h[1] * h[1] + h[2] * h[2]);
  if (phi >= half_diag) return 0.0;
  if (phi <= -half_diag) return 1.0;
  // Every shape is convex: a box whose corners are all inside (or on the wall) is inside. This also catches
  // boxes on the medial axis of a box tank, where the tangent plane would be wrong.
  bool all_inside = true;
  for (int corner = 0; corner < 8 && all_inside; ++corner) {
    const Point3 p{c[0] + ((corner & 1) ? 0.5 : -0.5) * h[0], c[1] + ((corner & 2) ? 0.5 : -0.5) * h[1],
                 c[2] + ((corner & 4) ? 0.5 : -0.5) * h[2]};
    all_inside = shape.signed_distance(p) <= 0;
  }
  if (all_inside) return 1.0;
  if (depth == 0) {
    // Tangent plane phi(c) + grad phi . (x - c) <= 0 in the centred unit box: n_d = g_d h_d, alpha = -phi.
    const Point3 g = shape.outward_normal(c);
    return plane_volume(g[0] * h[0], g[1] * h[1], g[2] * h[2], -phi);
  }
  const Point3 hh{0.5 * h[0], 0.5 * h[1], 0.5 * h[2]};
  double sum = 0;
  int count = 0;
  for (int a = 0; a < (h[0] > 0 ? 2 : 1); ++a)
    for (int b = 0; b < (h[1] > 0 ? 2 : 1); ++b)
      for (int e = 0; e < (h[2] > 0 ? 2 : 1); ++e) {
        const Point3 cc{c[0] + (a - 0.5) * hh[0] * (h[0] > 0), c[1] + (b - 0.5) * hh[1] * (h[1] > 0),
                      c[2] + (e - 0.5) * hh[2] * (h[2] > 0)};
        sum += box_inside_fraction(shape, cc, hh, depth - 1);
        ++count;
      }
  return sum / count;
}

GridBox bounding_grid(const TankShape& shape, int cells_per_length, int pad_cells, bool two_d) {
  assert(cells_per_length > 0 && pad_cells >= 0);
  const double dx = shape.reference_length() / cells_per_length;
  const Point3 half = shape.half_extent();
  GridBox box;
  int* n[3] = {&box.nx, &box.ny, &box.nz};
  for (int d = 0; d < 3; ++d) {
    // Cells per half extent, rounded up so that the grid is symmetric about the centre.
    const int half_cells = static_cast<int>(std::ceil(half[d] / dx - 1e-9)) + pad_cells;
    *n[d] = 2 * half_cells;
    box.origin[d] = -half_cells * dx;
  }
  box.dx = box.dy = box.dz = dx;
  if (two_d) {
    box.nz = 1;
    box.origin[2] = -0.5 * dx;
  }
  return box;
}

CutCellGeometry build_cut_cells(const TankShape& shape, const GridBox& box, const CutCellOptions& options) {
  assert(options.max_depth >= 0 && options.max_depth <= 8);
  CutCellGeometry g;
  g.box = box;
  const bool two_d = box.nz == 1;
  const int depth = options.max_depth;
  const double dx = box.dx, dy = box.dy, dz = box.dz;
  const double hz = two_d ? 0.0 : dz;  // 2D: the section in the layer's mid-plane
  auto xc = [&](int i) { return box.origin[0] + (i + 0.5) * dx; };
  auto yc = [&](int j) { return box.origin[1] + (j + 0.5) * dy; };
  auto zc = [&](int k) { return box.origin[2] + (k + 0.5) * dz; };

  g.cell_open.assign(box.cell_count(), 0.0);
  for (int k = 0; k < box.nz; ++k)
    for (int j = 0; j < box.ny; ++j)
      for (int i = 0; i < box.nx; ++i) {
        double f = box_inside_fraction(shape, {xc(i), yc(j), zc(k)}, {dx, dy, hz}, depth);
        g.cell_open[box.cell_index(i, j, k)] = f < options.min_fraction ? 0.0 : f;
      }
  auto open = [&](int i, int j, int k) {
    if (i < 0 || j < 0 || k < 0 || i >= box.nx || j >= box.ny || k >= box.nz) return 0.0;
    return g.cell_open[box.cell_index(i, j, k)];
  };

  // Faces; a face next to a closed cell is closed, so that no flux enters a cell with no volume.
  g.x_aperture.assign(std::size_t(box.nx + 1) * box.ny * box.nz, 0.0);
  g.y_aperture.assign(std::size_t(box.nx) * (box.ny + 1) * box.nz, 0.0);
  g.z_aperture.assign(std::size_t(box.nx) * box.ny * (box.nz + 1), 0.0);
  for (int k = 0; k < box.nz; ++k)
    for (int j = 0; j < box.ny; ++j)
      for (int i = 0; i <= box.nx; ++i)
        if (open(i - 1, j, k) > 0 && open(i, j, k) > 0)
          g.x_aperture[box.x_face_index(i, j, k)] =
              box_inside_fraction(shape, {box.origin[0] + i * dx, yc(j), zc(k)}, {0, dy, hz}, depth);
  for (int k = 0; k < box.nz; ++k)
    for (int j = 0; j <= box.ny; ++j)
      for (int i = 0; i < box.nx; ++i)
        if (open(i, j - 1, k) > 0 && open(i, j, k) > 0)
          g.y_aperture[box.y_face_index(i, j, k)] =
              box_inside_fraction(shape, {xc(i), box.origin[1] + j * dy, zc(k)}, {dx, 0, hz}, depth);
  for (int k = 0; k <= box.nz; ++k)
    for (int j = 0; j < box.ny; ++j)
      for (int i = 0; i < box.nx; ++i) {
        double& a = g.z_aperture[box.z_face_index(i, j, k)];
        if (two_d)
          a = open(i, j, 0);  // the layer's top and bottom: unused in 2D, kept consistent
        else if (open(i, j, k - 1) > 0 && open(i, j, k) > 0)
          a = box_inside_fraction(shape, {xc(i), yc(j), box.origin[2] + k * dz}, {dx, dy, 0}, depth);
      }

  // Wall normal and area of each open cell from the discrete divergence theorem (see header). This covers
  // cut cells and open cells closed on one side by a wall that lies on a grid face.
  g.wall_normal.assign(box.cell_count(), Point3{0, 0, 0});
  g.wall_area.assign(box.cell_count(), 0.0);
  for (int k = 0; k < box.nz; ++k)
    for (int j = 0; j < box.ny; ++j)
      for (int i = 0; i < box.nx; ++i) {
        const std::size_t c = box.cell_index(i, j, k);
        if (g.cell_open[c] <= 0) continue;
        Point3 s{-(g.x_aperture[box.x_face_index(i + 1, j, k)] - g.x_aperture[box.x_face_index(i, j, k)]) * dy * dz,
               -(g.y_aperture[box.y_face_index(i, j + 1, k)] - g.y_aperture[box.y_face_index(i, j, k)]) * dx * dz,
               two_d ? 0.0
                     : -(g.z_aperture[box.z_face_index(i, j, k + 1)] - g.z_aperture[box.z_face_index(i, j, k)]) *
                           dx * dy};
        const double area = std::sqrt(s[0] * s[0] + s[1] * s[1] + s[2] * s[2]);
        g.wall_area[c] = area;
        if (area > 0) g.wall_normal[c] = {s[0] / area, s[1] / area, s[2] / area};
      }
  return g;
}

double open_volume(const CutCellGeometry& g) {
  double sum = 0;
  for (double f : g.cell_open) sum += f;
  return sum * g.box.dx * g.box.dy * g.box.dz;
}

double wall_area_total(const CutCellGeometry& g) {
  double sum = 0;
  for (double a : g.wall_area) sum += a;
  return sum;
}

}  // namespace fsdyn::slosh
