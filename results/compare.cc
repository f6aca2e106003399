#include "results/compare.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fsdyn::results {

std::optional<double> interpolate(const std::vector<double>& t, const std::vector<double>& v, double x) {
  if (t.empty() || x < t.front() || x > t.back()) return std::nullopt;
  const auto it = std::upper_bound(t.begin(), t.end(), x);
  if (it == t.end()) return v.back();
  const std::size_t k = static_cast<std::size_t>(it - t.begin());
  if (k == 0) return v.front();
  const double w = (x - t[k - 1]) / (t[k] - t[k - 1]);
  return v[k - 1] + w * (v[k] - v[k - 1]);
}

ErrorFigures errors_at_shift(const std::vector<double>& mt, const std::vector<double>& mv, const std::vector<double>& rt,
                             const std::vector<double>& rv, double s) {
  ErrorFigures f;
  double sum2 = 0, sum = 0;
  for (std::size_t i = 0; i < rt.size(); ++i) {
    const auto m = interpolate(mt, mv, rt[i] - s);
    if (!m || !std::isfinite(*m)) continue;
    const double e = *m - rv[i];
    ++f.points;
    sum2 += e * e;
    sum += e;
    f.max_abs = std::max(f.max_abs, std::abs(e));
  }
  if (f.points > 0) {
    f.rms = std::sqrt(sum2 / f.points);
    f.bias = sum / f.points;
    f.deviation = std::sqrt(std::max(0.0, f.rms * f.rms - f.bias * f.bias));
  }
  return f;
}

std::optional<Comparison> compare(const std::vector<double>& mt, const std::vector<double>& mv,
                                  const std::vector<double>& rt, const std::vector<double>& rv,
                                  const CompareOptions& options, FieldViolations& v) {
  const std::size_t before = v.list().size();
  if (mt.size() < 2) v.add("model", "needs at least 2 samples, has " + std::to_string(mt.size()));
  if (mt.size() != mv.size()) v.add("model", "times and values differ in length");
  for (std::size_t k = 1; k < mt.size(); ++k)
    if (!(mt[k] > mt[k - 1])) {
      v.add("model", "times must increase (sample " + std::to_string(k) + ")");
      break;
    }
  if (rt.empty()) v.add("reference", "has no points");
  if (rt.size() != rv.size()) v.add("reference", "times and values differ in length");
  if (v.list().size() != before) return std::nullopt;

  Comparison c;
  c.unshifted = errors_at_shift(mt, mv, rt, rv, 0);
  const double r_lo = *std::min_element(rt.begin(), rt.end()), r_hi = *std::max_element(rt.begin(), rt.end());
  const double overlap = std::min(mt.back(), r_hi) - std::max(mt.front(), r_lo);
  double max_shift = options.max_shift;
  if (max_shift == 0) max_shift = 0.25 * std::max(overlap, 0.0);
  // A shift must keep at least half of the points that lie inside the run at zero shift (and 2), so that it
  // cannot lower the RMS by pushing points out of the run's span.
  const int needed = std::max(2, (c.unshifted.points + 1) / 2);
  auto objective = [&](double s) {
    const ErrorFigures f = errors_at_shift(mt, mv, rt, rv, s);
    if (f.points < needed) return std::numeric_limits<double>::infinity();
    return options.fit_offset ? f.deviation : f.rms;
  };
  if (max_shift <= 0) {  // shifting turned off, or the spans do not overlap
    if (c.unshifted.points == 0) {
      v.add("reference", "no reference time lies inside the model's time span [" + FieldViolations::format(mt.front()) +
                             ", " + FieldViolations::format(mt.back()) + "]");
      return std::nullopt;
    }
    c.shifted = c.unshifted;
    return c;
  }
  constexpr int kScan = 2001;
  const double ds = 2 * max_shift / (kScan - 1);
  double best_s = 0, best = objective(0);
  for (int k = 0; k < kScan; ++k) {
    const double s = -max_shift + k * ds;
    const double f = objective(s);
    if (f < best) best = f, best_s = s;
  }
  if (!std::isfinite(best)) {
    v.add("reference", "no shift keeps 2 points (and half of those inside the model's time span) to compare");
    return std::nullopt;
  }
  // Golden-section search on [best_s - ds, best_s + ds] (the objective is unimodal there for smooth data).
  const double g = (std::sqrt(5.0) - 1) / 2;
  double a = best_s - ds, b = best_s + ds;
  double x1 = b - g * (b - a), x2 = a + g * (b - a), f1 = objective(x1), f2 = objective(x2);
  while (b - a > 1e-9 * max_shift) {
    if (f1 < f2) b = x2, x2 = x1, f2 = f1, x1 = b - g * (b - a), f1 = objective(x1);
    else a = x1, x1 = x2, f1 = f2, x2 = a + g * (b - a), f2 = objective(x2);
  }
  const double s = 0.5 * (a + b);
  if (objective(s) < best) best_s = s;
  c.shift = best_s;
  c.shifted = errors_at_shift(mt, mv, rt, rv, best_s);
  return c;
}

}  // namespace fsdyn::results
