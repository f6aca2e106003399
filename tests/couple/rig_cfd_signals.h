// Small signal helpers of the rig-with-CFD-tanks tests: the dominant angular frequency of a sampled signal
// from the zero crossings of its mean-removed values, and linear interpolation of a recorded series.
#pragma once

#include <cmath>
#include <numbers>
#include <vector>

namespace fsdyn::couple::testing {

// Angular frequency (rad/s) from the mean-removed zero crossings of x over the samples with t >= t0:
// pi * (crossings - 1) / (time from the first to the last crossing). 0 with fewer than 3 crossings.
inline double crossing_frequency(const std::vector<double>& t, const std::vector<double>& x, double t0 = -1e300) {
  double mean = 0;
  int n = 0;
  for (std::size_t i = 0; i < t.size(); ++i)
    if (t[i] >= t0) mean += x[i], ++n;
  if (n < 3) return 0;
  mean /= n;
  std::vector<double> crossings;
  for (std::size_t i = 1; i < t.size(); ++i) {
    if (t[i - 1] < t0) continue;
    const double a = x[i - 1] - mean, b = x[i] - mean;
    if ((a < 0) != (b < 0) && a != b) crossings.push_back(t[i - 1] + (t[i] - t[i - 1]) * a / (a - b));
  }
  if (crossings.size() < 3) return 0;
  return std::numbers::pi * double(crossings.size() - 1) / (crossings.back() - crossings.front());
}

inline double interpolate(const std::vector<double>& t, const std::vector<double>& x, double at) {
  for (std::size_t i = 1; i < t.size(); ++i)
    if (t[i] >= at) return x[i - 1] + (x[i] - x[i - 1]) * (at - t[i - 1]) / (t[i] - t[i - 1]);
  return x.back();
}

}  // namespace fsdyn::couple::testing
