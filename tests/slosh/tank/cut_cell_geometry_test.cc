// Cut-cell geometry of the curved tanks (cut_cell_builder.h) against exact formulas.
// References: sphere volume 4/3 pi R^3 and area 4 pi R^2; cylinder pi R^2 L (+ 4/3 pi R^3 with
// hemispherical ends) and 2 pi R L + 2 pi R^2 (flat) or + 4 pi R^2 (hemispherical); the exact outward normal
// x/|x| of the sphere; the discrete divergence theorem per cell (watertightness, exact by construction, to
// round-off); mirror symmetry of the shapes. Tolerances are the observed second-order errors with margin:
// the leaf error is the wall sagitta ~ (leaf/R)^2.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "solvers/slosh/geometry/cut_cell_builder.h"

namespace fsdyn::slosh {
namespace {
constexpr double kPi = std::numbers::pi;

double relative_volume_error(const TankShape& s, int cells, int depth) {
  const auto g = build_cut_cells(s, bounding_grid(s, cells), {.max_depth = depth});
  return std::abs(open_volume(g) - s.volume()) / s.volume();
}

TEST(CutCells, SphereVolumeConvergesToExact) {
  const auto s = TankShape::sphere(0.0741);
  const double e8 = relative_volume_error(s, 8, 2), e16 = relative_volume_error(s, 16, 2),
               e32 = relative_volume_error(s, 32, 2);
  std::printf("sphere volume rel. error: h=8 %.3e  h=16 %.3e  h=32 %.3e\n", e8, e16, e32);
  EXPECT_LT(e16, 1e-3);
  EXPECT_LT(e32, 2.5e-4);
  EXPECT_LT(e32, e16 / 3);  // second order: ratio ~4 per halving
  EXPECT_LT(e16, e8 / 3);
  // Deeper sub-cell integration at fixed grid converges as well.
  EXPECT_LT(relative_volume_error(s, 16, 4), e16 / 10);
}

TEST(CutCells, SphereWallAreaAndNormals) {
  const double r = 1.0;
  const auto s = TankShape::sphere(r);
  double prev = 1;
  for (int cells : {8, 16, 32}) {
    const auto g = build_cut_cells(s, bounding_grid(s, cells));
    const double err = std::abs(wall_area_total(g) - 4 * kPi * r * r) / (4 * kPi * r * r);
    std::printf("sphere area rel. error h=%d: %.3e\n", cells, err);
    EXPECT_LT(err, cells == 8 ? 3e-2 : prev / 2.5);
    prev = err;
    // Normals: the cut-cell normal is the mean wall normal over the cell, within the angle the wall turns
    // across one cell (dx / R) of the normal at the cell centre's projection.
    double worst = 0;
    const auto& b = g.box;
    for (int k = 0; k < b.nz; ++k)
      for (int j = 0; j < b.ny; ++j)
        for (int i = 0; i < b.nx; ++i) {
          const auto c = b.cell_index(i, j, k);
          if (g.wall_area[c] < 1e-3 * b.dx * b.dx) continue;
          const Point3 x{b.origin[0] + (i + 0.5) * b.dx, b.origin[1] + (j + 0.5) * b.dy, b.origin[2] + (k + 0.5) * b.dz};
          const double n = std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
          const double dot = (g.wall_normal[c][0] * x[0] + g.wall_normal[c][1] * x[1] + g.wall_normal[c][2] * x[2]) / n;
          worst = std::max(worst, std::acos(std::min(1.0, dot)));
        }
    EXPECT_LT(worst, 1.0 * b.dx / r) << "cells per radius " << cells;
  }
}

TEST(CutCells, EveryCellIsWatertight) {
  const auto s = TankShape::cylinder(0.05, 0.08, CylinderAxis::kHorizontal, CylinderEnds::kHemispherical);
  const auto g = build_cut_cells(s, bounding_grid(s, 12));
  const auto& b = g.box;
  double worst = 0;
  for (int k = 0; k < b.nz; ++k)
    for (int j = 0; j < b.ny; ++j)
      for (int i = 0; i < b.nx; ++i) {
        const auto c = b.cell_index(i, j, k);
        if (g.cell_open[c] <= 0) continue;
        const double sx = (g.x_aperture[b.x_face_index(i + 1, j, k)] - g.x_aperture[b.x_face_index(i, j, k)]) * b.dy * b.dz;
        const double sy = (g.y_aperture[b.y_face_index(i, j + 1, k)] - g.y_aperture[b.y_face_index(i, j, k)]) * b.dx * b.dz;
        const double sz = (g.z_aperture[b.z_face_index(i, j, k + 1)] - g.z_aperture[b.z_face_index(i, j, k)]) * b.dx * b.dy;
        const auto& n = g.wall_normal[c];
        const double a = g.wall_area[c];
        worst = std::max({worst, std::abs(sx + n[0] * a), std::abs(sy + n[1] * a), std::abs(sz + n[2] * a)});
        // Cells with all faces fully open touch no wall.
        if (g.x_aperture[b.x_face_index(i, j, k)] == 1 && g.x_aperture[b.x_face_index(i + 1, j, k)] == 1 &&
            g.y_aperture[b.y_face_index(i, j, k)] == 1 && g.y_aperture[b.y_face_index(i, j + 1, k)] == 1 &&
            g.z_aperture[b.z_face_index(i, j, k)] == 1 && g.z_aperture[b.z_face_index(i, j, k + 1)] == 1) {
          EXPECT_EQ(a, 0.0);
        }
      }
  EXPECT_LT(worst, 1e-15 * b.dx * b.dx / 1e-4);
}

TEST(CutCells, CylinderVolumesAndAreas) {
  struct Case { CylinderAxis axis; CylinderEnds ends; };
  for (auto c : {Case{CylinderAxis::kVertical, CylinderEnds::kFlat}, Case{CylinderAxis::kHorizontal, CylinderEnds::kFlat},
                 Case{CylinderAxis::kVertical, CylinderEnds::kHemispherical},
                 Case{CylinderAxis::kHorizontal, CylinderEnds::kHemispherical}}) {
    const auto s = TankShape::cylinder(0.1, 0.15, c.axis, c.ends);
    const double r = 0.1, l = 0.15;
    const bool hemi = c.ends == CylinderEnds::kHemispherical;
    EXPECT_NEAR(s.volume(), kPi * r * r * l + (hemi ? 4.0 / 3.0 * kPi * r * r * r : 0), 1e-15);
    const double e12 = relative_volume_error(s, 12, 2), e24 = relative_volume_error(s, 24, 2);
    EXPECT_LT(e24, 5e-4) << s.describe();
    EXPECT_LT(e24, e12 / 2.5) << s.describe();
    const auto g = build_cut_cells(s, bounding_grid(s, 24));
    const double area = 2 * kPi * r * l + (hemi ? 4 : 2) * kPi * r * r;
    EXPECT_NEAR(wall_area_total(g) / area, 1.0, 1e-2) << s.describe();
  }
}

TEST(CutCells, BoxAlignedWithGridIsExact) {
  // A box whose walls lie on grid lines: all fractions are exactly 0 or 1, volume exact.
  const auto s = TankShape::box(1.0, 0.5, 0.5);
  GridBox b;
  b.nx = 12; b.ny = 8; b.nz = 8;
  b.dx = b.dy = b.dz = 0.125;
  b.origin = {-0.75, -0.5, -0.5};
  const auto g = build_cut_cells(s, b);
  EXPECT_NEAR(open_volume(g), 0.25, 1e-14);
  for (double f : g.cell_open) EXPECT_TRUE(f == 0.0 || f == 1.0);
  // Box filling the grid exactly: every cell and interior face open.
  GridBox full = b;
  full.nx = 8; full.origin = {-0.5, -0.25, -0.25}; full.ny = 4; full.nz = 4;
  const auto gf = build_cut_cells(s, full);
  for (double f : gf.cell_open) EXPECT_EQ(f, 1.0);
  // The walls lie on grid faces. A cell on an edge carries one wall vector for its two walls, so the
  // projected areas are what is exact: sum |n_d A| = twice the wall area normal to d (Ly Lz, Lx Lz, Lx Ly).
  Point3 projected{0, 0, 0};
  for (std::size_t c = 0; c < g.wall_area.size(); ++c)
    for (int d = 0; d < 3; ++d) projected[d] += std::abs(g.wall_normal[c][d]) * g.wall_area[c];
  EXPECT_NEAR(projected[0], 2 * 0.25, 1e-13);
  EXPECT_NEAR(projected[1], 2 * 0.5, 1e-13);
  EXPECT_NEAR(projected[2], 2 * 0.5, 1e-13);
}

TEST(CutCells, SphereFractionsAreMirrorSymmetric) {
  const auto s = TankShape::sphere(1.0);
  const auto g = build_cut_cells(s, bounding_grid(s, 10));
  const auto& b = g.box;
  double worst = 0;
  for (int k = 0; k < b.nz; ++k)
    for (int j = 0; j < b.ny; ++j)
      for (int i = 0; i < b.nx; ++i) {
        const double f = g.cell_open[b.cell_index(i, j, k)];
        worst = std::max({worst, std::abs(f - g.cell_open[b.cell_index(b.nx - 1 - i, j, k)]),
                          std::abs(f - g.cell_open[b.cell_index(i, b.ny - 1 - j, k)]),
                          std::abs(f - g.cell_open[b.cell_index(j, i, k)]),
                          std::abs(f - g.cell_open[b.cell_index(i, j, b.nz - 1 - k)])});
      }
  EXPECT_LT(worst, 1e-12);
}

TEST(CutCells, TwoDimensionalSectionIsACircle) {
  const double r = 1.0;
  const auto s = TankShape::sphere(r);
  const auto g = build_cut_cells(s, bounding_grid(s, 32, 1, true));
  EXPECT_EQ(g.box.nz, 1);
  const double area = open_volume(g) / g.box.dz;
  EXPECT_NEAR(area / (kPi * r * r), 1.0, 2e-4);
  EXPECT_NEAR(wall_area_total(g) / g.box.dz / (2 * kPi * r), 1.0, 2e-3);
}

TEST(TankShape, FillHeightsMatchClosedForms) {
  // Half-full sphere: surface through the centre. Horizontal flat cylinder half full: through the axis.
  EXPECT_NEAR(TankShape::sphere(0.07).fill_height(0.5), 0.0, 1e-12);
  EXPECT_NEAR(TankShape::cylinder(0.1, 0.3, CylinderAxis::kHorizontal, CylinderEnds::kHemispherical).fill_height(0.5), 0, 1e-12);
  // Sphere cap: f = h^2 (3 - h) / 4 for R = 1; h = 0.5 gives f = 0.15625.
  EXPECT_NEAR(TankShape::sphere(1).fill_height(0.15625), -0.5, 1e-10);
  // Upright capsule, R = 1, L = 2: fill up to the top of the bottom hemisphere holds (2/3 pi) / (2 pi + 4/3 pi).
  const auto cap = TankShape::cylinder(1, 2, CylinderAxis::kVertical, CylinderEnds::kHemispherical);
  EXPECT_NEAR(cap.fill_height((2.0 / 3.0) / (2.0 + 4.0 / 3.0)), -1.0, 1e-10);
  EXPECT_NEAR(cap.volume_below(10), cap.volume(), 1e-12);
}

}  // namespace
}  // namespace fsdyn::slosh
