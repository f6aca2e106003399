// Comparison with a reference (issue 9, Tests "Compare"): a synthetic reference shifted by a known time and
// offset gives back that shift and error.
#include <gtest/gtest.h>

#include <cmath>

#include "results/compare.h"

namespace fsdyn::results {
namespace {

double model(double t) { return std::sin(2 * t) + 0.3 * t; }

struct Sampled {
  std::vector<double> t, v;
};
Sampled sample(double t0, double t1, double dt) {
  Sampled s;
  for (int k = 0; t0 + k * dt <= t1 + 1e-12; ++k) s.t.push_back(t0 + k * dt), s.v.push_back(model(t0 + k * dt));
  return s;
}

// Reference r(t) = m(t - s0) + c at t = 1.0, 1.1, ..., 4.0, evaluated exactly (not from the samples).
void expect_recovers(double s0, double c) {
  const Sampled m = sample(0, 5, 0.01);
  std::vector<double> rt, rv;
  for (int k = 0; k <= 30; ++k) rt.push_back(1 + 0.1 * k), rv.push_back(model(rt.back() - s0) + c);
  FieldViolations v;
  CompareOptions o;
  o.max_shift = 1.0;
  o.fit_offset = true;
  const auto r = compare(m.t, m.v, rt, rv, o, v);
  ASSERT_TRUE(r) << v.list().front().description;
  // Linear interpolation of m at dt = 0.01 errs by at most dt^2 / 8 max|m''| = 5e-5: that bounds the
  // tolerances on shift (divided by |m'| >= ~0.3 where it matters, averaged) and on the errors.
  EXPECT_NEAR(r->shift, s0, 2e-4) << "s0 " << s0 << " c " << c;
  EXPECT_EQ(r->shifted.points, 31);
  EXPECT_NEAR(r->shifted.bias, -c, 1e-4);       // model minus reference
  EXPECT_NEAR(r->shifted.rms, std::abs(c), 1e-4);
  EXPECT_NEAR(r->shifted.max_abs, std::abs(c), 1e-4);
  EXPECT_LT(r->shifted.deviation, 1e-4);
  // Unshifted, the shift adds its own error on top of the offset.
  EXPECT_GT(r->unshifted.deviation, 100 * r->shifted.deviation);
}

// Joint fit of shift and offset (fit_offset): any curve.
TEST(Compare, RecoversAKnownShiftAndOffset) {
  expect_recovers(0.37, 0.05);
  expect_recovers(-0.21, -0.02);
  expect_recovers(0.0123, 0.0);
}

// The default (plain RMS, time shift only) recovers shift and offset when the reference points span whole
// periods of a periodic curve (zero mean slope): r = sin 2(t - s0) + c at 64 points over 4 periods.
TEST(Compare, PlainRmsRecoversShiftAndOffsetOverWholePeriods) {
  std::vector<double> mt, mv, rt, rv;
  for (int k = 0; k <= 1500; ++k) mt.push_back(0.01 * k), mv.push_back(std::sin(2 * mt.back()));
  const double s0 = 0.23, c = 0.04, pi = std::acos(-1.0);
  for (int k = 0; k < 64; ++k) rt.push_back(2 + k * pi / 16), rv.push_back(std::sin(2 * (rt.back() - s0)) + c);
  FieldViolations v;
  CompareOptions o;
  o.max_shift = 1.0;
  const auto r = compare(mt, mv, rt, rv, o, v);
  ASSERT_TRUE(r);
  EXPECT_NEAR(r->shift, s0, 2e-4);
  EXPECT_NEAR(r->shifted.bias, -c, 1e-4);
  EXPECT_NEAR(r->shifted.rms, c, 1e-4);
}

// Decision 1 of docs/results.md: minimising the plain RMS with an offset present and a mean slope misses
// the shift (which is why fit_offset exists).
TEST(Compare, PlainRmsFitIsBiasedByAnOffset) {
  const Sampled m = sample(0, 5, 0.01);
  std::vector<double> rt, rv;
  for (int k = 0; k <= 30; ++k) rt.push_back(1 + 0.1 * k), rv.push_back(model(rt.back() - 0.37) + 0.05);
  FieldViolations v;
  CompareOptions o;
  o.max_shift = 1.0;
  o.fit_offset = false;
  const auto r = compare(m.t, m.v, rt, rv, o, v);
  ASSERT_TRUE(r);
  EXPECT_GT(std::abs(r->shift - 0.37), 1e-3);  // measured 0.0069 off
  EXPECT_LT(r->shifted.rms, 0.05);             // it buys a lower RMS with a wrong shift
}

TEST(Compare, UnshiftedErrorsByHand) {
  // Model v = t on [0, 10]; reference at t = 1, 2, 3 with values 1.5, 2, 2 -> errors -0.5, 0, 1.
  const std::vector<double> mt = {0, 10}, mv = {0, 10};
  FieldViolations v;
  CompareOptions o;
  o.max_shift = -1;  // no shift search
  const auto r = compare(mt, mv, {1, 2, 3}, {1.5, 2, 2}, o, v);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->unshifted.points, 3);
  EXPECT_NEAR(r->unshifted.rms, std::sqrt((0.25 + 0 + 1) / 3), 1e-15);
  EXPECT_DOUBLE_EQ(r->unshifted.max_abs, 1);
  EXPECT_NEAR(r->unshifted.bias, 0.5 / 3, 1e-15);
}

TEST(Compare, PointsOutsideTheModelDoNotCount) {
  FieldViolations v;
  CompareOptions o;
  o.max_shift = -1;
  const auto r = compare({0, 1}, {0, 1}, {0.5, 2, 3}, {0.5, 0, 0}, o, v);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->unshifted.points, 1);
  EXPECT_DOUBLE_EQ(r->unshifted.rms, 0);
}

TEST(Compare, BadInputIsNamed) {
  FieldViolations v;
  EXPECT_FALSE(compare({0, 0}, {1}, {}, {}, {}, v));
  ASSERT_EQ(v.list().size(), 3u);  // lengths differ, times do not increase, no reference points
  EXPECT_EQ(v.list()[0].field, "model");
  EXPECT_EQ(v.list()[1].field, "model");
  EXPECT_EQ(v.list()[2].field, "reference");
  FieldViolations w;
  EXPECT_FALSE(compare({0, 1}, {0, 1}, {5, 6}, {0, 0}, {}, w));  // no overlap at all
  ASSERT_FALSE(w.empty());
  EXPECT_EQ(w.list()[0].field, "reference");
}

}  // namespace
}  // namespace fsdyn::results
