// Liquid volume conservation of the VOF transport in cut cells (issues 5 and 6; the scheme's header is
// solvers/slosh/vof_advection.cc). Reference: the exact liquid volume of the initial state (sum of c o V),
// which the transport must keep to 1e-10 relative per step and over the run (the spec's A2 asks 1e-8 in
// every test). A rigid rotation about an axis through the centre of a sphere is tangent to its wall, so
// after one revolution the exact solution is the initial state again: the shape error is the scheme's,
// bounded by 0.05 (measured 0.023; 0.047 with the old clipping).
//
// Measured with the split sweeps and plain clipping (before the cut-cell fix), in the order of the tests:
// volume errors 4.4e-3 / 3.5e-4 / 1.5e-3 (worst steps 5.3e-4 / 1.4e-4 / 1.1e-4). In R-I1 (0.6 s) all of
// the loss was clipping in cut cells (open < 1), in all three sweep directions: 3490 over-fills removing
// 1.9e-6 m^3 and 1201 under-fills adding 5.3e-7 m^3, against ~1e-19 m^3 in full cells. A variant that
// also dropped the Weymouth-Yue c_c div u term (sweeps summing to exactly zero per cell) lost 1.9e-5 in
// the first step of the impulsive H4 spin-up, whose initial field is not discretely solenoidal (cells
// compressed by 19 %): rejected; the Weymouth-Yue form keeps full cells full there.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "solvers/slosh/pressure_solver.h"
#include "solvers/slosh/slosh_solver.h"
#include "solvers/slosh/tank/initial_state.h"
#include "tests/slosh/tank/seed_cases.h"

namespace fsdyn::slosh {
namespace {

double volume(const FlowGrid& g, const std::vector<double>& c) {
  double v = 0;
  for (std::size_t q = 0; q < c.size(); ++q) v += c[q] * g.open(q);
  return v * g.cell_volume();
}

// A sphere (R 0.0762 m, 8 cells per radius, cut cells below 1 % closed as in the tank runs) filled below a
// plane at `offset` from the centre, tilted by `tilt` from horizontal about the y axis. Offset 0 is the
// half-full sphere; its liquid and gas are point images of each other, and so, under an odd velocity
// field, are the clipping errors of the old scheme, which then cancel: the rotation test uses an offset.
struct TiltedSphere {
  TankRunSpec spec;
  SloshParams params;
  TiltedSphere(double tilt, double offset) {
    spec = seed::i1(8, 1.0);
    spec.spin_up.final_rpm = 0;
    params = make_tank_params(spec);
    params.initial_volume_fraction = half_space_liquid_fraction(
        spec.shape, *params.geometry, {std::sin(tilt), 0.0, std::cos(tilt)}, offset);
  }
};

// Rigid rotation omega about the y axis through the tank centre at the faces, made discretely
// divergence-free on the cut cells (aperture-weighted) by one projection with unit density.
std::array<std::vector<double>, 3> projected_rotation(const FlowGrid& g, double omega) {
  std::array<std::vector<double>, 3> u, t;
  for (int d = 0; d < 3; ++d) {
    u[d].assign(g.face_count(d), 0.0);
    t[d].assign(g.face_count(d), 0.0);
    for (int k = 0; k < g.fn(d, 2); ++k)
      for (int j = 0; j < g.fn(d, 1); ++j)
        for (int i = 0; i < g.fn(d, 0); ++i) {
          const std::size_t f = g.face(d, i, j, k);
          if (!g.active_face(d, f)) continue;
          const double x = d == 0 ? g.xf(0, i) : g.xc(0, i), z = d == 2 ? g.xf(2, k) : g.xc(2, k);
          u[d][f] = d == 0 ? omega * z : d == 2 ? -omega * x : 0.0;
          t[d][f] = g.aperture(d, f) * g.face_area(d) / g.h(d);
        }
  }
  PressureSolver ps(g);
  ps.set_conductances(t);
  std::vector<double> b(g.cell_count(), 0.0), p(g.cell_count(), 0.0);
  for (int k = 0; k < g.n(2); ++k)
    for (int j = 0; j < g.n(1); ++j)
      for (int i = 0; i < g.n(0); ++i)
        for (int d = 0; d < 3; ++d) {
          const std::size_t lo = g.face(d, i, j, k), hi = lo + g.face_stride(d, d);
          b[g.cell(i, j, k)] -= (g.aperture(d, hi) * u[d][hi] - g.aperture(d, lo) * u[d][lo]) * g.face_area(d);
        }
  ps.solve(b, p, 1e-13 * omega * g.cell_volume(), 500);
  for (int d = 0; d < 3; ++d)
    for (int k = 0; k < g.fn(d, 2); ++k)
      for (int j = 0; j < g.fn(d, 1); ++j)
        for (int i = 0; i < g.fn(d, 0); ++i) {
          const std::size_t f = g.face(d, i, j, k);
          if (g.active_face(d, f)) u[d][f] -= (p[g.cell(i, j, k)] - p[g.cell(i, j, k) - g.cell_stride(d)]) / g.h(d);
        }
  return u;
}

// A tilted surface carried once round by a rigid rotation: every cut cell of the wall is crossed by the
// surface twice. Volume: 1e-10 per step and over the revolution; c stays in [0, 1]; shape after one
// revolution (exact: the initial state) within the measured bound.
TEST(VofCutCellConservation, TiltedHalfSphereRotatedOnceRoundKeepsItsVolume) {
  const TiltedSphere ts(0.35, -0.2 * 0.0762);
  const FlowGrid g(*ts.params.geometry);
  std::vector<double> c = ts.params.initial_volume_fraction;
  const std::vector<double> c0 = c;
  const double omega = 2.0, period = 2 * M_PI / omega;
  const auto u = projected_rotation(g, omega);
  double umax = 0;
  for (int d = 0; d < 3; ++d)
    for (double v : u[d]) umax = std::max(umax, std::abs(v));
  const int steps = int(std::ceil(period / (0.4 * g.h(0) / umax)));
  const double dt = period / steps, v0 = volume(g, c);
  double worst_step = 0, unplaced = 0, cmin = 0, cmax = 1;
  for (int n = 0; n < steps; ++n) {
    const double vb = volume(g, c);
    unplaced += advect_volume_fraction(g, c, u, dt, n % 3);
    worst_step = std::max(worst_step, std::abs(volume(g, c) - vb) / v0);
    for (double x : c) { cmin = std::min(cmin, x); cmax = std::max(cmax, x); }
  }
  double l1 = 0;
  for (std::size_t q = 0; q < c.size(); ++q) l1 += std::abs(c[q] - c0[q]) * g.open(q) * g.cell_volume();
  const double err = std::abs(volume(g, c) - v0) / v0;
  std::printf("rotation, 8 cells/R, %d steps: volume error %.2e (worst step %.2e), unplaced %.2e m^3, "
              "c in [%.1e, 1 + %.1e], shape L1 after one revolution %.4f of the volume\n",
              steps, err, worst_step, unplaced, cmin, cmax - 1, l1 / v0);
  EXPECT_LT(err, 1e-10);
  EXPECT_LT(worst_step, 1e-10);
  EXPECT_LT(unplaced, 1e-14 * v0);  // round-off of the redistribution, not a clipped cell
  EXPECT_GE(cmin, 0.0);
  EXPECT_LE(cmax, 1.0);
  EXPECT_LT(l1 / v0, 0.05);
}

// The flow solver on a released tilted surface (water-like sloshing under gravity, 0.8 s): the solver's
// own velocity field, the surface sweeping over the cut cells at the wall.
TEST(VofCutCellConservation, ReleasedTiltedSurfaceInASphereKeepsItsVolume) {
  TiltedSphere ts(0.35, 0.0);
  ts.params.liquid = {1000, 1e-3};
  SloshSolver s(ts.params);
  const double v0 = volume(s.grid(), s.volume_fraction());
  double worst_step = 0;
  while (s.time() < 0.8 - 1e-12) {
    const double vb = volume(s.grid(), s.volume_fraction());
    ASSERT_TRUE(s.step(0.8 - s.time())) << s.failure_message();
    worst_step = std::max(worst_step, std::abs(volume(s.grid(), s.volume_fraction()) - vb) / v0);
  }
  const double err = std::abs(volume(s.grid(), s.volume_fraction()) - v0) / v0;
  std::printf("released tilted surface, 8 cells/R, %lld steps: volume error %.2e (worst step %.2e)\n",
              (long long)s.steps(), err, worst_step);
  EXPECT_LT(err, 1e-10);
  EXPECT_LT(worst_step, 1e-10);
}

// R-I1 (182.5 rpm orbital, the surface climbs to near the poles along the wall), the case that lost
// 1.5e-3 at 8 cells per radius: the first 0.6 s, the climb.
TEST(VofCutCellConservation, StrongOrbitalSpinUpRI1KeepsItsVolume) {
  SloshSolver s(make_tank_params(seed::i1(8, 0.6)));
  const double v0 = volume(s.grid(), s.volume_fraction());
  double worst_step = 0;
  while (s.time() < 0.6 - 1e-12) {
    const double vb = volume(s.grid(), s.volume_fraction());
    ASSERT_TRUE(s.step(0.6 - s.time())) << s.failure_message();
    worst_step = std::max(worst_step, std::abs(volume(s.grid(), s.volume_fraction()) - vb) / v0);
  }
  const double err = std::abs(volume(s.grid(), s.volume_fraction()) - v0) / v0;
  std::printf("R-I1, 8 cells/R, 0.6 s, %lld steps: volume error %.2e (worst step %.2e)\n",
              (long long)s.steps(), err, worst_step);
  EXPECT_LT(err, 1e-10);
  EXPECT_LT(worst_step, 1e-10);
}

}  // namespace
}  // namespace fsdyn::slosh
