// Surface tension (issue 5; surface_tension.h): height-function curvature of exact circles and spheres,
// the Laplace pressure jump and spurious currents of static drops, and the capillary-wave frequency.
#include "solvers/slosh/surface_tension.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "solvers/slosh/slosh_solver.h"
#include "tests/slosh/exact_fractions.h"

namespace fsdyn::slosh {
namespace {

GridBox unit_box(int n, int nz = 1) {
  GridBox b;
  b.nx = b.ny = n;
  b.nz = nz;
  b.dx = b.dy = 1.0 / n;
  b.dz = nz > 1 ? 1.0 / n : 1;
  return b;
}

struct CurvatureError {
  double l2 = 0, linf = 0;  // relative to the exact curvature, over the cells with 0 < c < 1
  double height_share = 0;  // share of those cells whose curvature came from height functions
};

CurvatureError curvature_error(const FlowGrid& g, const std::vector<double>& c, double exact) {
  const CurvatureField k = interface_curvature(g, c);
  CurvatureError e;
  int n = 0, nh = 0;
  for (std::size_t q = 0; q < c.size(); ++q) {
    if (!(c[q] > 1e-6 && c[q] < 1 - 1e-6)) continue;
    const double r = k.kappa[q] / exact - 1;
    e.l2 += r * r;
    e.linf = std::max(e.linf, std::abs(r));
    ++n;
    if (k.source[q] == CurvatureSource::kHeight) ++nh;
  }
  e.l2 = std::sqrt(e.l2 / n);
  e.height_share = double(nh) / n;
  return e;
}

// Height-function curvature of a circle from exact fractions: second order (Cummins, Francois & Kothe 2005
// show second-order convergence of HF curvature: the L2 error falls by ~4 per grid doubling). R/h = 6, 12, 24; the
// centre is off the grid lines so that every kind of cut occurs.
TEST(SurfaceTension, HeightFunctionCurvatureOfACircleConverges) {
  const double R = 0.3, xc = 0.5 + 0.0131, yc = 0.5 + 0.0077;
  CurvatureError e[3];
  for (int l = 0; l < 3; ++l) {
    const int n = 20 << l;
    FlowGrid g(make_box_geometry(unit_box(n)));
    e[l] = curvature_error(g, testing::disc_fractions(g, xc, yc, R), 1 / R);
    std::printf("circle R/h = %4.1f: kappa L2 error %.2e, Linf %.2e, %.0f %% from heights\n", R * n, e[l].l2, e[l].linf,
                100 * e[l].height_share);
  }
  EXPECT_LT(e[1].l2, 0.01);
  EXPECT_LT(e[2].l2, 0.003);
  EXPECT_GT(e[0].l2 / e[1].l2, 2.5);  // ~4 expected for second order
  EXPECT_GT(e[1].l2 / e[2].l2, 2.5);
  EXPECT_EQ(e[2].height_share, 1.0);
}

// The same for a sphere (kappa = 2/R), R/h = 6 and 12.
TEST(SurfaceTension, HeightFunctionCurvatureOfASphere) {
  const double R = 0.3;
  const Vec3 xc{0.5 + 0.0131, 0.5 + 0.0077, 0.5 - 0.0049};
  CurvatureError e[2];
  for (int l = 0; l < 2; ++l) {
    const int n = 20 << l;
    FlowGrid g(make_box_geometry(unit_box(n, n)));
    e[l] = curvature_error(g, testing::ball_fractions(g, xc, R), 2 / R);
    std::printf("sphere R/h = %4.1f: kappa L2 error %.2e, Linf %.2e, %.0f %% from heights\n", R * n, e[l].l2, e[l].linf,
                100 * e[l].height_share);
  }
  EXPECT_LT(e[1].l2, 0.02);
  EXPECT_GT(e[0].l2 / e[1].l2, 2.0);
}

// Static 2D drop (the stationary-droplet test of Popinet, J. Comput. Phys. 228 (2009) 5838, and of
// Francois et al. 2006): D = 0.4 in a unit box, sigma = 1, rho = 1 both phases, Laplace number La = sigma rho D / mu^2
// = 12000, no gravity.
SloshParams static_drop(int n, double rho_gas, bool three_d = false) {
  SloshParams p;
  p.box = unit_box(n, three_d ? n : 1);
  const double D = 0.4, sigma = 1, la = 12000;
  const double mu = std::sqrt(sigma * 1 * D / la);
  p.liquid = {1, mu};
  p.gas = {rho_gas, mu * rho_gas};
  p.surface_tension = sigma;
  p.motion.gravity = {0, 0, 0};
  p.threads = 1;
  p.max_dt = 1;
  const double R = D / 2;
  FlowGrid g(make_box_geometry(p.box));
  const Vec3 c{0.5 + 0.0131, 0.5 + 0.0077, three_d ? 0.5 - 0.0049 : 0.0};
  p.initial_volume_fraction = three_d ? testing::ball_fractions(g, c, R) : testing::disc_fractions(g, c[0], c[1], R);
  return p;
}

struct DropResult {
  double dp = 0;      // mean p inside r < R - 2h minus mean p outside r > R + 2h
  double max_ca = 0;  // max over the run of max|u| mu / sigma
  double volume_error = 0;
};

DropResult run_drop(const SloshParams& p, double t_end) {
  SloshSolver s(p);
  DropResult r;
  const double R = 0.2, h = p.box.dx, sigma = p.surface_tension, mu = p.liquid.viscosity;
  const Vec3 xc{0.5 + 0.0131, 0.5 + 0.0077, p.box.nz > 1 ? 0.5 - 0.0049 : 0.0};
  while (s.time() < t_end - 1e-12) {
    EXPECT_TRUE(s.step(t_end - s.time())) << s.failure_message();
    r.max_ca = std::max(r.max_ca, s.diagnostics().max_speed * mu / sigma);
  }
  const auto pr = s.pressure();
  const auto& g = s.grid();
  double pin = 0, pout = 0;
  int nin = 0, nout = 0;
  for (int k = 0; k < g.n(2); ++k)
    for (int j = 0; j < g.n(1); ++j)
      for (int i = 0; i < g.n(0); ++i) {
        const double dx = g.xc(0, i) - xc[0], dy = g.xc(1, j) - xc[1], dz = g.dim() == 3 ? g.xc(2, k) - xc[2] : 0;
        const double rr = std::sqrt(dx * dx + dy * dy + dz * dz);
        const std::size_t q = g.cell(i, j, k);
        if (rr < R - 2 * h) {
          pin += pr[q];
          ++nin;
        }
        if (rr > R + 2 * h) {
          pout += pr[q];
          ++nout;
        }
      }
  r.dp = pin / nin - pout / nout;
  r.volume_error = s.diagnostics().volume_error;
  return r;
}

// With the exact curvature the balanced-force discretisation holds the drop in exact discrete equilibrium
// (Francois et al. 2006: spurious currents at round-off with the exact curvature): the pressure
// jump is sigma / R to the solver tolerance and the velocity stays at round-off, also at a 1000:1 density
// ratio.
TEST(SurfaceTension, StaticDropWithExactCurvatureIsInBalance) {
  for (double rho_gas : {1.0, 1e-3}) {
    SloshParams p = static_drop(32, rho_gas);
    p.prescribed_curvature = [](const Vec3&) { return 1 / 0.2; };
    const DropResult r = run_drop(p, 0.1);
    std::printf("static drop, exact kappa, rho ratio %g: dp %.10f (sigma/R = 5), max Ca %.2e\n", 1 / rho_gas, r.dp,
                r.max_ca);
    EXPECT_NEAR(r.dp, 5.0, 5e-6);
    EXPECT_LT(r.max_ca, 1e-10);
    EXPECT_LT(std::abs(r.volume_error), 1e-8);
  }
}

// Height-function curvature: Laplace jump sigma / R within 2 % on D/h = 12.8 (measured 1.3 %); spurious
// currents max Ca <= 2e-4 over two capillary times (measured 3.4e-5 at density ratio 1, 8.0e-5 at 1000).
// The Ca bound is this scheme's measured figure with a 2.5x margin, not a published value: with the HF
// curvature the currents are set by the curvature error (second order, HeightFunctionCurvature tests),
// with the exact curvature they vanish (StaticDropWithExactCurvatureIsInBalance).
TEST(SurfaceTension, StaticDropLaplaceJumpAndSpuriousCurrents2D) {
  const double t_sigma = std::sqrt(0.4 * 0.4 * 0.4 / 1.0);  // capillary time sqrt(rho D^3 / sigma)
  for (double rho_gas : {1.0, 1e-3}) {
    const DropResult r = run_drop(static_drop(32, rho_gas), 2 * t_sigma);
    std::printf(
        "static drop 2D, HF kappa, rho ratio %g, D/h 12.8, t = 2 T_sigma: dp %.5f (5), error %.2f %%, max Ca %.2e\n",
        1 / rho_gas, r.dp, 100 * (r.dp / 5 - 1), r.max_ca);
    EXPECT_NEAR(r.dp, 5.0, 0.02 * 5.0);
    EXPECT_LT(r.max_ca, 2e-4);
    EXPECT_LT(std::abs(r.volume_error), 1e-8);
  }
}

// 3D drop: jump 2 sigma / R = 10 within 4 % on D/h = 8.
TEST(SurfaceTension, StaticDropLaplaceJump3D) {
  const DropResult r = run_drop(static_drop(20, 1.0, true), 0.05);
  std::printf("static drop 3D, HF kappa, D/h 8: dp %.4f (10), error %.2f %%, max Ca %.2e\n", r.dp,
              100 * (r.dp / 10 - 1), r.max_ca);
  EXPECT_NEAR(r.dp, 10.0, 0.04 * 10.0);
  EXPECT_LT(std::abs(r.volume_error), 1e-8);
}

// Capillary standing wave without gravity: water/air, half wavelength L = 1 cm across a box of free-slip
// walls, depth L on each side, amplitude 0.05 L, 32 x 64 cells. Inviscid linear theory of capillary waves
// at the surface between two fluids (Lamb, Hydrodynamics; finite depths h1 = h2 = L):
// omega^2 = sigma k^3 / (rho_l coth(k h1) + rho_g coth(k h2)),
// k = pi / L. Viscous damping 2 nu k^2 = 0.2 1/s shifts omega by ~1e-5 relative (neglected).
TEST(SurfaceTension, CapillaryWaveFrequency) {
  const double L = 0.01, sigma = 0.07, a0 = 0.05 * L;
  const int nx = 32, ny = 64;
  SloshParams p;
  p.box.nx = nx;
  p.box.ny = ny;
  p.box.nz = 1;
  p.box.dx = p.box.dy = L / nx;
  p.box.dz = 1;
  p.liquid = {998, 1e-3};
  p.gas = {1.2, 1.8e-5};
  p.surface_tension = sigma;
  p.motion.gravity = {0, 0, 0};
  for (auto& w : p.walls) w.no_slip = false;
  p.fill.kind = Fill::Kind::kLevel;
  p.fill.level = L;
  p.fill.wave_amplitude = a0;
  p.fill.wave_mode = 1;
  p.threads = 1;
  const double k = M_PI / L, coth = 1 / std::tanh(k * L);
  const double omega = std::sqrt(sigma * k * k * k / (998 * coth + 1.2 * coth)), period = 2 * M_PI / omega;
  SloshSolver s(p);
  // Mode-1 amplitude: projection of the column heights on cos(pi x / L).
  auto amplitude = [&] {
    double a = 0;
    for (int i = 0; i < nx; ++i) {
      const double x = (i + 0.5) * p.box.dx;
      a += (s.surface_height(x, 0) - L) * std::cos(M_PI * x / L);
    }
    return 2 * a / nx;
  };
  std::vector<double> crossings;
  double t_prev = 0, a_prev = amplitude();
  while (s.time() < 1.3 * period) {
    ASSERT_TRUE(s.step(1)) << s.failure_message();
    const double a = amplitude();
    if ((a_prev > 0) != (a > 0)) crossings.push_back(t_prev + (s.time() - t_prev) * a_prev / (a_prev - a));
    t_prev = s.time();
    a_prev = a;
  }
  ASSERT_GE(crossings.size(), 2u);
  const double measured =
      crossings[1] - crossings[0] + (crossings.size() > 2 ? crossings[2] - crossings[1] : crossings[1] - crossings[0]);
  std::printf("capillary wave: period %.5f s, theory %.5f s (%+.2f %%), %zu steps, volume error %.1e\n", measured,
              period, 100 * (measured / period - 1), std::size_t(s.steps()), s.diagnostics().volume_error);
  EXPECT_NEAR(measured, period, 0.03 * period);
  EXPECT_LT(std::abs(s.diagnostics().volume_error), 1e-8);
}

}  // namespace
}  // namespace fsdyn::slosh
