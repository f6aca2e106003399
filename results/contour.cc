#include "results/contour.h"

#include <cmath>

namespace fsdyn::results {

Layer class_boundary(const HeatMap& h, const std::function<bool(double)>& inside) {
  Layer out;
  if (h.nx < 1 || h.ny < 1) return out;
  const double dx = (h.x1 - h.x0) / h.nx, dy = (h.y1 - h.y0) / h.ny;
  auto in = [&](int i, int j) {
    const double v = h.values[static_cast<std::size_t>(j) * h.nx + i];
    return !std::isnan(v) && inside(v);
  };
  auto cx = [&](double i) { return h.x0 + (i + 0.5) * dx; };
  auto cy = [&](double j) { return h.y0 + (j + 0.5) * dy; };
  auto segment = [&](double xa, double ya, double xb, double yb) {
    out.x.insert(out.x.end(), {xa, xb, NAN});
    out.y.insert(out.y.end(), {ya, yb, NAN});
  };
  if (h.ny == 1 || h.nx == 1) {
    // One-dimensional map: a vertical (or horizontal) line midway between points of different class.
    const bool along_x = h.ny == 1;
    const int n = along_x ? h.nx : h.ny;
    for (int k = 0; k + 1 < n; ++k) {
      const bool a = along_x ? in(k, 0) : in(0, k), b = along_x ? in(k + 1, 0) : in(0, k + 1);
      if (a == b) continue;
      if (along_x) segment(cx(k + 0.5), h.y0, cx(k + 0.5), h.y1);
      else segment(h.x0, cy(k + 0.5), h.x1, cy(k + 0.5));
    }
    return out;
  }
  // Squares between four cell centres; corners 0 (i, j), 1 (i+1, j), 2 (i+1, j+1), 3 (i, j+1). Edge midpoints:
  // e0 bottom, e1 right, e2 top, e3 left. Each case joins the midpoints of the edges whose ends differ.
  for (int j = 0; j + 1 < h.ny; ++j)
    for (int i = 0; i + 1 < h.nx; ++i) {
      const int c = (in(i, j) ? 1 : 0) | (in(i + 1, j) ? 2 : 0) | (in(i + 1, j + 1) ? 4 : 0) | (in(i, j + 1) ? 8 : 0);
      if (c == 0 || c == 15) continue;
      const double ex[4] = {cx(i + 0.5), cx(i + 1), cx(i + 0.5), cx(i)};
      const double ey[4] = {cy(j), cy(j + 0.5), cy(j + 1), cy(j + 0.5)};
      auto join = [&](int a, int b) { segment(ex[a], ey[a], ex[b], ey[b]); };
      switch (c) {
        case 1: case 14: join(3, 0); break;
        case 2: case 13: join(0, 1); break;
        case 3: case 12: join(3, 1); break;
        case 4: case 11: join(1, 2); break;
        case 6: case 9: join(0, 2); break;
        case 7: case 8: join(3, 2); break;
        case 5: join(3, 0), join(1, 2); break;   // saddles: keep the two inside corners apart
        case 10: join(0, 1), join(3, 2); break;
        default: break;
      }
    }
  return out;
}

}  // namespace fsdyn::results
