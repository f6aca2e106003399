#include "results/ticks.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace fsdyn::results {

double nice_number(double x, bool round) {
  const double e = std::floor(std::log10(x));
  const double f = x / std::pow(10.0, e);  // in [1, 10)
  double nf;
  if (round) nf = f < 1.5 ? 1 : f < 3 ? 2 : f < 7 ? 5 : 10;
  else nf = f <= 1 ? 1 : f <= 2 ? 2 : f <= 5 ? 5 : 10;
  return nf * std::pow(10.0, e);
}

AxisTicks nice_ticks(double min, double max, int target) {
  if (!std::isfinite(min) || !std::isfinite(max)) min = 0, max = 1;
  if (min > max) std::swap(min, max);
  if (max - min <= 1e-12 * std::max(std::abs(min), std::abs(max))) {
    // Degenerate range: one value (or none); widen by 10 % of its size, or by 1 around zero.
    const double w = min != 0 ? 0.1 * std::abs(min) : 1.0;
    min -= w;
    max += w;
  }
  target = std::max(target, 2);
  const double range = nice_number(max - min, false);
  AxisTicks t;
  t.step = nice_number(range / target, true);
  // Data within 1e-6 of a step beyond a tick (round-off such as -1e-17) do not open a further interval.
  t.lo = std::floor(min / t.step + 1e-6) * t.step;
  t.hi = std::ceil(max / t.step - 1e-6) * t.step;
  const int n = static_cast<int>(std::lround((t.hi - t.lo) / t.step));
  for (int i = 0; i <= n; ++i) {
    double v = t.lo + i * t.step;
    if (std::abs(v) < 1e-9 * t.step) v = 0;  // -0 and 1e-17 print as 0
    t.values.push_back(v);
  }
  return t;
}

std::string tick_label(double value, double step) {
  char buf[32];
  if (value == 0) return "0";
  const double mag = std::max(std::abs(value), step);
  if (mag >= 1e5 || mag < 1e-3) {
    std::snprintf(buf, sizeof buf, "%.3g", value);
    return buf;
  }
  const int decimals = std::max(0, -static_cast<int>(std::floor(std::log10(step) + 1e-9)));
  std::snprintf(buf, sizeof buf, "%.*f", decimals, value);
  return buf;
}

}  // namespace fsdyn::results
