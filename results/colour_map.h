// Colour maps for heat maps: a sequential map (viridis, van der Walt and Smith 2015, sampled at 9 stops and
// interpolated linearly) and a diverging blue-white-red map (after Moreland 2009, "cool to warm").
//
// Thread safety: pure functions.
#pragma once

#include "results/figure.h"

namespace fsdyn::results {

// f in [0, 1] (clamped); NaN gives mid grey.
Rgb viridis(double f);
// f in [0, 1] (clamped), 0.5 white; NaN gives mid grey.
Rgb cool_warm(double f);
// The colour of value v on heat map h (its map and range).
Rgb heat_colour(const HeatMap& h, double v);

}  // namespace fsdyn::results
