#include "results/plot_frame.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fsdyn::results {

namespace {

struct Range {
  double lo = std::numeric_limits<double>::infinity(), hi = -std::numeric_limits<double>::infinity();
  void add(double v) {
    if (!std::isfinite(v)) return;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  bool empty() const { return lo > hi; }
};

// Margins in canvas units: left holds the y tick labels and title, bottom the x tick labels and title.
constexpr double kLeft = 78, kRight = 24, kTop = 40, kBottom = 58, kColourBar = 86;

}  // namespace

PlotFrame layout(const Figure& f) {
  Range xr, yr;
  for (const Layer& l : f.layers) {
    for (double v : l.x) xr.add(v);
    for (double v : l.y) yr.add(v);
  }
  if (f.heat_map) {
    xr.add(f.heat_map->x0), xr.add(f.heat_map->x1);
    yr.add(f.heat_map->y0), yr.add(f.heat_map->y1);
  }
  if (xr.empty()) xr.lo = 0, xr.hi = 1;
  if (yr.empty()) yr.lo = 0, yr.hi = 1;
  if (f.x_min) xr.lo = *f.x_min;
  if (f.x_max) xr.hi = *f.x_max;
  if (f.y_min) yr.lo = *f.y_min;
  if (f.y_max) yr.hi = *f.y_max;

  PlotFrame p;
  p.left = kLeft;
  p.top = kTop;
  p.right = f.width - kRight - (f.heat_map ? kColourBar : 0);
  p.bottom = f.height - kBottom;
  if (p.right < p.left + 10) p.right = p.left + 10;
  if (p.bottom < p.top + 10) p.bottom = p.top + 10;

  if (f.equal_aspect) {
    // Same data units per canvas unit on both axes: widen the range that is short for its side.
    const double w = p.right - p.left, h = p.bottom - p.top;
    double dx = std::max(xr.hi - xr.lo, 1e-12), dy = std::max(yr.hi - yr.lo, 1e-12);
    const double scale = std::max(dx / w, dy / h) * 1.05;
    const double cx = 0.5 * (xr.lo + xr.hi), cy = 0.5 * (yr.lo + yr.hi);
    dx = scale * w, dy = scale * h;
    xr.lo = cx - dx / 2, xr.hi = cx + dx / 2;
    yr.lo = cy - dy / 2, yr.hi = cy + dy / 2;
    // Ticks at nice values, but the axis keeps the exact equal-scale range.
    p.x = nice_ticks(xr.lo, xr.hi, 6);
    p.y = nice_ticks(yr.lo, yr.hi, 5);
    auto trim = [](AxisTicks& t, double lo, double hi) {
      std::vector<double> kept;
      for (double v : t.values)
        if (v >= lo - 1e-12 * (hi - lo) && v <= hi + 1e-12 * (hi - lo)) kept.push_back(v);
      t.values = kept;
      t.lo = lo;
      t.hi = hi;
    };
    trim(p.x, xr.lo, xr.hi);
    trim(p.y, yr.lo, yr.hi);
    return p;
  }
  p.x = nice_ticks(xr.lo, xr.hi, 6);
  p.y = nice_ticks(yr.lo, yr.hi, 5);
  if (f.heat_map) {
    // A heat map fills the plot rectangle exactly: its edges are the axis ends.
    p.x.lo = f.heat_map->x0, p.x.hi = f.heat_map->x1;
    p.y.lo = f.heat_map->y0, p.y.hi = f.heat_map->y1;
    std::erase_if(p.x.values, [&](double v) { return v < p.x.lo - 1e-9 * p.x.step || v > p.x.hi + 1e-9 * p.x.step; });
    std::erase_if(p.y.values, [&](double v) { return v < p.y.lo - 1e-9 * p.y.step || v > p.y.hi + 1e-9 * p.y.step; });
  }
  return p;
}

}  // namespace fsdyn::results
