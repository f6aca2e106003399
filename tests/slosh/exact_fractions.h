// Exact liquid fractions of circles and spheres on a grid (test references for curvature and static drops):
// the area of a disc inside a rectangle in closed form, the volume of a ball inside a box by Gauss-Legendre
// quadrature of that area over slices.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include "solvers/slosh/flow_grid.h"

namespace fsdyn::slosh::testing {

// Area of the disc (centre xc, yc; radius r) inside [x0, x1] x [y0, y1]. The integrand of the x integral,
// min(y1, yc + s) - max(y0, yc - s) with s = sqrt(r^2 - (x - xc)^2), is piecewise y1 - y0, yc + s - y0, ...:
// split at the x where s meets y0 or y1 and integrate each piece with F(u) = int sqrt(r^2 - u^2) du.
inline double disc_rect_area(double xc, double yc, double r, double x0, double x1, double y0, double y1) {
  const double a = std::max(x0, xc - r), b = std::min(x1, xc + r);
  if (!(b > a)) return 0;
  std::vector<double> cuts{a, b};
  for (double y : {y0, y1}) {
    const double dy = y - yc;
    if (std::abs(dy) < r)
      for (double s : {-1.0, 1.0}) {
        const double x = xc + s * std::sqrt(r * r - dy * dy);
        if (x > a && x < b) cuts.push_back(x);
      }
  }
  std::sort(cuts.begin(), cuts.end());
  auto F = [&](double x) {
    const double u = std::clamp(x - xc, -r, r);
    return 0.5 * (u * std::sqrt(std::max(0.0, r * r - u * u)) + r * r * std::asin(u / r));
  };
  double area = 0;
  for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
    const double p = cuts[i], q = cuts[i + 1];
    if (!(q > p)) continue;
    const double m = 0.5 * (p + q), s = std::sqrt(std::max(0.0, r * r - (m - xc) * (m - xc)));
    const bool top_curve = yc + s<y1, bottom_curve = yc - s> y0;
    if (std::min(y1, yc + s) <= std::max(y0, yc - s)) continue;
    const double sq = F(q) - F(p), w = q - p;
    const double top = top_curve ? yc * w + sq : y1 * w;
    const double bottom = bottom_curve ? yc * w - sq : y0 * w;
    area += top - bottom;
  }
  return area;
}

// Fraction of each cell of a 2D grid inside the disc.
inline std::vector<double> disc_fractions(const FlowGrid& g, double xc, double yc, double r) {
  std::vector<double> c(g.cell_count());
  for (int j = 0; j < g.n(1); ++j)
    for (int i = 0; i < g.n(0); ++i)
      c[g.cell(i, j, 0)] =
          disc_rect_area(xc, yc, r, g.xf(0, i), g.xf(0, i + 1), g.xf(1, j), g.xf(1, j + 1)) / (g.h(0) * g.h(1));
  return c;
}

// Fraction of each cell of a 3D grid inside the ball: slices in x, 8-point Gauss-Legendre on 32 sub-intervals
// per cell (the slice area is continuous with kinks; the volume error is ~1e-9 of a cell).
inline std::vector<double> ball_fractions(const FlowGrid& g, const Vec3& xc, double r) {
  static const double gx[8] = {-0.9602898564975363, -0.7966664774136267, -0.5255324099163290, -0.1834346424956498,
                               0.1834346424956498,  0.5255324099163290,  0.7966664774136267,  0.9602898564975363};
  static const double gw[8] = {0.1012285362903763, 0.2223810344533745, 0.3137066458778873, 0.3626837833783620,
                               0.3626837833783620, 0.3137066458778873, 0.2223810344533745, 0.1012285362903763};
  std::vector<double> c(g.cell_count());
  const double vol = g.cell_volume();
  for (int k = 0; k < g.n(2); ++k)
    for (int j = 0; j < g.n(1); ++j)
      for (int i = 0; i < g.n(0); ++i) {
        // Corner distances decide full and empty cells without quadrature.
        double dmin = 0, dmax = 0;
        const int id[3] = {i, j, k};
        for (int d = 0; d < 3; ++d) {
          const double lo = g.xf(d, id[d]) - xc[d], hi = lo + g.h(d);
          const double near = lo > 0 ? lo : hi < 0 ? -hi : 0, far = std::max(std::abs(lo), std::abs(hi));
          dmin += near * near;
          dmax += far * far;
        }
        double f;
        if (dmax <= r * r)
          f = 1;
        else if (dmin >= r * r)
          f = 0;
        else {
          const int ns = 32;
          const double x0 = g.xf(0, i), hs = g.h(0) / ns;
          double v = 0;
          for (int s = 0; s < ns; ++s)
            for (int q = 0; q < 8; ++q) {
              const double x = x0 + (s + 0.5 + 0.5 * gx[q]) * hs, dx = x - xc[0];
              if (std::abs(dx) >= r) continue;
              const double rs = std::sqrt(r * r - dx * dx);
              v += 0.5 * hs * gw[q] *
                   disc_rect_area(xc[1], xc[2], rs, g.xf(1, j), g.xf(1, j + 1), g.xf(2, k), g.xf(2, k + 1));
            }
          f = std::clamp(v / vol, 0.0, 1.0);
        }
        c[g.cell(i, j, k)] = f;
      }
  return c;
}

}  // namespace fsdyn::slosh::testing
