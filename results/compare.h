// Comparing a computed time history with a measured or published curve, the way the seed compares its runs
// with experiments: the error at the reference's points, and the time shift that best aligns the two.
//
// At reference point i (time t_i, value r_i) the error of the model m (linear interpolation of its samples) for
// a trial shift s is  e_i(s) = m(t_i - s) - r_i : a positive s means the model runs ahead of the reference by s
// (it reaches each value s earlier). Reported: RMS sqrt(mean e_i^2), max |e_i|, the mean error (bias) and the
// standard deviation sqrt(RMS^2 - bias^2) at s = 0, then the best-fit shift s* and the same figures at s*.
//
// The best-fit shift minimises the RMS over shifts (the default: a time shift only, how dam-break fronts are
// compared with Martin and Moyce, tests/validation/data/README.md). With fit_offset it minimises the RMS of
// the error with its mean removed (the deviation): a joint fit of shift and offset, min over (s, c) of
// mean (e_i(s) - c)^2, whose c is the bias. The plain RMS is biased when the curves also differ by an offset
// c: its derivative at the true shift s0 is -2 c mean m'(t_i - s0) / (2 RMS), zero only when the mean slope
// over the points is; the joint fit is exact then, but ill-conditioned where the curve is nearly straight
// over the reference span (m(t - s) + c ~ m(t) - s m' + c: shift and offset trade). docs/results.md,
// decision 1; both tested. Only points whose t_i - s lies inside the model's time span count (their number
// is reported); a shift is admissible when it keeps at least 2 points and half of those inside at s = 0.
//
// s* is found by scanning 2001 shifts evenly over [-max_shift, max_shift], then golden-section refinement
// inside the best scan interval (to 1e-9 of max_shift). A reference r(t) = m(t - s0) + c gives s* = s0 (to
// the refinement tolerance plus the interpolation error of m) and, at s*, bias -c, RMS |c|, deviation ~0 with
// fit_offset, or with the plain RMS when the points span whole periods of a periodic m (zero mean slope).
//
// Thread safety: pure functions.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "solvers/common/field_violations.h"

namespace fsdyn::results {

struct ErrorFigures {
  int points = 0;      // reference points inside the model's span
  double rms = 0;      // sqrt(mean e_i^2)
  double max_abs = 0;  // max |e_i|
  double bias = 0;     // mean e_i (model minus reference)
  double deviation = 0;  // sqrt(rms^2 - bias^2): the error with the offset removed
};

struct Comparison {
  ErrorFigures unshifted;
  double shift = 0;  // s*, same unit as t
  ErrorFigures shifted;
};

struct CompareOptions {
  // Largest shift tried; 0: a quarter of the overlap of the model's and the reference's time spans;
  // negative: no shift (s* = 0).
  double max_shift = 0;
  bool fit_offset = false;  // minimise the plain RMS (false) or the deviation (true)
};

// Errors of the model (mt, mv; mt ascending) at the reference (rt, rv) for shift s.
ErrorFigures errors_at_shift(const std::vector<double>& mt, const std::vector<double>& mv, const std::vector<double>& rt,
                             const std::vector<double>& rv, double s);

// Violations (empty or non-increasing model times, no overlap, sizes that differ) are named "model" and
// "reference"; returns nullopt then.
std::optional<Comparison> compare(const std::vector<double>& mt, const std::vector<double>& mv,
                                  const std::vector<double>& rt, const std::vector<double>& rv,
                                  const CompareOptions& options, FieldViolations& v);

// Linear interpolation of (t, v) at x; nullopt outside [t.front(), t.back()].
std::optional<double> interpolate(const std::vector<double>& t, const std::vector<double>& v, double x);

}  // namespace fsdyn::results
