// PlotFrame is the layout of a Figure on its canvas: the plot rectangle inside the margins (room for tick
// labels, axis titles, the title and, with a heat map, the colour bar), the nice ticks of each axis, and the
// map from data to canvas coordinates. The renderer draws through it and tests use it to predict where a
// sample lands.
//
// Invariants: left < right, top < bottom (canvas y grows downwards); px(ticks.x.lo) == left,
// px(ticks.x.hi) == right, py(ticks.y.lo) == bottom, py(ticks.y.hi) == top.
// Thread safety: plain values.
#pragma once

#include "results/figure.h"
#include "results/ticks.h"

namespace fsdyn::results {

struct PlotFrame {
  double left = 0, top = 0, right = 0, bottom = 0;  // plot rectangle, canvas units
  AxisTicks x, y;
  double px(double xv) const { return left + (xv - x.lo) / (x.hi - x.lo) * (right - left); }
  double py(double yv) const { return bottom - (yv - y.lo) / (y.hi - y.lo) * (bottom - top); }
};

// Lays out `f`: data ranges from its layers and heat map (or its fixed ranges), nice ticks, margins. With
// equal_aspect, the shorter axis range is widened so that both scales match.
PlotFrame layout(const Figure& f);

}  // namespace fsdyn::results
