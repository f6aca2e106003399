// The seed's spin-up motions (tank/spin_up.h) against their closed forms.
// References: spec 5.2 H3 (Omega = 30 (sin theta + 1) rpm, theta = pi (tau / 5 - 1/2), tau = Omega_f t),
// spec 7.4 half-cosine ramp, spec 1.1 Z-Y-X body rates (independently: Omega = vee(T^T dT/dt) by central
// differences of the rotation matrix, test K1, 1e-7 relative), spec 1.2 body force for a constant spin
// about an offset axis (test K3: Omega^2 (x + d, y, 0) - 2 Omega x v, machine precision).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "solvers/slosh/tank/initial_state.h"
#include "solvers/slosh/tank/spin_up.h"

namespace fsdyn::slosh {
namespace {
constexpr double kPi = std::numbers::pi;
constexpr double kRpm = 2 * kPi / 60;

TEST(SpinUp, GradualRampIsTheSeedH3Profile) {
  SpinUpSpec s;
  s.kind = SpinUpSpec::Kind::kRamp;
  s.final_rpm = 60;
  const double wf = 60 * kRpm;
  s.ramp_start = 0;
  s.ramp_duration = 5 / wf;  // tau in [0, 5]
  const ScalarProfile w = spin_rate_profile(s);
  for (double tau : {0.0, 0.7, 2.5, 4.1, 5.0, 7.0}) {
    const double theta = kPi * (std::min(tau, 5.0) / 5 - 0.5);
    EXPECT_NEAR(w.at(tau / wf) / kRpm, 30 * (std::sin(theta) + 1), 1e-9) << tau;
  }
}

TEST(SpinUp, CappedOrbitalMotionGivesTheOffsetCentrifugalField) {
  SpinUpSpec s;
  s.final_rpm = 30;
  s.arm = 0.128;
  const ContainerMotion m(spin_up_motion(s, 10));
  const MotionState st = m.at(2.0);
  const double w = 30 * kRpm;
  const Vec3 x{0.01, -0.02, 0.03}, v{0.1, 0.2, -0.3};
  const Vec3 b = body_acceleration(st, x, v);
  // g_c - Omega x (Omega x r) - 2 Omega x v with r = (x + d, y, z): centrifugal w^2 (x + d, y, 0).
  EXPECT_NEAR(b[0], w * w * (x[0] + 0.128) + 2 * w * v[1], 1e-12);
  EXPECT_NEAR(b[1], w * w * x[1] - 2 * w * v[0], 1e-12);
  EXPECT_NEAR(b[2], -9.80665, 1e-12);
}

TEST(SpinUp, TableIsSmoothedAndMonotone) {
  SpinUpSpec s;
  s.kind = SpinUpSpec::Kind::kTable;
  // A noisy tachometer-like record: a ramp to 60 rpm with +-2 rpm alternating noise.
  for (int i = 0; i <= 60; ++i) {
    const double t = 0.1 * i;
    s.table_time.push_back(t);
    s.table_rpm.push_back(std::clamp(30 * (t - 1), 0.0, 60.0) + ((i % 2) ? 2.0 : -2.0) * (t > 1 && t < 3));
  }
  s.smoothing_time = 0.15;
  const auto smooth = smoothed_rpm(s);
  // The alternating noise (period 0.2 s) is damped by exp(-2 pi^2 sigma^2 / 0.2^2) ~ 1e-4: smoothed
  // values stay within 1.5 rpm of the noise-free filtered ramp; the end value holds the final speed.
  EXPECT_NEAR(smooth.back(), 60, 0.5);
  for (std::size_t i = 12; i + 12 < smooth.size(); ++i) EXPECT_NEAR(smooth[i], std::clamp(30 * (0.1 * i - 1), 0.0, 60.0), 1.6);
  const ScalarProfile w = spin_rate_profile(s);
  for (double t = 0; t < 6; t += 0.01) EXPECT_LE(w.at(t), w.at(t + 0.01) + 0.02 * kRpm) << t;
}

TEST(SpinUp, NutationBodyRatesMatchRotationMatrixDerivative) {
  SpinUpSpec s;
  s.kind = SpinUpSpec::Kind::kRamp;
  s.final_rpm = 60;
  s.ramp_duration = 1;
  s.pitch_amplitude_deg = 10;
  s.pitch_frequency_hz = 0.7;
  s.roll_amplitude_deg = 4;
  s.roll_frequency_hz = 1.3;
  s.roll_phase_deg = 30;
  const MotionSpec spec = spin_up_motion(s, 5);
  ASSERT_EQ(spec.rotation, MotionSpec::Rotation::kEuler);
  const ContainerMotion m(spec);
  auto matrix = [&](double t) {
    return euler_matrix({spec.euler[0].at(t), spec.euler[1].at(t), spec.euler[2].at(t)});
  };
  for (double t : {0.3, 1.7, 3.2}) {
    const double h = 1e-5;
    const auto tp = matrix(t + h), tm = matrix(t - h), t0 = matrix(t);
    // W = T^T dT/dt = [Omega]x.
    double w[9] = {};
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c)
        for (int q = 0; q < 3; ++q) w[3 * r + c] += t0[3 * q + r] * (tp[3 * q + c] - tm[3 * q + c]) / (2 * h);
    const Vec3 omega{0.5 * (w[7] - w[5]), 0.5 * (w[2] - w[6]), 0.5 * (w[3] - w[1])};
    const Vec3 got = m.at(t).omega;
    const double scale = std::sqrt(dot(got, got));
    for (int d = 0; d < 3; ++d) EXPECT_NEAR(got[d], omega[d], 1e-7 * scale) << t;
    // The spin angle follows int Omega dt.
    EXPECT_NEAR(spec.euler[2].at(t), ScalarProfile::ramp(0, 1, 60 * kRpm).integral(t), 1e-6);
  }
}

TEST(SpinUp, ImpulsiveInitialVelocityIsMinusOmegaCrossR) {
  SpinUpSpec s;
  s.kind = SpinUpSpec::Kind::kImpulsive;
  s.final_rpm = 60;
  s.arm = 0.25;
  const Point3 v = initial_relative_velocity(s, {0.01, 0.02, -0.03});
  const double w = 60 * kRpm;
  // -w e_z x (x + d, y, z) = (w y, -w (x + d), 0)
  EXPECT_NEAR(v[0], w * 0.02, 1e-14);
  EXPECT_NEAR(v[1], -w * 0.26, 1e-14);
  EXPECT_EQ(v[2], 0.0);
  s.kind = SpinUpSpec::Kind::kCapped;
  EXPECT_EQ(initial_relative_velocity(s, {0.01, 0.02, -0.03})[1], 0.0);
}

TEST(SpinUp, ValidationNamesEveryViolation) {
  SpinUpSpec s;
  s.kind = SpinUpSpec::Kind::kTable;
  s.arm = 0.03;  // inside a 7.41 cm sphere, off-centre
  s.table_time = {0, 1, 0.5};
  s.table_rpm = {0, -5, 30};
  s.smoothing_time = -1;
  s.pitch_amplitude_deg = 95;
  FieldViolations v;
  validate_spin_up(s, 0.0741, v);
  std::vector<std::string> fields;
  for (const auto& f : v.list()) fields.push_back(f.field);
  for (const char* want : {"arm", "table[2].time", "table[1].rpm", "smoothing_time", "nutation.pitch_amplitude_deg"})
    EXPECT_NE(std::find(fields.begin(), fields.end(), want), fields.end()) << want;
  EXPECT_EQ(v.list().size(), 5u);
  SpinUpSpec ok;
  FieldViolations none;
  validate_spin_up(ok, 0.0741, none);
  EXPECT_TRUE(none.empty());
}

}  // namespace
}  // namespace fsdyn::slosh
