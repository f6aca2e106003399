// Axis ticks with "nice" values (1, 2 or 5 times a power of ten) covering a data range, after Heckbert,
// "Nice numbers for graph labels", Graphics Gems (1990) 61-63 ("loose" labelling: the axis ends on ticks).
//
// Invariants: values are ascending, evenly spaced by step, values.front() == lo <= data min and
// values.back() == hi >= data max; an empty or degenerate range is widened around its value.
// Thread safety: pure functions.
#pragma once

#include <string>
#include <vector>

namespace fsdyn::results {

struct AxisTicks {
  double lo = 0, hi = 1;  // axis range (first and last tick)
  double step = 0.2;
  std::vector<double> values;
};

// Ticks for data in [min, max] with about `target` intervals (at least 2).
AxisTicks nice_ticks(double min, double max, int target = 5);

// Heckbert's nice number: 1, 2, 5 or 10 times a power of ten, rounded (round) or ceiled (!round).
double nice_number(double x, bool round);

// Label of one tick: enough decimals for the step ("0.25", "1e+06"); exact zero prints "0".
std::string tick_label(double value, double step);

}  // namespace fsdyn::results
