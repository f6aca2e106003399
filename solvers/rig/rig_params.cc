#include "solvers/rig/rig_params.h"

#include <cmath>
#include <numbers>
#include <string>

namespace fsdyn::rig {
namespace {

constexpr double kTwoPi = 2 * std::numbers::pi;

// Smooth spin-up ramp and its first two integrals/derivatives, s = t / T (Kane, Ryan & Banerjee 1987).
double ramp(double s) { return s >= 1 ? 1 : s - std::sin(kTwoPi * s) / kTwoPi; }
double ramp_rate(double s) { return s >= 1 ? 0 : 1 - std::cos(kTwoPi * s); }                 // d ramp / ds
double ramp_integral(double s) {                                                              // int_0^s ramp
  if (s >= 1) return 0.5 + (s - 1);
  return 0.5 * s * s + (std::cos(kTwoPi * s) - 1) / (kTwoPi * kTwoPi);
}

}  // namespace

double spin_rate(const SpinProfile& s, double t) {
  double w = s.rate;
  if (s.ramp_time > 0) w += (s.ramp_to - s.rate) * ramp(t / s.ramp_time);
  if (s.modulation_amplitude != 0) w += s.modulation_amplitude * std::sin(s.modulation_frequency * t);
  return w;
}

double spin_acceleration(const SpinProfile& s, double t) {
  double a = 0;
  if (s.ramp_time > 0) a += (s.ramp_to - s.rate) * ramp_rate(t / s.ramp_time) / s.ramp_time;
  if (s.modulation_amplitude != 0)
    a += s.modulation_amplitude * s.modulation_frequency * std::cos(s.modulation_frequency * t);
  return a;
}

double spin_angle(const SpinProfile& s, double t) {
  double psi = s.rate * t;
  if (s.ramp_time > 0) psi += (s.ramp_to - s.rate) * s.ramp_time * ramp_integral(t / s.ramp_time);
  if (s.modulation_amplitude != 0 && s.modulation_frequency != 0)
    psi += s.modulation_amplitude * (1 - std::cos(s.modulation_frequency * t)) / s.modulation_frequency;
  return psi;
}

void validate(const RigParams& p, FieldViolations& out) {
  const double half_pi = std::numbers::pi / 2;

  // Upper assembly: positive mass and inertias that a real mass distribution can have (each principal moment
  // at most the sum of the other two, since I_xx = int(y^2 + z^2) dm etc.).
  out.require_positive("upper.mass", p.upper_mass);
  const bool ixx = out.require_positive("upper.inertia.xx", p.i_xx);
  const bool iyy = out.require_positive("upper.inertia.yy", p.i_yy);
  const bool izz = out.require_positive("upper.inertia.zz", p.i_zz);
  if (ixx && iyy && izz) {
    const double slack = 1e-12 * (p.i_xx + p.i_yy + p.i_zz);
    auto tri = [&](const char* name, double a, double b, double c) {
      if (a > b + c + slack)
        out.add("upper.inertia", std::string("triangle inequality violated: ") + name + " = " +
                                     FieldViolations::format(a) + " exceeds the sum of the other two (" +
                                     FieldViolations::format(b + c) + ")");
    };
    tri("xx", p.i_xx, p.i_yy, p.i_zz);
    tri("yy", p.i_yy, p.i_zz, p.i_xx);
    tri("zz", p.i_zz, p.i_xx, p.i_yy);
  }
  out.require_finite("upper.cg_height", p.cg_height);
  out.require_non_negative("shaft_inertia", p.shaft_inertia);

  // Tanks and pendulums.
  out.require_positive("tanks.hinge_radius", p.hinge_radius);
  out.require_finite("tanks.hinge_height", p.hinge_height);
  out.require_positive("pendulum.mass", p.pendulum_mass);
  const bool l_ok = out.require_positive("pendulum.length", p.pendulum_length);
  if (out.require_non_negative("pendulum.tank_radius", p.tank_radius) && l_ok && p.tank_radius > 0 &&
      p.pendulum_length >= p.tank_radius)
    out.add("pendulum.length", "must be shorter than the tank radius (" + FieldViolations::format(p.tank_radius) +
                                   "), got " + FieldViolations::format(p.pendulum_length));

  // Damping, spin, gravity.
  static const char* const kCoordNames[kNumCoords] = {"psi", "lambda1", "lambda2", "theta1",
                                                       "phi1", "theta2", "phi2"};
  for (int i = 0; i < kNumCoords; ++i)
    out.require_non_negative(std::string("damping.") + kCoordNames[i], p.damping.c[i]);
  constexpr double kMaxSpin = 1e4;  // rad/s; far beyond any rig, guards the step count
  out.require_in_range("spin.rate", p.spin.rate, -kMaxSpin, kMaxSpin);
  out.require_in_range("spin.ramp_to", p.spin.ramp_to, -kMaxSpin, kMaxSpin);
  out.require_non_negative("spin.ramp_time", p.spin.ramp_time);
  out.require_in_range("spin.modulation_amplitude", p.spin.modulation_amplitude, -kMaxSpin, kMaxSpin);
  out.require_in_range("spin.modulation_frequency", p.spin.modulation_frequency, -kMaxSpin, kMaxSpin);
  if (p.spin.free_spin && (p.spin.ramp_time > 0 || p.spin.modulation_amplitude != 0))
    out.add("spin.free_spin", "a free-spinning shaft cannot follow a ramp or modulation profile");
  out.require_non_negative("gravity", p.gravity);

  // Initial state: inside the charts (|lambda| < pi/2 avoids Hooke-joint gimbal lock, |phi| < pi/2 the
  // pendulum chart singularity, spec 2.3).
  out.require_in_open_range("initial.lambda1", p.lambda1, -half_pi, half_pi);
  out.require_in_open_range("initial.lambda2", p.lambda2, -half_pi, half_pi);
  out.require_in_range("initial.theta1", p.d_theta1, -2 * std::numbers::pi, 2 * std::numbers::pi);
  out.require_in_range("initial.theta2", p.d_theta2, -2 * std::numbers::pi, 2 * std::numbers::pi);
  out.require_in_open_range("initial.phi1", p.d_phi1, -half_pi, half_pi);
  out.require_in_open_range("initial.phi2", p.d_phi2, -half_pi, half_pi);
  static const char* const kRateNames[kNumCoords] = {"", "lambda1_rate", "lambda2_rate", "theta1_rate",
                                                     "phi1_rate", "theta2_rate", "phi2_rate"};
  for (int i = 1; i < kNumCoords; ++i)
    out.require_in_range(std::string("initial.") + kRateNames[i], p.rates[i], -kMaxSpin, kMaxSpin);

  // Integration and output.
  out.require_in_range("integrator.rtol", p.rtol, 1e-14, 1e-2);
  out.require_in_range("integrator.atol", p.atol, 1e-16, 1e-2);
  out.require_non_negative("integrator.max_step", p.max_step);
  out.require_in_range("sample_rate", p.sample_rate, 1e-3, 1e5);
  out.require_in_range("end_time", p.end_time, 1e-6, 1e6);
  if (std::isfinite(p.sample_rate) && std::isfinite(p.end_time) && p.sample_rate * p.end_time > 5e7)
    out.add("sample_rate", "sample_rate * end_time = " + FieldViolations::format(p.sample_rate * p.end_time) +
                               " samples exceeds the limit of 5e7");
  out.require_in_open_range("collar.limit", p.collar_limit, 0, half_pi);
}

}  // namespace fsdyn::rig
