#include "server/decimate.h"

#include <algorithm>

namespace fsdyn::server {

bool decimate_min_max(std::vector<double>* t, std::vector<double>* v, std::size_t max_points) {
  const std::size_t n = t->size();
  if (max_points < 4) max_points = 4;
  if (n <= max_points) return false;
  // Interior buckets; first and last sample are kept separately.
  const std::size_t buckets = (max_points - 2) / 2;
  std::vector<double> tt, vv;
  tt.reserve(max_points);
  vv.reserve(max_points);
  tt.push_back((*t)[0]);
  vv.push_back((*v)[0]);
  const std::size_t inner = n - 2;
  for (std::size_t b = 0; b < buckets; ++b) {
    const std::size_t lo = 1 + b * inner / buckets;
    const std::size_t hi = 1 + (b + 1) * inner / buckets;  // exclusive
    if (lo >= hi) continue;
    std::size_t imin = lo, imax = lo;
    for (std::size_t i = lo + 1; i < hi; ++i) {
      if ((*v)[i] < (*v)[imin]) imin = i;
      if ((*v)[i] > (*v)[imax]) imax = i;
    }
    const std::size_t first = std::min(imin, imax), second = std::max(imin, imax);
    tt.push_back((*t)[first]);
    vv.push_back((*v)[first]);
    if (second != first) {
      tt.push_back((*t)[second]);
      vv.push_back((*v)[second]);
    }
  }
  tt.push_back((*t)[n - 1]);
  vv.push_back((*v)[n - 1]);
  t->swap(tt);
  v->swap(vv);
  return true;
}

}  // namespace fsdyn::server
