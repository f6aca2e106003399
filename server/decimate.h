// Min-max decimation of a time series for plotting (ReadTimeHistory max_points): the samples are split into
// max_points / 2 buckets of equal count and each bucket contributes its minimum and its maximum, in time
// order, so peaks survive at any zoom (the "M4"-style reduction without first/last). The first and last
// samples are always kept.
#pragma once

#include <cstddef>
#include <vector>

namespace fsdyn::server {

// Reduces (t, v) in place to at most max_points samples (max_points >= 4); no-op when already small enough.
// Returns true when it decimated.
bool decimate_min_max(std::vector<double>* t, std::vector<double>* v, std::size_t max_points);

}  // namespace fsdyn::server
