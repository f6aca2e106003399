// The seed's sphere cases (docs/reference/sloshing-cfd.md 5.1-5.4, 7.2, 7.4; arms and radii of spec 9 items
// 1-6) as TankRunSpecs for the validation and long tests, and the measurements the reproduction targets are
// stated in. Glycerin (rho 1260, nu 1.18e-3, spec 9 item 25) and air; g = 9.81 (the spec 6.1 table's).
// Sensors at 0 (inboard), 90 (tangential) and 180 deg (outboard).
#pragma once

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "solvers/common/memory_context.h"
#include "solvers/slosh/tank/tank_run.h"

namespace fsdyn::slosh::seed {

constexpr double kPi = std::numbers::pi;

inline TankRunSpec sphere_case(double radius, double rpm, double arm, int cells, double end) {
  TankRunSpec s;
  s.shape = TankShape::sphere(radius);
  s.spin_up.kind = SpinUpSpec::Kind::kCapped;
  s.spin_up.final_rpm = rpm;
  s.spin_up.arm = arm;
  s.spin_up.gravity = 9.81;
  s.cells_per_radius = cells;
  s.end_time = end;
  s.sample_interval = 0.01;
  s.sensors = {{"inboard", 0.0}, {"tangential", kPi / 2}, {"outboard", kPi}};
  return s;
}

// H1: R 6.4 cm, 60 rpm about the centre, capped (lid removed at t = 0). t_ref = 1 / Omega = 0.159 s.
inline TankRunSpec h1(int cells, double end) { return sphere_case(0.064, 60, 0, cells, end); }
// H2: H1 with "kerosene", nu = glycerin / 103 (spec 9 item 22).
inline TankRunSpec h2(int cells, double end) {
  TankRunSpec s = h1(cells, end);
  s.liquid.viscosity /= 103;
  return s;
}
// H3: gradual spin-up Omega = 30 (sin theta + 1) rpm, theta = pi (tau / 5 - 1/2): the half-cosine ramp
// from t = 0 over T_r = 5 / Omega_f (spin_up.h).
inline TankRunSpec h3(int cells, double end) {
  TankRunSpec s = h1(cells, end);
  s.spin_up.kind = SpinUpSpec::Kind::kRamp;
  s.spin_up.ramp_start = 0;
  s.spin_up.ramp_duration = 5 / (2 * kPi);
  return s;
}
// H4: impulsive spin-up to 60 rpm (relative velocity -Omega x r at t = 0).
inline TankRunSpec h4(int cells, double end) {
  TankRunSpec s = h1(cells, end);
  s.spin_up.kind = SpinUpSpec::Kind::kImpulsive;
  return s;
}
// H5: R 6.4 cm on a 12.8 cm arm, capped orbital spin-up at 30 rpm.
inline TankRunSpec h5(int cells, double end) { return sphere_case(0.064, 30, 0.128, cells, end); }
// I1: R 7.62 cm on a 14.7 cm arm (spec 9 item 1), capped at Fr 3.25: 182.54 rpm.
inline TankRunSpec i1(int cells, double end) { return sphere_case(0.0762, 182.54, 0.147, cells, end); }
// I2 / I3: R 7.41 cm on a 25 cm arm, half-cosine ramp from t = 1 s over 1.5 s (spec 7.4) to 30 / 60 rpm.
inline TankRunSpec i23(double rpm, int cells, double end) {
  TankRunSpec s = sphere_case(0.0741, rpm, 0.25, cells, end);
  s.spin_up.kind = SpinUpSpec::Kind::kRamp;
  s.spin_up.ramp_start = 1.0;
  s.spin_up.ramp_duration = 1.5;
  return s;
}

// The last time at which `h` differs from its final value by more than `band` (the settling time); the
// first sample time if it never does.
inline double settling_time(const std::vector<double>& t, const std::vector<double>& h, double band) {
  for (std::size_t i = t.size(); i-- > 0;)
    if (std::abs(h[i] - h.back()) > band) return i + 1 < t.size() ? t[i + 1] : t[i];
  return t.front();
}

// Time of the first local maximum of h after t_from (parabolic refinement over three samples); NaN if none.
inline double first_maximum_time(const std::vector<double>& t, const std::vector<double>& h, double t_from = 0) {
  for (std::size_t i = 1; i + 1 < t.size(); ++i) {
    if (t[i] < t_from) continue;
    if (h[i] > h[i - 1] && h[i] >= h[i + 1]) {
      const double d = h[i - 1] - 2 * h[i] + h[i + 1];
      const double s = d != 0 ? 0.5 * (h[i - 1] - h[i + 1]) / d : 0.0;
      return t[i] + s * (t[i + 1] - t[i]);
    }
  }
  return std::nan("");
}

// max over samples of h minus its final value (the overshoot of a rising signal).
inline double overshoot(const std::vector<double>& h) {
  double m = -1e300;
  for (double v : h) m = std::max(m, v);
  return m - h.back();
}

// First time at which h reaches `fraction` of its final value (h(0) = 0), linear interpolation.
inline double rise_time(const std::vector<double>& t, const std::vector<double>& h, double fraction) {
  const double target = fraction * h.back();
  for (std::size_t i = 1; i < t.size(); ++i)
    if ((h[i] - target) * (h.back() > 0 ? 1 : -1) >= 0)
      return t[i - 1] + (target - h[i - 1]) / (h[i] - h[i - 1]) * (t[i] - t[i - 1]);
  return std::nan("");
}

inline double max_abs(const std::vector<double>& v) {
  double m = 0;
  for (double x : v) m = std::max(m, std::abs(x));
  return m;
}

}  // namespace fsdyn::slosh::seed
