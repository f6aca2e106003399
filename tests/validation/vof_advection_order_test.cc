// Order of accuracy of the sloshing solver's geometric VOF advection (advect_volume_fraction(),
// solvers/slosh/slosh_solver.h; method docs/slosh.md "Method" step 2, docs/reference/sloshing-cfd.md 8.2).
// Reference: the exact cell fractions of the transported disc (tests/slosh/exact_fractions.h, closed-form
// disc-rectangle areas): a disc (radius 0.15) translated by a uniform velocity ends shifted, one carried
// half round by a solid-body rotation ends mirrored through the centre. Error: the L1 norm sum |c - c_exact| h^2 at
// the end, on 16, 32 and 64 cells per side at a fixed Courant number (dt ~ h: space and time together).
// Tolerance: PLIC with Youngs normals is first order in the normal and second order in the interface
// position, so geometric VOF shows between 1 and 2 (Rider & Kothe, J. Comput. Phys. 141 (1998) 112,
// translation and rotation tests). Measured here: translation along x 1.77 then 1.24 (fit 1.50), rotation
// 1.8. Asserted: >= 1.2 (translation) and >= 1.5 (rotation), below the measured values by a margin for
// another compiler's rounding; a broken normal or flux drops to 1 or below. The diagonal translation does
// not converge (the disabled test below). Label validation (about 2 s of CPU).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "solvers/slosh/slosh_solver.h"
#include "tests/slosh/exact_fractions.h"
#include "tests/validation/observed_order.h"

namespace fsdyn::slosh {
namespace {

constexpr double kCourant = 0.25;

FlowGrid unit_square(int n) {
  GridBox b;
  b.nx = b.ny = n;
  b.nz = 1;
  b.dx = b.dy = 1.0 / n;
  b.dz = 1;
  return FlowGrid(make_box_geometry(b));
}

// Face velocities of the 2D field (fu(x, y), fv(x, y)) sampled at face centres; boundary faces are walls.
template <class U, class V>
std::array<std::vector<double>, 3> face_velocities(const FlowGrid& g, U fu, V fv) {
  std::array<std::vector<double>, 3> u;
  for (int d = 0; d < 3; ++d) u[d].assign(g.face_count(d), 0.0);
  for (int j = 0; j < g.n(1); ++j)
    for (int i = 1; i < g.n(0); ++i) u[0][g.face(0, i, j, 0)] = fu(g.xf(0, i), g.xc(1, j));
  for (int j = 1; j < g.n(1); ++j)
    for (int i = 0; i < g.n(0); ++i) u[1][g.face(1, i, j, 0)] = fv(g.xc(0, i), g.xf(1, j));
  return u;
}

// Advects c for `steps` steps of dt (sweep order alternating) and returns the L1 error against c_end.
double advect_l1_error(const FlowGrid& g, std::vector<double> c, const std::array<std::vector<double>, 3>& u,
                       double dt, int steps, const std::vector<double>& c_end) {
  for (int s = 0; s < steps; ++s) advect_volume_fraction(g, c, u, dt, s % 2);
  double e = 0;
  for (std::size_t q = 0; q < c.size(); ++q) e += std::abs(c[q] - c_end[q]) * g.h(0) * g.h(1);
  return e;
}

// Translation by (ux, uy) from (0.3, 0.3) over 0.4 s; returns the errors on 16, 32, 64 cells per side.
std::vector<double> translation_errors(double ux, double uy, std::vector<double>& h) {
  const double r = 0.15, t_end = 0.4;
  std::vector<double> e;
  h.clear();
  for (int n : {16, 32, 64}) {
    const FlowGrid g = unit_square(n);
    const int steps = int(std::lround(t_end * std::max(ux, uy) / (kCourant * g.h(0))));
    const auto u = face_velocities(g, [&](double, double) { return ux; }, [&](double, double) { return uy; });
    h.push_back(g.h(0));
    e.push_back(advect_l1_error(g, testing::disc_fractions(g, 0.3, 0.3, r), u, t_end / steps, steps,
                                testing::disc_fractions(g, 0.3 + ux * t_end, 0.3 + uy * t_end, r)));
  }
  return e;
}

TEST(VofAdvectionOrder, DiscTranslatedAlongXIsAtLeastFirstOrder) {
  std::vector<double> h;
  const auto e = translation_errors(1, 0, h);
  const double p = validation::observed_order(h, e);
  const auto pp = validation::pairwise_orders(h, e);
  std::printf("VOF translation along x: L1 errors %.3e %.3e %.3e (16, 32, 64); orders %.2f %.2f, fit %.2f\n", e[0],
              e[1], e[2], pp[0], pp[1], p);
  EXPECT_GE(p, 1.2);
}

// Disabled: it fails, and says how. Translated diagonally, by (1, 1) or (1, 0.5), the error stops
// converging: L1 1.9e-3, 6.5e-4, 8.0e-4, 5.7e-4 on 16, 32, 64, 128 cells per side, with a single-cell
// error that grows with the resolution (max |c - c_exact| 0.10, 0.07, 0.17, 0.25). Along an axis the same
// disc converges (above). Reported to the solver's owner (docs/slosh.md, "Limitations"); enable it with
// --gtest_also_run_disabled_tests when the split advection is fixed.
TEST(VofAdvectionOrder, DISABLED_DiscTranslatedDiagonallyIsAtLeastFirstOrder) {
  std::vector<double> h;
  const auto e = translation_errors(1, 1, h);
  const double p = validation::observed_order(h, e);
  std::printf("VOF diagonal translation: L1 errors %.3e %.3e %.3e (16, 32, 64); fit %.2f\n", e[0], e[1], e[2], p);
  EXPECT_GE(p, 1.0);
}

TEST(VofAdvectionOrder, RotatedDiscIsAtLeastOrderOneAndAHalf) {
  const double r = 0.15, omega = 2 * std::numbers::pi;  // half a revolution in 0.5 s about (0.5, 0.5)
  std::vector<double> h, e;
  for (int n : {16, 32, 64}) {
    const FlowGrid g = unit_square(n);
    // Courant number 0.4 at the fastest face (the walls' midpoints, omega / 2); the disc sees at most 0.32.
    const double umax = omega * 0.5;
    const int steps = int(std::ceil(0.5 / (0.4 * g.h(0) / umax)));
    const auto u = face_velocities(
        g, [&](double, double y) { return -omega * (y - 0.5); }, [&](double x, double) { return omega * (x - 0.5); });
    h.push_back(g.h(0));
    e.push_back(advect_l1_error(g, testing::disc_fractions(g, 0.5, 0.75, r), u, 0.5 / steps, steps,
                                testing::disc_fractions(g, 0.5, 0.25, r)));
  }
  const double p = validation::observed_order(h, e);
  const auto pp = validation::pairwise_orders(h, e);
  std::printf("VOF rotation: L1 errors %.3e %.3e %.3e (16, 32, 64); orders %.2f %.2f, fit %.2f\n", e[0], e[1], e[2],
              pp[0], pp[1], p);
  EXPECT_GE(p, 1.5);
}

}  // namespace
}  // namespace fsdyn::slosh
