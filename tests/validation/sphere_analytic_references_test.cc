// Analytic references of the tank part against the spec's derived values and independent formulations.
//  - SteadyParaboloid vs spec 6.1's table [D] (computed there with g = 9.81, Simpson in z and bisection):
//    c and the wall heights to 2e-4 (the table's rounding is 1e-4 / 1e-5).
//  - Its liquid volume vs an independent cut-cell integration of {inside sphere, z < z_s} (different method).
//  - Zero-g interface radius vs spec 6.2 (0.6083) and the sphere-cylinder volume formula.
//  - Half-sphere sloshing eigenvalue vs McIver (1989, J. Fluid Mech. 201, 243-257, table 2: 1.5602 for the
//    half-full sphere) and vs the spec's 1.565 [R] (from NASTRAN demo 3-3-1 frequencies); see
//    docs/slosh_tanks.md for which is right.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "solvers/slosh/tank/sphere_sloshing_modes.h"
#include "solvers/slosh/tank/steady_paraboloid.h"

namespace fsdyn::slosh {
namespace {
constexpr double kPi = std::numbers::pi;

struct Row { const char* name; double a2, arm, c, h_in, h_out; };
// spec 6.1 table: Omega^2 R / g (= 2a), d*, c, h_in / R, h_out / R.
const Row kRows[] = {
    {"H1", 0.25756, 0, -0.06430, 0.0640, 0.0640},
    {"H5", 0.06439, 2.000, -0.14474, -0.1121, 0.1430},
    {"I1", 2.8382, 1.9291, -5.6494, -0.9930, 0.9729},
    {"I1 d=24.7", 1.00527, 3.2415, -5.4179, -0.9643, 0.9483},
    {"I2", 0.07455, 3.3738, -0.44237, -0.2277, 0.2596},
    {"I3", 0.29820, 3.3738, -1.75297, -0.6990, 0.7174},
};

TEST(SteadyParaboloid, ReproducesSpecTable61) {
  for (const Row& r : kRows) {
    const SteadyParaboloid s(0.5 * r.a2, r.arm, 0.5);
    std::printf("%-10s c %.5f (spec %.5f)  h_in %.4f (%.4f)  h_out %.4f (%.4f)\n", r.name, s.c(), r.c,
                s.wall_height(0), r.h_in, s.wall_height(kPi), r.h_out);
    // The table's inputs are rounded to 5 significant digits: allow 3e-4 on c (I1: |c| ~ 5.6, rel. 5e-5).
    EXPECT_NEAR(s.c(), r.c, 3e-4 * std::max(1.0, std::abs(r.c))) << r.name;
    EXPECT_NEAR(s.wall_height(0), r.h_in, 2e-4) << r.name;
    EXPECT_NEAR(s.wall_height(kPi), r.h_out, 2e-4) << r.name;
  }
}

TEST(SteadyParaboloid, RigCasesFromDimensionalData) {
  // H5: 30 rpm, R 6.4 cm, d 12.8 cm, g 9.81 -> Omega^2 R / g = 0.06439.
  const double omega = 30 * 2 * kPi / 60;
  const auto s = SteadyParaboloid::from_rig(omega, 0.064, 0.128, 9.81);
  EXPECT_NEAR(2 * s.a(), 0.06439, 1e-5);
  EXPECT_NEAR(s.wall_height(kPi), 0.1430, 2e-4);
  // Axisymmetric case: same height at every azimuth, small-a limit c ~ -a/2.
  const SteadyParaboloid h1(0.5 * 0.25756, 0);
  EXPECT_NEAR(h1.wall_height(0.3), h1.wall_height(2.1), 1e-9);
  const SteadyParaboloid tiny(1e-4, 0);
  EXPECT_NEAR(tiny.c(), -0.5e-4, 1e-7);
}

TEST(SteadyParaboloid, VolumeAgreesWithDirectIntegration) {
  // Independent check of V(c): midpoint integration of the liquid column length over the equatorial disc,
  // length = clamp(z_s, -w, w) + w with w = sqrt(1 - rho^2). 1200^2 points: error ~1e-5.
  for (const Row& r : {kRows[1], kRows[2], kRows[5]}) {
    const SteadyParaboloid s(0.5 * r.a2, r.arm, 0.5);
    const int n = 1200;
    double v = 0;
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        const double x = -1 + (i + 0.5) * 2.0 / n, y = -1 + (j + 0.5) * 2.0 / n;
        const double q = 1 - x * x - y * y;
        if (q <= 0) continue;
        const double w = std::sqrt(q);
        v += std::clamp(s.height(x, y), -w, w) + w;
      }
    v *= 4.0 / (double(n) * n);
    EXPECT_NEAR(v / (4.0 / 3.0 * kPi), 0.5, 2e-4) << r.name;
  }
}

TEST(ZeroGravity, InterfaceRadius) {
  EXPECT_NEAR(zero_gravity_interface_radius(0.5), 0.6083, 5e-5);
  // Liquid outside the cylinder: sphere volume minus the cylinder-sphere intersection
  // 4/3 pi [1 - (1 - r^2)^(3/2)] must be f * 4/3 pi.
  for (double f : {0.2, 0.5, 0.8}) {
    const double r = zero_gravity_interface_radius(f);
    EXPECT_NEAR(1 - (1 - std::pow(1 - r * r, 1.5)), f, 1e-12);
  }
}

TEST(SphereSloshing, HalfFullFirstModeMatchesMcIver) {
  const auto l24 = half_sphere_sloshing_eigenvalues(1, 3, 24);
  const auto l48 = half_sphere_sloshing_eigenvalues(1, 3, 48);
  const auto l64 = half_sphere_sloshing_eigenvalues(1, 3, 64);
  std::printf("lambda_1..3 (48 terms): %.5f %.5f %.5f; 24 terms %.5f; 64 terms %.5f\n", l48[0], l48[1], l48[2],
              l24[0], l64[0]);
  // Ritz values decrease with the basis and have converged.
  EXPECT_LE(l48[0], l24[0] + 1e-9);
  EXPECT_NEAR(l24[0], l64[0], 1e-5);
  EXPECT_NEAR(l48[2], l64[2], 1e-4);
  // McIver 1989 (half-full sphere): 1.5602. The spec's 1.565 [R] is 0.3 % higher (see docs).
  EXPECT_NEAR(l64[0], 1.5602, 1e-4);
  // Higher modes: the spec's 5.34 and 8.66 [R] come from a finite-element demonstration (NASTRAN 3-3-1),
  // whose frequencies are upper bounds; ours lie below them, within 2.5 %.
  EXPECT_LT(l64[1], 5.34);
  EXPECT_NEAR(l64[1], 5.34, 0.025 * 5.34);
  EXPECT_LT(l64[2], 8.66);
  EXPECT_NEAR(l64[2], 8.66, 0.025 * 8.66);
}

}  // namespace
}  // namespace fsdyn::slosh
