// ScalarProfile is a prescribed scalar history q(t) with its first two derivatives and its integral: a
// constant, a sinusoid, a half-cosine ramp (docs/reference/sloshing-cfd.md 7.4, "Ramp for R-I2/I3"), or a table
// smoothed by a monotone piecewise-cubic Hermite interpolant (Fritsch & Carlson, SIAM J. Numer. Anal. 17
// (1980) 238-246), as spec 8.2 item 1 asks for tachometer-like tables. Outside a table's range the end
// values hold (zero slope). Immutable after construction; thread-safe.
#pragma once

#include <vector>

namespace fsdyn::slosh {

struct ScalarProfile {
  enum class Kind { kConstant, kSine, kRamp, kTable };
  Kind kind = Kind::kConstant;
  double value = 0;  // kConstant: q; kSine: offset added to the sinusoid
  // kSine: q = value + amplitude sin(omega t + phase)
  double amplitude = 0, omega = 0, phase = 0;
  // kRamp: q = 0 before start, final (1 - cos(pi (t - start) / duration)) / 2 during, final after
  double start = 0, duration = 1, final_value = 0;
  // kTable: strictly increasing times, finite values; slopes filled by prepare()
  std::vector<double> times, values, slopes;

  static ScalarProfile constant(double q);
  static ScalarProfile sine(double amplitude, double omega, double phase = 0, double offset = 0);
  static ScalarProfile ramp(double start, double duration, double final_value);
  // REQUIRES: times strictly increasing, same size as values, at least 2 entries.
  static ScalarProfile table(std::vector<double> times, std::vector<double> values);

  double at(double t) const;
  double rate(double t) const;          // dq/dt
  double second_rate(double t) const;   // d2q/dt2 (piecewise linear for tables)
  double integral(double t) const;      // int_0^t q dt'
};

}  // namespace fsdyn::slosh
