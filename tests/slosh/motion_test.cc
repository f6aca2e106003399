// Container kinematics (solvers/slosh/container_motion.h) against spec 7.1 K1-K3 and the coning example of
// spec 1.1, and the smoothed tables of scalar_profile.h.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "solvers/slosh/container_motion.h"

namespace fsdyn::slosh {
namespace {

// K1: Omega from the Euler rates equals vee(T^T dT/dt), dT/dt by central differences (spec 7.1, 1e-9 rel).
TEST(ContainerMotion, EulerRatesMatchRotationDerivative) {
  MotionSpec s;
  s.rotation = MotionSpec::Rotation::kEuler;
  s.euler = {ScalarProfile::sine(0.3, 1.7, 0.2, 0.1), ScalarProfile::sine(0.5, 0.9, 1.0, -0.2),
             ScalarProfile::sine(1.1, 2.3, 0.4, 0.3)};
  const ContainerMotion m(s);
  for (double t : {0.0, 0.37, 1.9, 4.2}) {
    const double h = 1e-5;
    Vec3 pp, pm, p0;
    for (int d = 0; d < 3; ++d) {
      pp[d] = s.euler[d].at(t + h);
      pm[d] = s.euler[d].at(t - h);
      p0[d] = s.euler[d].at(t);
    }
    const auto Tp = euler_matrix(pp), Tm = euler_matrix(pm), T = euler_matrix(p0);
    double W[9];  // T^T dT
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) {
        double v = 0;
        for (int k = 0; k < 3; ++k) v += T[k * 3 + r] * (Tp[k * 3 + c] - Tm[k * 3 + c]) / (2 * h);
        W[r * 3 + c] = v;
      }
    const Vec3 w = m.at(t).omega;
    const double scale = std::sqrt(dot(w, w));
    EXPECT_NEAR(W[2 * 3 + 1], w[0], 1e-9 * scale);
    EXPECT_NEAR(W[0 * 3 + 2], w[1], 1e-9 * scale);
    EXPECT_NEAR(W[1 * 3 + 0], w[2], 1e-9 * scale);
    // dOmega/dt against a central difference of Omega.
    const Vec3 a = m.at(t + h).omega, b = m.at(t - h).omega, wd = m.at(t).omega_dot;
    for (int d = 0; d < 3; ++d) EXPECT_NEAR(wd[d], (a[d] - b[d]) / (2 * h), 1e-6 * scale);
  }
}

// K3: constant spin Omega about z through an axis at distance d: b = Omega^2 (x + d, y, 0) - 2 Omega x v.
TEST(ContainerMotion, BodyForceOfConstantSpin) {
  MotionSpec s;
  s.gravity = {0, 0, 0};
  s.rotation = MotionSpec::Rotation::kSpin;
  s.spin_axis = {0, 0, 1};
  s.axis_point = {-0.25, 0, 0};
  s.spin_rate = ScalarProfile::constant(3.0);
  const ContainerMotion m(s);
  const Vec3 x{0.1, -0.2, 0.3}, v{0.5, 0.7, -0.1};
  const Vec3 b = body_acceleration(m.at(1.3), x, v);
  EXPECT_NEAR(b[0], 9 * (0.1 + 0.25) + 2 * 3 * 0.7, 1e-14);
  EXPECT_NEAR(b[1], 9 * (-0.2) - 2 * 3 * 0.5, 1e-14);
  EXPECT_NEAR(b[2], 0, 1e-14);
  // The potential reproduces the gradient part: -grad Phi = Omega^2 (x + d, y, 0) (central differences).
  const double h = 1e-5;
  for (int d = 0; d < 3; ++d) {
    Vec3 xp = x, xm = x;
    xp[d] += h;
    xm[d] -= h;
    const double g = -(body_potential(m.at(0), xp, {0, 0, 0}) - body_potential(m.at(0), xm, {0, 0, 0})) / (2 * h);
    const double expect = d == 0 ? 9 * 0.35 : d == 1 ? 9 * -0.2 : 0.0;
    EXPECT_NEAR(g, expect, 1e-8);
  }
}

// Spec 1.1 worked example: steady spin about e3 coning about the vertical; |dOmega/dt| = w_p w_s sin(theta).
TEST(ContainerMotion, ConingHasConstantEulerTerm) {
  MotionSpec s;
  s.rotation = MotionSpec::Rotation::kEuler;
  const double ws = 2.0, wp = 0.7, th = 0.3;
  // phi1 = ws t (spin about body x), phi2 = th, phi3 = wp t (precession about the vertical z0): body
  // rates Omega = (ws - wp sin th, wp cos th sin ws t, wp cos th cos ws t), so |dOmega/dt| = wp ws cos th.
  s.euler = {ScalarProfile::table({0, 100}, {0, ws * 100}), ScalarProfile::constant(th),
             ScalarProfile::table({0, 100}, {0, wp * 100})};
  const ContainerMotion m(s);
  for (double t : {10.0, 20.0, 33.3}) {
    const Vec3 wd = m.at(t).omega_dot;
    EXPECT_NEAR(std::sqrt(dot(wd, wd)), wp * ws * std::cos(th), 1e-6);
  }
}

TEST(ScalarProfile, MonotoneTableStaysMonotone) {
  // Tachometer-like rpm ramp with a plateau: the smoothed curve must not overshoot (Fritsch-Carlson).
  const auto p = ScalarProfile::table({0, 1, 1.5, 2, 3, 4}, {0, 0, 20, 55, 60, 60});
  double prev = -1;
  for (int i = 0; i <= 400; ++i) {
    const double t = i * 0.01, q = p.at(t);
    EXPECT_GE(q, prev - 1e-12);
    EXPECT_LE(q, 60 + 1e-12);
    prev = q;
  }
  // Integral of the ramp profile against its closed form, and of the table against the trapezoid bound.
  const auto r = ScalarProfile::ramp(1, 1.5, 2.0);
  EXPECT_NEAR(r.integral(3.0), 2.0 * (0.5 * 1.5) + 2.0 * 0.5, 1e-12);
  // Table integral against a fine trapezoid rule of the same curve (independent quadrature).
  double trap = 0;
  for (int i = 0; i < 40000; ++i) trap += 0.5 * (p.at(i * 1e-4) + p.at((i + 1) * 1e-4)) * 1e-4;
  EXPECT_NEAR(p.integral(4.0), trap, 1e-3);
}

}  // namespace
}  // namespace fsdyn::slosh
