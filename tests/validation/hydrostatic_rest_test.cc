// Exact discrete equilibria of the balanced-force split (spec 7.2 A1, A2; 6.2): hydrostatic rest in 2D and
// 3D boxes and in a box with a region closed off by zero apertures (the cut-cell seam of issue 6), and the
// steady surface slope -a/g under a constant lateral acceleration.
// Tolerances: rest is a discrete fixed point, so spurious speeds < 1e-6 sqrt(g L) and displacements < 1e-6 L
// (docs/reference/sloshing-cfd.md 7.2 A1), volume 1e-8 (A2); the cut-cell seams agree with the plain box to
// round-off (1e-9); the lateral-acceleration slope to 2 % of a/g (residual sloshing). Label validation.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "solvers/slosh/slosh_solver.h"
#include "tests/slosh/test_cases.h"

namespace fsdyn::slosh {
namespace {

// A1: 1000 steps at rest, the surface in the middle of a cell row; spurious speed < 1e-6 sqrt(g L),
// surface displacement < 1e-6 L, volume error < 1e-8 (spec 7.2).
TEST(Hydrostatic, RestStaysAtRest2D) {
  auto p = testing::water_tank(1, 1, 0.5 + 0.37 / 32, 32, 32);
  SloshSolver s(p);
  const double eta0 = s.surface_height(0.3, 0);
  double umax = 0;
  for (int i = 0; i < 1000; ++i) {
    ASSERT_TRUE(s.step(0.01));
    umax = std::max(umax, s.diagnostics().max_speed);
  }
  std::printf("A1 2D: max spurious speed %.2e m/s over 1000 steps\n", umax);
  EXPECT_LT(umax, 1e-6 * std::sqrt(9.81 * 1.0));
  EXPECT_LT(std::abs(s.surface_height(0.3, 0) - eta0), 1e-6);
  EXPECT_LT(std::abs(s.diagnostics().volume_error), 1e-8);
  // Pressure force on the container = weight of liquid and gas (hydrostatics), 0.5 % (cell-centre p).
  const double weight = 9.81 * (998 * (0.5 + 0.37 / 32) + 1.2 * (1 - 0.5 - 0.37 / 32));
  EXPECT_NEAR(-s.diagnostics().pressure_force[1], weight, 5e-3 * weight);
}

TEST(Hydrostatic, RestStaysAtRest3D) {
  SloshParams p = testing::water_tank(1, 1, 0.5, 12, 12);
  p.box.nz = 12;
  p.box.dz = 1.0 / 12;
  p.motion.gravity = {0, 0, -9.81};
  p.fill.level = 0.5 + 0.21 / 12;
  SloshSolver s(p);
  double umax = 0;
  for (int i = 0; i < 200; ++i) {
    ASSERT_TRUE(s.step(0.01));
    umax = std::max(umax, s.diagnostics().max_speed);
  }
  EXPECT_LT(umax, 1e-6 * std::sqrt(9.81));
  EXPECT_LT(std::abs(s.diagnostics().volume_error), 1e-8);
}

// A box whose right third is closed off by zero apertures and zero open volume must behave exactly like
// the smaller box (same cells, same fluxes): the dam break after 40 steps agrees to round-off.
TEST(CutCells, ClosedRegionEqualsSmallerBox) {
  const double a = 0.05;
  SloshParams small = testing::dam_break(a, 24);  // 4a x 4a on 24 x 24
  small.walls[1].no_slip = false;  // cut walls carry no shear yet (docs/slosh.md): compare like with like
  SloshParams big = small;
  big.box.nx = 36;  // same spacing, 6a wide, with x >= 4a closed
  CutCellGeometry g = make_box_geometry(big.box);
  for (int j = 0; j < big.box.ny; ++j) {
    for (int i = 24; i < 36; ++i) g.cell_open[g.box.cell_index(i, j, 0)] = 0;
    for (int i = 24; i <= 36; ++i) g.x_aperture[g.box.x_face_index(i, j, 0)] = 0;
  }
  for (int j = 0; j <= big.box.ny; ++j)
    for (int i = 24; i < 36; ++i) g.y_aperture[g.box.y_face_index(i, j, 0)] = 0;
  big.geometry = g;
  small.pressure_tolerance = big.pressure_tolerance = 1e-14;  // compare converged solutions
  SloshSolver s1(small), s2(big);
  for (int n = 0; n < 40; ++n) {
    ASSERT_TRUE(s1.step(1e-3));
    ASSERT_TRUE(s2.step(1e-3));
  }
  double err = 0;
  for (int j = 0; j < 24; ++j)
    for (int i = 0; i < 24; ++i)
      err = std::max(err, std::abs(s1.volume_fraction()[j * 24 + i] - s2.volume_fraction()[j * 36 + i]));
  EXPECT_LT(err, 1e-9);
  EXPECT_NEAR(s1.time(), s2.time(), 1e-12);
  EXPECT_LT(std::abs(s2.diagnostics().volume_error), 1e-8);
  for (int j = 0; j < 24; ++j)
    for (int i = 24; i < 36; ++i) EXPECT_EQ(s2.volume_fraction()[j * 36 + i], 0.0);
}

// No-slip embedded walls (REQUESTS.md item 8): a cut wall that coincides with the right face of the last
// open column (wall_area dy dz, normal +x, open fraction 1) gives the same wall shear as the box's no-slip
// wall (mu A / (h/2) on the tangential velocity), so the dam break agrees with the plain box to round-off.
TEST(CutCells, NoSlipCutWallEqualsBoxWall) {
  const double a = 0.05;
  SloshParams box = testing::dam_break(a, 24);
  SloshParams cut = box;
  cut.box.nx = 25;
  CutCellGeometry g = make_box_geometry(cut.box);
  g.wall_normal.assign(g.box.cell_count(), {0, 0, 0});
  g.wall_area.assign(g.box.cell_count(), 0.0);
  for (int j = 0; j < cut.box.ny; ++j) {
    g.cell_open[g.box.cell_index(24, j, 0)] = 0;
    g.x_aperture[g.box.x_face_index(24, j, 0)] = 0;
    g.x_aperture[g.box.x_face_index(25, j, 0)] = 0;
    g.wall_area[g.box.cell_index(23, j, 0)] = cut.box.dy * cut.box.dz;
    g.wall_normal[g.box.cell_index(23, j, 0)] = {1, 0, 0};
  }
  for (int j = 0; j <= cut.box.ny; ++j) g.y_aperture[g.box.y_face_index(24, j, 0)] = 0;
  cut.geometry = g;
  box.pressure_tolerance = cut.pressure_tolerance = 1e-14;
  SloshSolver s1(box), s2(cut);
  for (int n = 0; n < 60; ++n) {
    ASSERT_TRUE(s1.step(1e-3));
    ASSERT_TRUE(s2.step(1e-3));
  }
  double err = 0, vmax = 0;
  for (int j = 1; j < 24; ++j)
    for (int i = 0; i < 24; ++i) {
      err = std::max(err, std::abs(s1.volume_fraction()[j * 24 + i] - s2.volume_fraction()[j * 25 + i]));
      vmax = std::max(vmax, std::abs(s1.velocity(1)[j * 24 + i]));
      err = std::max(err, std::abs(s1.velocity(1)[j * 24 + i] - s2.velocity(1)[j * 25 + i]) / 1.0);
    }
  EXPECT_GT(vmax, 0.05);  // the flow has reached the wall region
  EXPECT_LT(err, 1e-9);
}

// Spec 6.2: constant lateral acceleration a of the tank gives the plane surface eta(x) = -(a/g) x about
// mid-length. The acceleration is ramped in over 2.5 first-mode periods (half-cosine) and held, with a
// viscous liquid so that the residual sloshing decays; slope by least squares over the inner 80 % of the
// columns, 2 % of a/g.
TEST(LateralAcceleration, SteadySurfaceSlope) {
  auto p = testing::water_tank(1, 0.6, 0.3, 40, 24);
  p.liquid.viscosity = 2.0;
  const double a = 0.2 * 9.81;
  p.motion.acceleration[0] = ScalarProfile::ramp(0, 3.0, a);
  p.end_time = 8;
  SloshSolver s(p);
  while (s.time() < p.end_time - 1e-9) ASSERT_TRUE(s.step(p.end_time - s.time()));
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  int n = 0;
  for (int i = 4; i < 36; ++i) {
    const double x = (i + 0.5) / 40, y = s.surface_height(x, 0);
    sx += x; sy += y; sxx += x * x; sxy += x * y; ++n;
  }
  const double slope = (n * sxy - sx * sy) / (n * sxx - sx * sx);
  std::printf("steady slope %.5f (expected -0.2)\n", slope);
  EXPECT_NEAR(slope, -0.2, 0.02 * 0.2);
  EXPECT_LT(std::abs(s.diagnostics().volume_error), 1e-8);
}

}  // namespace
}  // namespace fsdyn::slosh
