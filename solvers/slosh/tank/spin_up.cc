#include "solvers/slosh/tank/spin_up.h"

#include <cassert>
#include <cmath>
#include <numbers>

namespace fsdyn::slosh {
namespace {
constexpr double kPi = std::numbers::pi;
constexpr double kRpm = 2 * kPi / 60;  // rad/s per rpm
constexpr double kMaxRpm = 6000;
}  // namespace

void validate_spin_up(const SpinUpSpec& s, double tank_radius, FieldViolations& out) {
  if (s.kind != SpinUpSpec::Kind::kTable) {
    // 0 is allowed: no rotation (hydrostatic rest, test A1).
    if (out.require_non_negative("final_rpm", s.final_rpm) && s.final_rpm > kMaxRpm)
      out.add("final_rpm", "must be <= " + FieldViolations::format(kMaxRpm) + ", got " + FieldViolations::format(s.final_rpm));
  }
  if (out.require_non_negative("arm", s.arm) && tank_radius > 0 && s.arm > 0 && s.arm < tank_radius)
    out.add("arm", "must be 0 (spin about the tank's own axis) or >= the tank radius " +
                       FieldViolations::format(tank_radius) + " m (the spin axis may not cut the tank off-centre), got " +
                       FieldViolations::format(s.arm));
  if (s.kind == SpinUpSpec::Kind::kRamp) {
    out.require_non_negative("ramp_start", s.ramp_start);
    out.require_positive("ramp_duration", s.ramp_duration);
  }
  if (s.kind == SpinUpSpec::Kind::kTable) {
    if (s.table_time.size() < 2) out.add("table", "needs at least 2 samples, got " + std::to_string(s.table_time.size()));
    if (s.table_time.size() != s.table_rpm.size())
      out.add("table", "time and rpm columns differ in length");
    for (std::size_t i = 0; i < s.table_time.size(); ++i) {
      std::string at = "table[";  // built piecewise (GCC 12 -Wrestrict false positive on operator+)
      at += std::to_string(i);
      at += ']';
      if (!std::isfinite(s.table_time[i])) out.add(at + ".time", "must be a finite number");
      else if (i > 0 && !(s.table_time[i] > s.table_time[i - 1]))
        out.add(at + ".time", "must be greater than the previous sample's time " + FieldViolations::format(s.table_time[i - 1]));
      if (i < s.table_rpm.size() && out.require_non_negative(at + ".rpm", s.table_rpm[i]) && s.table_rpm[i] > kMaxRpm)
        out.add(at + ".rpm", "must be <= " + FieldViolations::format(kMaxRpm));
    }
    out.require_non_negative("smoothing_time", s.smoothing_time);
  }
  out.require_non_negative("gravity", s.gravity);
  out.require_in_range("nutation.roll_amplitude_deg", s.roll_amplitude_deg, -90, 90);
  out.require_in_range("nutation.pitch_amplitude_deg", s.pitch_amplitude_deg, -89, 89);  // Z-Y-X singular at 90
  out.require_non_negative("nutation.roll_frequency_hz", s.roll_frequency_hz);
  out.require_non_negative("nutation.pitch_frequency_hz", s.pitch_frequency_hz);
  out.require_finite("nutation.roll_phase_deg", s.roll_phase_deg);
  out.require_finite("nutation.pitch_phase_deg", s.pitch_phase_deg);
}

std::vector<double> smoothed_rpm(const SpinUpSpec& s) {
  const std::size_t n = s.table_time.size();
  if (s.smoothing_time <= 0) return s.table_rpm;
  // Gaussian kernel on the (possibly uneven) sample times, renormalised near the ends so that a constant
  // stays constant. Width sigma = smoothing_time.
  std::vector<double> out(n);
  const double inv = 1.0 / (2 * s.smoothing_time * s.smoothing_time);
  for (std::size_t i = 0; i < n; ++i) {
    double sw = 0, sv = 0;
    for (std::size_t j = 0; j < n; ++j) {
      const double dt = s.table_time[j] - s.table_time[i];
      const double w = std::exp(-dt * dt * inv);
      sw += w;
      sv += w * s.table_rpm[j];
    }
    out[i] = sv / sw;
  }
  return out;
}

ScalarProfile spin_rate_profile(const SpinUpSpec& s) {
  const double wf = s.final_rpm * kRpm;
  switch (s.kind) {
    case SpinUpSpec::Kind::kCapped:
    case SpinUpSpec::Kind::kImpulsive:
      return ScalarProfile::constant(wf);
    case SpinUpSpec::Kind::kRamp:
      return ScalarProfile::ramp(s.ramp_start, s.ramp_duration, wf);
    case SpinUpSpec::Kind::kTable: {
      std::vector<double> w = smoothed_rpm(s);
      for (double& v : w) v *= kRpm;
      return ScalarProfile::table(s.table_time, std::move(w));
    }
  }
  return ScalarProfile::constant(wf);
}

double final_spin_rate(const SpinUpSpec& s) {
  if (s.kind == SpinUpSpec::Kind::kTable) return smoothed_rpm(s).back() * kRpm;
  return s.final_rpm * kRpm;
}

bool has_nutation(const SpinUpSpec& s) {
  return s.roll_amplitude_deg != 0 || s.pitch_amplitude_deg != 0;
}

MotionSpec spin_up_motion(const SpinUpSpec& s, double end_time) {
  assert(end_time > 0);
  MotionSpec m;
  m.gravity = {0, 0, -s.gravity};
  m.axis_point = {-s.arm, 0, 0};
  const ScalarProfile rate = spin_rate_profile(s);
  if (!has_nutation(s)) {
    m.rotation = MotionSpec::Rotation::kSpin;
    m.spin_axis = {0, 0, 1};
    m.spin_rate = rate;
    return m;
  }
  m.rotation = MotionSpec::Rotation::kEuler;
  const double deg = kPi / 180;
  m.euler[0] = ScalarProfile::sine(s.roll_amplitude_deg * deg, 2 * kPi * s.roll_frequency_hz, s.roll_phase_deg * deg);
  m.euler[1] = ScalarProfile::sine(s.pitch_amplitude_deg * deg, 2 * kPi * s.pitch_frequency_hz, s.pitch_phase_deg * deg);
  // phi_3 = int Omega dt, sampled finely enough that the monotone cubic reproduces it (and its rate) to
  // ~1e-7 relative; a little past end_time so that the table's flat extension is never reached.
  const int n = 4000;
  std::vector<double> t(n + 1), phi(n + 1);
  for (int i = 0; i <= n; ++i) {
    t[i] = 1.05 * end_time * i / n;
    phi[i] = rate.integral(t[i]);
  }
  m.euler[2] = ScalarProfile::table(std::move(t), std::move(phi));
  return m;
}

}  // namespace fsdyn::slosh
