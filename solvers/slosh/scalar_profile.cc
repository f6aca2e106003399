#include "solvers/slosh/scalar_profile.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace fsdyn::slosh {
namespace {
constexpr double kPi = std::numbers::pi;

// Hermite basis on one table interval: value, first and second derivative at local s in [0, 1].
struct Hermite {
  double q, dq, d2q;
};
Hermite hermite(double y0, double y1, double m0, double m1, double h, double s) {
  const double s2 = s * s, s3 = s2 * s;
  const double h00 = 2 * s3 - 3 * s2 + 1, h10 = s3 - 2 * s2 + s, h01 = -2 * s3 + 3 * s2, h11 = s3 - s2;
  const double d00 = 6 * s2 - 6 * s, d10 = 3 * s2 - 4 * s + 1, d01 = -6 * s2 + 6 * s, d11 = 3 * s2 - 2 * s;
  const double e00 = 12 * s - 6, e10 = 6 * s - 4, e01 = -12 * s + 6, e11 = 6 * s - 2;
  return {h00 * y0 + h10 * h * m0 + h01 * y1 + h11 * h * m1,
          (d00 * y0 + d10 * h * m0 + d01 * y1 + d11 * h * m1) / h,
          (e00 * y0 + e10 * h * m0 + e01 * y1 + e11 * h * m1) / (h * h)};
}
}  // namespace

ScalarProfile ScalarProfile::constant(double q) {
  ScalarProfile p;
  p.value = q;
  return p;
}
ScalarProfile ScalarProfile::sine(double amplitude, double omega, double phase, double offset) {
  ScalarProfile p;
  p.kind = Kind::kSine;
  p.amplitude = amplitude;
  p.omega = omega;
  p.phase = phase;
  p.value = offset;
  return p;
}
ScalarProfile ScalarProfile::ramp(double start, double duration, double final_value) {
  ScalarProfile p;
  p.kind = Kind::kRamp;
  p.start = start;
  p.duration = duration;
  p.final_value = final_value;
  return p;
}
ScalarProfile ScalarProfile::table(std::vector<double> times, std::vector<double> values) {
  ScalarProfile p;
  p.kind = Kind::kTable;
  const std::size_t n = times.size();
  std::vector<double> delta(n - 1), m(n, 0.0);
  for (std::size_t i = 0; i + 1 < n; ++i) delta[i] = (values[i + 1] - values[i]) / (times[i + 1] - times[i]);
  // Fritsch-Carlson: harmonic-mean-like slopes, zero at local extrema, then limited to keep monotonicity.
  m[0] = delta[0];
  m[n - 1] = delta[n - 2];
  for (std::size_t i = 1; i + 1 < n; ++i) m[i] = delta[i - 1] * delta[i] <= 0 ? 0.0 : 0.5 * (delta[i - 1] + delta[i]);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    if (delta[i] == 0) { m[i] = m[i + 1] = 0; continue; }
    const double a = m[i] / delta[i], b = m[i + 1] / delta[i], r = a * a + b * b;
    if (r > 9) {
      const double tau = 3 / std::sqrt(r);
      m[i] = tau * a * delta[i];
      m[i + 1] = tau * b * delta[i];
    }
  }
  p.times = std::move(times);
  p.values = std::move(values);
  p.slopes = std::move(m);
  return p;
}

double ScalarProfile::at(double t) const {
  switch (kind) {
    case Kind::kConstant: return value;
    case Kind::kSine: return value + amplitude * std::sin(omega * t + phase);
    case Kind::kRamp:
      if (t <= start) return 0;
      if (t >= start + duration) return final_value;
      return final_value * 0.5 * (1 - std::cos(kPi * (t - start) / duration));
    case Kind::kTable: {
      if (t <= times.front()) return values.front();
      if (t >= times.back()) return values.back();
      const std::size_t i = std::upper_bound(times.begin(), times.end(), t) - times.begin() - 1;
      const double h = times[i + 1] - times[i];
      return hermite(values[i], values[i + 1], slopes[i], slopes[i + 1], h, (t - times[i]) / h).q;
    }
  }
  return 0;
}

double ScalarProfile::rate(double t) const {
  switch (kind) {
    case Kind::kConstant: return 0;
    case Kind::kSine: return amplitude * omega * std::cos(omega * t + phase);
    case Kind::kRamp:
      if (t <= start || t >= start + duration) return 0;
      return final_value * 0.5 * kPi / duration * std::sin(kPi * (t - start) / duration);
    case Kind::kTable: {
      if (t <= times.front() || t >= times.back()) return 0;
      const std::size_t i = std::upper_bound(times.begin(), times.end(), t) - times.begin() - 1;
      const double h = times[i + 1] - times[i];
      return hermite(values[i], values[i + 1], slopes[i], slopes[i + 1], h, (t - times[i]) / h).dq;
    }
  }
  return 0;
}

double ScalarProfile::second_rate(double t) const {
  switch (kind) {
    case Kind::kConstant: return 0;
    case Kind::kSine: return -amplitude * omega * omega * std::sin(omega * t + phase);
    case Kind::kRamp: {
      if (t <= start || t >= start + duration) return 0;
      const double w = kPi / duration;
      return final_value * 0.5 * w * w * std::cos(w * (t - start));
    }
    case Kind::kTable: {
      if (t <= times.front() || t >= times.back()) return 0;
      const std::size_t i = std::upper_bound(times.begin(), times.end(), t) - times.begin() - 1;
      const double h = times[i + 1] - times[i];
      return hermite(values[i], values[i + 1], slopes[i], slopes[i + 1], h, (t - times[i]) / h).d2q;
    }
  }
  return 0;
}

double ScalarProfile::integral(double t) const {
  switch (kind) {
    case Kind::kConstant: return value * t;
    case Kind::kSine:
      return value * t + (omega == 0 ? amplitude * std::sin(phase) * t
                                     : amplitude / omega * (std::cos(phase) - std::cos(omega * t + phase)));
    case Kind::kRamp: {
      if (t <= start) return 0;
      const double w = kPi / duration;
      const double s = std::min(t, start + duration) - start;
      double q = final_value * 0.5 * (s - std::sin(w * s) / w);
      if (t > start + duration) q += final_value * (t - start - duration);
      return q;
    }
    case Kind::kTable: {
      // Composite Simpson on 256 panels of [0, t]; the table's pieces are cubic, so this is exact to
      // round-off inside panels that do not straddle a knot and second order across knots.
      if (t == 0) return 0;
      const int n = 256;
      const double h = t / n;
      double s = at(0) + at(t);
      for (int i = 1; i < n; ++i) s += (i % 2 ? 4 : 2) * at(i * h);
      return s * h / 3;
    }
  }
  return 0;
}

}  // namespace fsdyn::slosh
