// Nice ticks (results/ticks.h) against Heckbert (1990)'s loose labelling worked by hand.
#include <gtest/gtest.h>

#include "results/ticks.h"

namespace fsdyn::results {
namespace {

TEST(Ticks, HeckbertLooseLabelling) {
  // [0, 0.97], 5 intervals: range nice(0.97) = 1, step nice(0.2) = 0.2: 0, 0.2, ..., 1.
  AxisTicks t = nice_ticks(0, 0.97, 5);
  EXPECT_DOUBLE_EQ(t.step, 0.2);
  EXPECT_DOUBLE_EQ(t.lo, 0);
  EXPECT_DOUBLE_EQ(t.hi, 1.0);
  ASSERT_EQ(t.values.size(), 6u);
  // [-3.2, 7.9]: range nice(11.1, ceil) = 20, step nice(4, round) = 5: -5, 0, 5, 10.
  t = nice_ticks(-3.2, 7.9, 5);
  EXPECT_DOUBLE_EQ(t.step, 5);
  EXPECT_DOUBLE_EQ(t.lo, -5);
  EXPECT_DOUBLE_EQ(t.hi, 10);
  EXPECT_EQ(t.values[1], 0.0);  // exactly zero, printed "0"
  // Round-off below a tick does not add an interval: [-1e-17, 1.97] -> 0 ... 2.
  t = nice_ticks(-1e-17, 1.97, 5);
  EXPECT_DOUBLE_EQ(t.lo, 0);
  EXPECT_DOUBLE_EQ(t.hi, 2);
  // A single value is widened, not a division by zero.
  t = nice_ticks(3, 3, 5);
  EXPECT_LT(t.lo, 3);
  EXPECT_GT(t.hi, 3);
}

TEST(Ticks, LabelsHaveTheDecimalsOfTheStep) {
  EXPECT_EQ(tick_label(0.25, 0.05), "0.25");
  EXPECT_EQ(tick_label(2, 0.5), "2.0");
  EXPECT_EQ(tick_label(0, 0.1), "0");
  EXPECT_EQ(tick_label(150, 50), "150");
  EXPECT_EQ(tick_label(2e6, 1e6), "2e+06");
}

}  // namespace
}  // namespace fsdyn::results
