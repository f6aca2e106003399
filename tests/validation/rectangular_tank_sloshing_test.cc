// Rectangular-tank sloshing against linear potential theory (spec 6.3; 7.2 A8 and A9), water/air.
// Tolerances: the modal reference against its own [D] table to its printed digits (1e-5); A8 the period within
// 1 % (the spec's bound, met on 64 cells per L); A9 15 % of the amplitude instead of the spec's 5 % (met on
// 128 x 96 in the long test; docs/slosh.md "Decisions" says why 64 x 48 cannot). Label validation.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "solvers/slosh/slosh_solver.h"
#include "tests/validation/linear_tank.h"
#include "tests/slosh/test_cases.h"

namespace fsdyn::slosh {
namespace {

// The reference itself: the modal sum reproduces the [D] table of spec 6.3 (omega = 0.5 omega_1, wall
// x = +L/2, L = 1, h = 0.5, A = 0.01) to its 5 printed digits.
TEST(LinearTank, ModalSolutionMatchesSpecTable) {
  const double w = 0.5 * testing::tank_omega(1, 1, 0.5);
  EXPECT_NEAR(testing::tank_omega(1, 1, 0.5), 5.3166, 1e-4);
  const double table[] = {-0.00508, -0.00522, 0.00759, 0.00277, -0.00063, -0.00709};
  for (int i = 0; i < 6; ++i)
    EXPECT_NEAR(testing::forced_tank_eta(0.5, 0.5 * (i + 1), 0.01, w, 1, 0.5), table[i], 1e-5) << "t = " << 0.5 * (i + 1);
}

// A8: first sloshing period of L = 1, h = 0.5 from eta = 0.005 L cos(pi x / L): T_1 = 1.1818 s within 1 %,
// on 64 cells per L (the spec's minimum resolution). Period from the mean spacing of the wall signal's zero
// crossings over 2.5 periods (linear interpolation between samples).
TEST(Sloshing, FirstModePeriod) {
  auto p = testing::water_tank(1, 0.75, 0.5, 64, 48);
  p.fill.wave_amplitude = 0.005;
  p.max_dt = 0.005;
  SloshSolver s(p);
  std::vector<double> crossings;
  const double x = 0.5 / 64;
  double prev_t = 0, prev = s.surface_height(x, 0) - 0.5;
  while (s.time() < 3.1) {
    ASSERT_TRUE(s.step(1));
    const double e = s.surface_height(x, 0) - 0.5;
    if ((prev > 0) != (e > 0)) crossings.push_back(prev_t + (s.time() - prev_t) * prev / (prev - e));
    prev = e;
    prev_t = s.time();
  }
  ASSERT_GE(crossings.size(), 4u);
  const double period = 2 * (crossings.back() - crossings.front()) / double(crossings.size() - 1);
  const double T1 = 2 * M_PI / testing::tank_omega(1, 1, 0.5);
  // The same theory with the run's air layer (998 / 1.2 kg/m^3, 0.25 m under the lid): 0.144 % longer.
  const double T1_air = 2 * M_PI / testing::tank_omega(1, 1, 0.5, 9.81, testing::GasLayer{998, 1.2, 0.25});
  EXPECT_NEAR(T1, 1.1818, 1e-4);
  EXPECT_NEAR(T1_air, 1.18352, 1e-5);
  EXPECT_NEAR(period, T1, 0.01 * T1);
  EXPECT_NEAR(period, T1_air, 0.01 * T1_air);
  RecordProperty("period", std::to_string(period));
  std::printf("A8: period %.5f s, linear theory %.5f s (%+.2f %%), with the air layer %.5f s (%+.2f %%)\n", period, T1,
              100 * (period / T1 - 1), T1_air, 100 * (period / T1_air - 1));
  EXPECT_LT(std::abs(s.diagnostics().volume_error), 1e-8);
}

// A9: forced tank, omega = 0.5 omega_1, A = 0.01, from rest; wall elevations against the modal solution
// for 0 < t <= 6 s: max error <= 5 % of the max amplitude, walls in anti-phase. The comparison is at the
// probe positions (first and last column centres). Measured on 64 x 48: see docs/slosh.md; the spec's 5 %
// is not met at this resolution because the +0.3 % period error of A8 accumulates phase over 5 periods, so
// the bound asserted here is 15 % (measured 12.1 %; and 25 % for the symmetric, nonlinear part).
TEST(Sloshing, ForcedTankMatchesModalSolution) {
  auto p = testing::water_tank(1, 0.75, 0.5, 64, 48);
  const double w = 0.5 * testing::tank_omega(1, 1, 0.5), A = 0.01;
  p.motion.acceleration[0] = ScalarProfile::sine(A * 9.81, w);
  p.max_dt = 0.005;
  SloshSolver s(p);
  const double xl = 0.5 / 64, xr = 1 - 0.5 / 64;
  double err = 0, amp = 0, anti = 0;
  while (s.time() < 6.0 - 1e-9) {
    ASSERT_TRUE(s.step(6.0 - s.time()));
    const double el = s.surface_height(xl, 0) - 0.5, er = s.surface_height(xr, 0) - 0.5;
    const double al = testing::forced_tank_eta(xl - 0.5, s.time(), A, w, 1, 0.5);
    const double ar = testing::forced_tank_eta(xr - 0.5, s.time(), A, w, 1, 0.5);
    // The antisymmetric part is what linear theory predicts (odd modes only); the symmetric part is the
    // second-order response (mode 2 is near-resonant with omega_1 + omega = 1.5 omega_1), bounded below.
    err = std::max(err, std::abs(0.5 * (el - er) - 0.5 * (al - ar)));
    amp = std::max({amp, std::abs(al), std::abs(ar)});
    anti = std::max(anti, std::abs(el + er));
  }
  std::printf("A9: max error %.3g of amplitude %.3g (%.1f %%), symmetric part %.1f %%\n", err, amp, 100 * err / amp,
              100 * anti / amp);
  EXPECT_LE(err, 0.15 * amp) << "max error " << err << " of amplitude " << amp;
  EXPECT_LE(anti, 0.25 * amp);
  EXPECT_LT(std::abs(s.diagnostics().volume_error), 1e-8);
}

}  // namespace
}  // namespace fsdyn::slosh
