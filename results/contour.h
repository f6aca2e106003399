// The boundary between two classes of a cell-centred grid (e.g. stable and unstable points of a sweep map):
// marching squares (Lorensen and Cline 1987, in 2-D) on the indicator +1 / -1 of the class, level 0. Between
// two neighbouring cells of different class the boundary crosses the midpoint of their centres, so it is
// exact to half a grid spacing (the sweep's own resolution).
//
// Invariants: the result is a Layer of segments separated by NaN (pen up); cells whose indicator is NaN
// (invalid points) are treated as not-inside.
// Thread safety: pure function.
#pragma once

#include <functional>

#include "results/figure.h"

namespace fsdyn::results {

// Segments of the boundary of {cells where inside(value) is true} on heat map h (cell centres are the
// sample points: x_i = x0 + (i + 1/2) (x1 - x0) / nx).
Layer class_boundary(const HeatMap& h, const std::function<bool(double)>& inside);

}  // namespace fsdyn::results
