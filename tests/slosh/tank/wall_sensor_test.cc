// Sensors (tank/wall_sensor.h) on fields with known answers.
// References: the analytic paraboloid of spec 6.1 (I3 and H5 rig data) sampled into a liquid-fraction field
// by independent sub-cell integration (8^3 tangent-plane sub-cells per cell); half-ball mass centre -3R/8
// and inertia 2/5 m R^2 about the centre; hydrostatic and rotating pressure fields whose wall force is
// m (g_vec - a_cm) by the momentum balance of the liquid at rest in the container frame; kinetic energy of
// a uniform flow rho U^2 V / 2; dissipation of a linear shear flow mu (du/dy)^2 V.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>

#include "solvers/slosh/geometry/cut_cell_builder.h"
#include "solvers/slosh/geometry/plane_cut.h"
#include "solvers/slosh/tank/initial_state.h"
#include "solvers/slosh/tank/wall_sensor.h"

namespace fsdyn::slosh {
namespace {
constexpr double kPi = std::numbers::pi;

// Liquid fraction of the open volume for liquid below z = zs(x, y) (tangent planes on sub-cells).
std::vector<double> below_surface(const TankShape& shape, const CutCellGeometry& g,
                                  const std::function<double(double, double)>& zs) {
  const GridBox& b = g.box;
  const int n = 8;
  std::vector<double> c(b.cell_count(), 0.0);
  const double h = b.dx / n, e = 1e-6 * b.dx;
  for (int k = 0; k < b.nz; ++k)
    for (int j = 0; j < b.ny; ++j)
      for (int i = 0; i < b.nx; ++i) {
        const std::size_t idx = b.cell_index(i, j, k);
        if (g.cell_open[idx] <= 0) continue;
        // Cells well away from the surface (a cell-size margin) are all liquid or all gas.
        const double xc = b.origin[0] + (i + 0.5) * b.dx, yc = b.origin[1] + (j + 0.5) * b.dy;
        const double gap = b.origin[2] + (k + 0.5) * b.dz - zs(xc, yc);
        if (std::abs(gap) > 2 * b.dx) {
          c[idx] = gap < 0 ? 1.0 : 0.0;
          continue;
        }
        double sum = 0;
        for (int a = 0; a < n; ++a)
          for (int bb = 0; bb < n; ++bb)
            for (int q = 0; q < n; ++q) {
              const Point3 p{b.origin[0] + i * b.dx + (a + 0.5) * h, b.origin[1] + j * b.dy + (bb + 0.5) * h,
                             b.origin[2] + k * b.dz + (q + 0.5) * h};
              const double tank = box_inside_fraction(shape, p, {h, h, h}, 0);
              if (tank <= 0) continue;
              const double z0 = zs(p[0], p[1]);
              const double sx = (zs(p[0] + e, p[1]) - zs(p[0] - e, p[1])) / (2 * e);
              const double sy = (zs(p[0], p[1] + e) - zs(p[0], p[1] - e)) / (2 * e);
              sum += tank * plane_volume(-sx * h, -sy * h, h, z0 - p[2]);
            }
        c[idx] = std::min(1.0, sum / (n * n * n) / g.cell_open[idx]);
      }
  return c;
}

TEST(WallSensor, ReadsTheAnalyticParaboloidOfI3) {
  // I3: R 7.41 cm, d 25 cm, 60 rpm, g 9.81; h_in -0.6990, h_out +0.7174 (spec 6.1).
  const double r = 0.0741;
  const auto shape = TankShape::sphere(r);
  const auto p = SteadyParaboloid::from_rig(2 * kPi, r, 0.25, 9.81);
  const auto g = build_cut_cells(shape, bounding_grid(shape, 32));
  const auto c = below_surface(shape, g, [&](double x, double y) { return r * p.height(x / r, y / r); });
  FlowSnapshot s{.geometry = &g, .liquid_fraction = c, .pressure = {}, .face_velocity = {}};
  const double inset = 1 - 2 * g.box.dx / r;
  for (double psi : {0.0, kPi / 2, kPi}) {
    const WallHeight h = wall_height(shape, s, psi);
    std::printf("psi %.0f deg: at wall %.4f (analytic %.4f), 2 cells in %.4f (analytic %.4f)\n", psi * 180 / kPi,
                h.at_wall, p.wall_height(psi), h.inside, p.wall_height(psi, inset));
    EXPECT_NEAR(h.at_wall, p.wall_height(psi), 0.003);
    EXPECT_NEAR(h.inside, p.wall_height(psi, inset), 0.002);
  }
  // Volume of the sampled field: half the sphere (the paraboloid's c was solved for f = 1/2).
  EXPECT_NEAR(liquid_volume(g, c) / shape.volume(), 0.5, 2e-3);
  // The surface-deviation sensor reads (close to) zero on the exact field.
  const SurfaceDeviation dev = paraboloid_deviation(shape, s, p);
  EXPECT_GT(dev.columns, 100);
  EXPECT_LT(dev.max, 2e-3);
}

TEST(WallSensor, FlatSurfaceInCylinder) {
  const auto shape = TankShape::cylinder(0.1, 0.2, CylinderAxis::kVertical, CylinderEnds::kHemispherical);
  const auto g = build_cut_cells(shape, bounding_grid(shape, 16));
  const auto c = flat_fill_liquid_fraction(shape, g, 0.3);
  FlowSnapshot s{.geometry = &g, .liquid_fraction = c, .pressure = {}, .face_velocity = {}};
  const double z = shape.fill_height(0.3);
  EXPECT_NEAR(liquid_volume(g, c) / shape.volume(), 0.3, 1e-4);
  for (double psi : {0.0, 1.0, 3.0}) {
    const WallHeight h = wall_height(shape, s, psi);
    EXPECT_NEAR(h.at_wall, z / 0.1, 5e-4);
    EXPECT_NEAR(h.inside, z / 0.1, 5e-4);
  }
}

TEST(LiquidInertia, HalfBall) {
  const double r = 0.064, rho = 1260;
  const auto shape = TankShape::sphere(r);
  const auto g = build_cut_cells(shape, bounding_grid(shape, 24));
  const auto c = flat_fill_liquid_fraction(shape, g, 0.5);
  FlowSnapshot s{.geometry = &g, .liquid_fraction = c, .pressure = {}, .face_velocity = {}, .liquid_density = rho};
  const LiquidInertia li = liquid_inertia(s);
  const double m = rho * 2.0 / 3.0 * kPi * r * r * r;
  EXPECT_NEAR(li.mass / m, 1, 2e-4);
  EXPECT_NEAR(li.centre[2] / r, -3.0 / 8.0, 1e-3);
  EXPECT_NEAR(li.centre[0] / r, 0, 1e-12);
  for (int d : {0, 4, 8}) EXPECT_NEAR(li.inertia[d] / (0.4 * m * r * r), 1, 2e-3) << d;
  EXPECT_NEAR(li.inertia[1] / (m * r * r), 0, 1e-12);
}

TEST(WallLoad, HydrostaticAndRotatingLiquidPushOnTheTank) {
  // Container frame at rest relative to the liquid: the wall force balances the liquid's apparent weight,
  // F = m (g_vec + Omega^2 r_perp,cm) (H5: 30 rpm, arm 12.8 cm, R 6.4 cm).
  const double r = 0.064, rho = 1260, grav = 9.81, arm = 0.128, w = kPi;
  const auto shape = TankShape::sphere(r);
  const auto g = build_cut_cells(shape, bounding_grid(shape, 32));
  const auto p = SteadyParaboloid::from_rig(w, r, arm, grav);
  const auto c = below_surface(shape, g, [&](double x, double y) { return r * p.height(x / r, y / r); });
  std::vector<double> pressure(g.box.cell_count(), 0.0);
  const GridBox& b = g.box;
  for (int k = 0; k < b.nz; ++k)
    for (int j = 0; j < b.ny; ++j)
      for (int i = 0; i < b.nx; ++i) {
        const double x = b.origin[0] + (i + 0.5) * b.dx, y = b.origin[1] + (j + 0.5) * b.dy, z = b.origin[2] + (k + 0.5) * b.dz;
        // p = rho g (z_s(x, y) - z) in the liquid, 0 in the gas (ullage at p0 = 0).
        pressure[b.cell_index(i, j, k)] = std::max(0.0, rho * grav * (r * p.height(x / r, y / r) - z));
      }
  FlowSnapshot s{.geometry = &g, .liquid_fraction = c, .pressure = pressure, .face_velocity = {}, .liquid_density = rho};
  const LiquidInertia li = liquid_inertia(s);
  const WallLoad load = wall_load(shape, s);
  const double mg = li.mass * grav;
  std::printf("F = (%.5f, %.5f, %.5f) N; expected (%.5f, 0, %.5f)\n", load.force[0], load.force[1], load.force[2],
              li.mass * w * w * (li.centre[0] + arm), -mg);
  EXPECT_NEAR(load.force[2] / mg, -1, 5e-3);
  EXPECT_NEAR(load.force[0] / (li.mass * w * w * (li.centre[0] + arm)), 1, 2e-2);
  EXPECT_NEAR(load.force[1] / mg, 0, 1e-9);
}

TEST(FlowEnergy, UniformAndShearFlows) {
  const auto shape = TankShape::box(1.0, 1.0, 1.0);
  GridBox b;
  b.nx = b.ny = b.nz = 8;
  b.dx = b.dy = b.dz = 0.125;
  b.origin = {-0.5, -0.5, -0.5};
  const auto g = build_cut_cells(shape, b);
  std::vector<double> c(b.cell_count(), 1.0);
  std::vector<double> ux((b.nx + 1) * b.ny * b.nz, 0.0), uy(b.nx * (b.ny + 1) * b.nz, 0.0), uz(b.nx * b.ny * (b.nz + 1), 0.0);
  // Interior x-faces carry U = 2 m/s; KE = rho U^2 / 2 times the faces' control volumes (7/8 of the box:
  // the boundary faces are walls).
  for (int k = 0; k < b.nz; ++k)
    for (int j = 0; j < b.ny; ++j)
      for (int i = 1; i < b.nx; ++i) ux[b.x_face_index(i, j, k)] = 2.0;
  FlowSnapshot s{.geometry = &g, .liquid_fraction = c, .pressure = {}, .face_velocity = {ux, uy, uz}, .liquid_density = 1000};
  EXPECT_NEAR(relative_kinetic_energy(s), 0.5 * 1000 * 4 * 7.0 / 8.0, 1e-9);
  // Shear u = G y on every x-face: dissipation mu G^2 V (S_xy = G / 2, 2 mu (2 S_xy^2)).
  const double gs = 3.0;
  for (int k = 0; k < b.nz; ++k)
    for (int j = 0; j < b.ny; ++j)
      for (int i = 0; i <= b.nx; ++i) ux[b.x_face_index(i, j, k)] = gs * (b.origin[1] + (j + 0.5) * b.dy);
  s.liquid_viscosity = 0.5;
  EXPECT_NEAR(dissipation_rate(s) / (0.5 * gs * gs * 1.0), 1, 1e-9);
}

}  // namespace
}  // namespace fsdyn::slosh
