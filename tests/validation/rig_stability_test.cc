// Linear stability checks, docs/reference/rigid-pendulum.md sections 6.3 (L1-L4, L6) and 6.4 (R1-R4, R6, R7).
// References: exact zero-g eigenvalues and thresholds of spec 5.5-5.6 (derived there analytically), the
// symmetric-mode quartic and the rigid-body quartic of 5.6 (evaluated independently in this file), and the
// seed's Appendix B numbers for the balance rules.
// Tolerances: eigenvalues to 1e-6 (exact zero-g modes) and 1e-4 / 1e-5 (quartic roots, limited by the
// Richardson-extrapolated Jacobian, docs/rig.md "Verdict"); the balance-rule thresholds to the seed's printed
// digits; bisected stability boundaries to 1e-3 relative. Label validation.
#include <cmath>
#include <complex>
#include <functional>

#include <gtest/gtest.h>

#include "solvers/rig/equilibrium.h"
#include "solvers/rig/stability.h"
#include "tests/rig/seed_cases.h"

namespace fsdyn::rig {
namespace {

using test::kG;

RigParams undamped(RigParams p) {
  p.damping = Damping{};
  return p;
}

// Distance from `target` to the nearest eigenvalue.
double nearest(const StabilityAnalysis& s, std::complex<double> target) {
  double d = 1e300;
  for (auto e : s.eigenvalues) d = std::min(d, std::abs(e - target));
  return d;
}

// Positive roots w of a w^4 - b w^2 + c = 0 (s = i w of a s^4 + b s^2 + c = 0).
std::pair<double, double> quartic_frequencies(double a, double b, double c) {
  const double disc = std::sqrt(b * b - 4 * a * c);
  return {std::sqrt((b - disc) / (2 * a)), std::sqrt((b + disc) / (2 * a))};
}

// L1: zero g, S1-S4: +-10.5i, +-Omega sqrt(r/l) i = 23.773i, +-Omega sqrt((r+l)/l) i = 25.989i to 1e-6.
TEST(RigLinear, L1ZeroGravityExactModes) {
  for (int k = 1; k <= 4; ++k) {
    const StabilityAnalysis s = analyze_stability(undamped(test::s_run(k, 0.0)));
    const double w = 10.5, r = 0.833, l = 0.1625;
    for (double f : {w, w * std::sqrt(r / l), w * std::sqrt((r + l) / l)}) {
      EXPECT_LT(nearest(s, {0, f}), 1e-6) << "S" << k << " w=" << f;
      EXPECT_LT(nearest(s, {0, -f}), 1e-6) << "S" << k << " w=" << f;
    }
    EXPECT_NEAR(w * std::sqrt(r / l), 23.773, 1e-3);
    EXPECT_NEAR(w * std::sqrt((r + l) / l), 25.989, 1e-3);
  }
}

// L2: zero g with c_theta = c_phi = 0.002: the Mode 2/3 pairs get real part -c/(2 m_p l^2) = -1.069769 and
// damped frequencies 23.749 and 25.967.
TEST(RigLinear, L2DampedPendulumPairs) {
  for (int k = 1; k <= 4; ++k) {
    const StabilityAnalysis s = analyze_stability(test::s_run(k, 0.0));
    const double sigma = -0.002 / (2 * 0.0354 * 0.1625 * 0.1625);
    EXPECT_NEAR(sigma, -1.069769, 1e-6);
    for (double w0 : {10.5 * std::sqrt(0.833 / 0.1625), 10.5 * std::sqrt(0.9955 / 0.1625)}) {
      const double wd = std::sqrt(w0 * w0 - sigma * sigma);
      EXPECT_LT(nearest(s, {sigma, wd}), 1e-6) << "S" << k << " w0=" << w0;
    }
    EXPECT_LT(nearest(s, {sigma, 23.749}), 1e-3);
    EXPECT_LT(nearest(s, {sigma, 25.967}), 1e-3);
  }
}

// L3: 1 g, S1-S4: the symmetric (Mode 2+3) pair solves s^4 + (k_t + k_f + 4 W^2 cos^2 d) s^2 + k_t k_f = 0:
// 22.315i and 28.588i.
TEST(RigLinear, L3SymmetricPairUnderGravity) {
  const double w = 10.5, r = 0.833, l = 0.1625, g = kG, d = droop_angle(r, l, w, g);
  const double kt = g * std::cos(d) / l - w * w * std::pow(std::cos(d), 2) + w * w * (r + l * std::sin(d)) * std::sin(d) / l;
  const double kf = g * std::cos(d) / l + w * w * r * std::sin(d) / l - w * w * std::pow(std::cos(d), 2);
  const auto [w1, w2] = quartic_frequencies(1, kt + kf + 4 * w * w * std::pow(std::cos(d), 2), kt * kf);
  EXPECT_NEAR(w1, 22.315, 1e-3);
  EXPECT_NEAR(w2, 28.588, 1e-3);
  for (int k = 1; k <= 4; ++k) {
    const StabilityAnalysis s = analyze_stability(undamped(test::s_run(k)));
    EXPECT_LT(nearest(s, {0, w1}), 1e-4) << "S" << k;
    EXPECT_LT(nearest(s, {0, w2}), 1e-4) << "S" << k;
  }
}

// L4: rigid limit (m_p = 1e-9, m_u = 1, I = (0.4, 0.3, 0.5), Omega = 10) against the rigid-body quartic
// I_x' I_y' s^4 + [I_x' k_y + I_y' k_x + (I_x' + I_y' - I_zz)^2 W^2] s^2 + k_x k_y = 0.
TEST(RigLinear, L4RigidBodyLimit) {
  struct Case { double p, g; std::complex<double> e1, e2; };
  const Case cases[] = {{-0.3, kG, {0, 2.90305}, {0, 11.68741}},
                        {0.0, 0.0, {0, 4.08248}, {0, 10.00000}},
                        {0.2, kG, {0.61607, 0}, {0, 8.55840}}};
  for (const Case& c : cases) {
    RigParams p = test::satell(1.0, 1e-9, 0.833, -0.5, 0.1625, 0.4, 0.3, 0.5, 10.0, c.g);
    p.cg_height = c.p;
    p.damping = Damping{};
    const StabilityAnalysis s = analyze_stability(p);
    EXPECT_LT(nearest(s, c.e1), 1e-5) << "p=" << c.p;
    EXPECT_LT(nearest(s, c.e2), 1e-5) << "p=" << c.p;
    // The quartic, independently.
    const double ix = 0.4 + c.p * c.p, iy = 0.3 + c.p * c.p, izz = 0.5, w = 10;
    const double kx = (izz - iy) * w * w - c.g * c.p, ky = (izz - ix) * w * w - c.g * c.p;
    const double b = ix * ky + iy * kx + std::pow(ix + iy - izz, 2) * w * w, cc = kx * ky, a = ix * iy;
    // roots in s^2: a z^2 + b z + cc = 0
    const std::complex<double> disc = std::sqrt(std::complex<double>(b * b - 4 * a * cc));
    for (std::complex<double> z : {(-b + disc) / (2 * a), (-b - disc) / (2 * a)}) {
      const std::complex<double> root = std::sqrt(z);
      EXPECT_LT(std::min(nearest(s, root), nearest(s, -root)), 1e-5) << "p=" << c.p;
    }
  }
}

// L6: Hessian of the effective potential in 1 g: index 1 for S1, 2 for 3S, 0 for S2, S3, S4, 1S; S3's
// smallest eigenvalue positive but below 1e-3 (zero g: 0.056).
TEST(RigLinear, L6HessianIndex) {
  EXPECT_EQ(analyze_stability(test::s_run(1)).hessian_index, 1);
  EXPECT_EQ(analyze_stability(test::s_run(1)).hessian_class, HessianClass::kOddIndex);
  for (int k : {2, 3, 4}) EXPECT_EQ(analyze_stability(test::s_run(k)).hessian_index, 0) << "S" << k;
  EXPECT_EQ(analyze_stability(test::cams_run(false)).hessian_index, 0);
  const StabilityAnalysis s3s = analyze_stability(test::cams_run(true));
  EXPECT_EQ(s3s.hessian_index, 2);
  EXPECT_EQ(s3s.hessian_class, HessianClass::kEvenIndex);
  const StabilityAnalysis s3 = analyze_stability(test::s_run(3));
  EXPECT_GT(s3.hessian_eigenvalues[0], 0);
  EXPECT_LT(s3.hessian_eigenvalues[0], 1e-3);
  EXPECT_NEAR(analyze_stability(test::s_run(3, 0.0)).hessian_eigenvalues[0], 0.056, 1e-3);
  // Smallest eigenvalues listed by the spec (5.6): S2 0.457, S4 0.501, S3 1.9e-4, 1S 9.04; 3S -154.6, -152.5.
  EXPECT_NEAR(analyze_stability(test::s_run(2)).hessian_eigenvalues[0], 0.457, 1e-3);
  EXPECT_NEAR(analyze_stability(test::s_run(4)).hessian_eigenvalues[0], 0.501, 1e-3);
  EXPECT_NEAR(s3.hessian_eigenvalues[0], 1.9e-4, 0.1e-4);
  EXPECT_NEAR(analyze_stability(test::cams_run(false)).hessian_eigenvalues[0], 9.04, 1e-2);
  EXPECT_NEAR(s3s.hessian_eigenvalues[0], -154.6, 0.1);
  EXPECT_NEAR(s3s.hessian_eigenvalues[1], -152.5, 0.1);
}

// R1: the seed's rules with its tabulated steady-state inertias: Eq. 15 threshold 0.01145; Eq. 11 0.00806
// (S1), 0.00660 (S2), 0.00272 (S3/S4); S1 and S3 fail, S2 and S4 pass.
TEST(RigRules, R1SeedBalanceRules) {
  const BalanceRules s1 = seed_balance_rules(0.516, 0.374, 0.518, 0.0354, 0.1625, 0.833, -0.7705, 0.7254 + 0.0708);
  const BalanceRules s2 = seed_balance_rules(0.487, 0.345, 0.517, 0.0354, 0.1625, 0.833, -0.6973, 0.6924 + 0.0708);
  const BalanceRules s3 = seed_balance_rules(0.219, 0.388, 0.389, 0.0354, 0.1625, 0.833, -0.4484, 0.5701 + 0.0708);
  const BalanceRules s4 = seed_balance_rules(0.219, 0.378, 0.389, 0.0354, 0.1625, 0.833, -0.4484, 0.5701 + 0.0708);
  for (const auto* b : {&s1, &s2, &s3, &s4}) EXPECT_NEAR(b->eq15_threshold, 0.01145, 1e-5);
  EXPECT_NEAR(s1.eq11_threshold, 0.00806, 1e-5);
  EXPECT_NEAR(s2.eq11_threshold, 0.00660, 1e-5);
  EXPECT_NEAR(s3.eq11_threshold, 0.00272, 1e-5);
  EXPECT_FALSE(s1.eq15_pass());
  EXPECT_TRUE(s1.eq11_pass());
  EXPECT_TRUE(s2.eq15_pass() && s2.eq11_pass());
  EXPECT_FALSE(s3.eq11_pass());
  EXPECT_TRUE(s3.eq15_pass());
  EXPECT_TRUE(s4.eq15_pass() && s4.eq11_pass());
}

// R2: the composite-inertia calculator reproduces the seed's steady-state columns within 0.0015 slug ft^2.
TEST(RigRules, R2CompositeInertiaMatchesSeedTables) {
  const double ref[4][3] = {{0.516, 0.374, 0.518}, {0.487, 0.345, 0.517}, {0.219, 0.388, 0.389}, {0.219, 0.378, 0.389}};
  for (int k = 1; k <= 4; ++k) {
    const Vec3 c = analyze_stability(test::s_run(k)).composite_inertia;
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(c[i], ref[k - 1][i], 1.5e-3) << "S" << k << " axis " << i;
  }
  EXPECT_NEAR(test::s_run(1).cg_height, 0.079691, 1e-6);
  EXPECT_NEAR(test::s_run(3).cg_height, 0.061398, 1e-6);
}

// Bisection on a monotone predicate over [lo, hi] (unstable at lo or hi, see callers).
double bisect(double lo, double hi, const std::function<bool(double)>& unstable_at) {
  const bool ulo = unstable_at(lo);
  for (int i = 0; i < 40; ++i) {
    const double mid = 0.5 * (lo + hi);
    (unstable_at(mid) == ulo ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// R3/R4: zero g, c = 0: the divergence boundary found on the full model's eigenvalues lies at the exact
// thresholds of spec 5.5: Mode 1 I_z - I_y = 2 m_p l cg^2 / r = 0.002777 (S3, vary I_yy), Mode 4
// I_z - I_x = 2 m_p l (r + l) = 0.011453 (S1, vary I_xx).
TEST(RigRules, R3R4ZeroGravityBoundaries) {
  RigParams s3 = undamped(test::s_run(3, 0.0));
  const double iyy = bisect(0.28, 0.32, [&](double v) {
    RigParams p = s3;
    p.i_yy = v;
    return analyze_stability(p).max_real_part > 1e-7;
  });
  s3.i_yy = iyy;
  const StabilityAnalysis a3 = analyze_stability(s3);
  const double dz_y = a3.composite_inertia_zero_g.z() - a3.composite_inertia_zero_g.y();
  EXPECT_NEAR(dz_y, 0.002777, 1e-3 * 0.002777);
  EXPECT_NEAR(a3.mode1_threshold, 0.002777, 1e-6);
  EXPECT_NEAR(a3.mode1_margin, 0, 1e-3 * 0.002777);

  RigParams s1 = undamped(test::s_run(1, 0.0));
  const double ixx = bisect(0.40, 0.50, [&](double v) {
    RigParams p = s1;
    p.i_xx = v;
    return analyze_stability(p).max_real_part > 1e-7;
  });
  s1.i_xx = ixx;
  const StabilityAnalysis a1 = analyze_stability(s1);
  const double dz_x = a1.composite_inertia_zero_g.z() - a1.composite_inertia_zero_g.x();
  EXPECT_NEAR(dz_x, 0.011453, 1e-3 * 0.011453);
  EXPECT_NEAR(a1.mode4_threshold, 0.011453, 1e-6);
}

// R6: 1 g boundaries: S1 geometry at 1-g composite I_z - I_x = 0.00723 (I_xx = 0.45819); S3 geometry at
// I_yy = 0.300002 (+-1e-5).
TEST(RigRules, R6GravityBoundaries) {
  RigParams s1 = undamped(test::s_run(1));
  const double ixx = bisect(0.40, 0.464, [&](double v) {
    RigParams p = s1;
    p.i_xx = v;
    return analyze_stability(p).hessian_index % 2 == 1;
  });
  EXPECT_NEAR(ixx, 0.45819, 1e-5);
  s1.i_xx = ixx;
  const Vec3 c = analyze_stability(s1).composite_inertia;
  EXPECT_NEAR(c.z() - c.x(), 0.00723, 1e-5);

  RigParams s3 = undamped(test::s_run(3));
  const double iyy = bisect(0.295, 0.305, [&](double v) {
    RigParams p = s3;
    p.i_yy = v;
    return analyze_stability(p).hessian_index % 2 == 1;
  });
  EXPECT_NEAR(iyy, 0.300002, 1e-5);
}

// R7: minimum- vs maximum-axis with any c > 0: 3S and 1E unstable; 1S and 2E all Re < 0 in 1 g (in zero g
// only the neutral +-i Omega pair at Re = 0); with c = 0 all |Re| < 1e-8.
TEST(RigRules, R7MaximumAxisRule) {
  const RigParams c3s = test::cams_run(true), c1s = test::cams_run(false);
  const RigParams e1 = test::experiment_run(false), e2 = test::experiment_run(true);
  EXPECT_GT(analyze_stability(c3s).max_real_part, 1e-6);
  EXPECT_EQ(analyze_stability(c3s).verdict, Verdict::kUnstable);
  EXPECT_GT(analyze_stability(e1).max_real_part, 1e-6);
  for (const RigParams* p : {&c1s, &e2}) {
    const StabilityAnalysis s = analyze_stability(*p);
    EXPECT_LT(s.max_real_part, -1e-6);
    EXPECT_EQ(s.verdict, Verdict::kAsymptoticallyStable);
    RigParams z = *p;
    z.gravity = 0;
    const StabilityAnalysis sz = analyze_stability(z);
    EXPECT_NEAR(sz.max_real_part, 0, 1e-8);
    EXPECT_EQ(sz.verdict, Verdict::kMarginallyStable);
    EXPECT_LT(nearest(sz, {0, z.spin.rate}), 1e-6);
    // Every other eigenvalue is strictly damped.
    int neutral = 0;
    for (auto e : sz.eigenvalues) if (e.real() > -1e-6) ++neutral;
    EXPECT_EQ(neutral, 2);
  }
  for (const RigParams* p : {&c1s, &c3s, &e1, &e2}) {
    const StabilityAnalysis s = analyze_stability(undamped(*p));
    for (auto e : s.eigenvalues) EXPECT_LT(std::abs(e.real()), 1e-8);
  }
}

// The printed Eq. 18 potential turns S3 into a clean divergence, +0.747 1/s (spec 5.5).
TEST(RigLinear, SeedPrintedPotentialS3Diverges) {
  RigParams p = test::s_run(3);
  p.seed_printed_potential = true;
  EXPECT_NEAR(analyze_stability(p).max_real_part, 0.747, 1e-3);
}

}  // namespace
}  // namespace fsdyn::rig
