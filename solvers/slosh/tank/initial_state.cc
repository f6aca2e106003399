#include "solvers/slosh/tank/initial_state.h"

#include <cmath>

#include "solvers/slosh/geometry/cut_cell_builder.h"
#include "solvers/slosh/geometry/plane_cut.h"

namespace fsdyn::slosh {
namespace {

struct HalfSpace {
  Point3 n;
  double s;
  double distance(const Point3& x) const { return n[0] * x[0] + n[1] * x[1] + n[2] * x[2] - s; }
  // Exact fraction of the box (centre c, sizes h) with n . x <= s.
  double box_fraction(const Point3& c, const Point3& h) const {
    return plane_volume(n[0] * h[0], n[1] * h[1], n[2] * h[2], -distance(c));
  }
};

double liquid_fraction_of_box(const TankShape& shape, const HalfSpace& plane, const Point3& c, const Point3& h,
                              int depth) {
  const double half_diag = 0.5 * std::sqrt(h[0] * h[0] + h[1] * h[1] + h[2] * h[2]);
  const double phi = shape.signed_distance(c);
  const double dp = plane.distance(c);
  if (phi >= half_diag || dp >= half_diag) return 0.0;            // outside the tank or above the plane
  if (dp <= -half_diag) return box_inside_fraction(shape, c, h, depth);  // wholly below the plane
  bool tank_inside = phi <= -half_diag;
  if (!tank_inside) {
    tank_inside = true;
    for (int corner = 0; corner < 8 && tank_inside; ++corner) {
      const Point3 p{c[0] + ((corner & 1) ? 0.5 : -0.5) * h[0], c[1] + ((corner & 2) ? 0.5 : -0.5) * h[1],
                     c[2] + ((corner & 4) ? 0.5 : -0.5) * h[2]};
      tank_inside = shape.signed_distance(p) <= 0;
    }
  }
  if (tank_inside) return plane.box_fraction(c, h);
  if (depth == 0) return box_inside_fraction(shape, c, h, 0) * plane.box_fraction(c, h);
  const Point3 hh{0.5 * h[0], 0.5 * h[1], 0.5 * h[2]};
  double sum = 0;
  int count = 0;
  for (int a = 0; a < (h[0] > 0 ? 2 : 1); ++a)
    for (int b = 0; b < (h[1] > 0 ? 2 : 1); ++b)
      for (int e = 0; e < (h[2] > 0 ? 2 : 1); ++e) {
        const Point3 cc{c[0] + (a - 0.5) * hh[0] * (h[0] > 0), c[1] + (b - 0.5) * hh[1] * (h[1] > 0),
                        c[2] + (e - 0.5) * hh[2] * (h[2] > 0)};
        sum += liquid_fraction_of_box(shape, plane, cc, hh, depth - 1);
        ++count;
      }
  return sum / count;
}

}  // namespace

std::vector<double> half_space_liquid_fraction(const TankShape& shape, const CutCellGeometry& g,
                                               const Point3& normal, double offset, int max_depth) {
  const GridBox& b = g.box;
  const bool two_d = b.nz == 1;
  const HalfSpace plane{normal, offset};
  std::vector<double> c(b.cell_count(), 0.0);
  for (int k = 0; k < b.nz; ++k)
    for (int j = 0; j < b.ny; ++j)
      for (int i = 0; i < b.nx; ++i) {
        const std::size_t idx = b.cell_index(i, j, k);
        const double open = g.cell_open[idx];
        if (open <= 0) continue;
        const Point3 centre{b.origin[0] + (i + 0.5) * b.dx, b.origin[1] + (j + 0.5) * b.dy, b.origin[2] + (k + 0.5) * b.dz};
        const double f = liquid_fraction_of_box(shape, plane, centre, {b.dx, b.dy, two_d ? 0.0 : b.dz}, max_depth);
        c[idx] = std::min(1.0, f / open);
      }
  return c;
}

std::vector<double> flat_fill_liquid_fraction(const TankShape& shape, const CutCellGeometry& g, double fill_fraction,
                                              int max_depth) {
  return half_space_liquid_fraction(shape, g, {0, 0, 1}, shape.fill_height(fill_fraction), max_depth);
}

double liquid_volume(const CutCellGeometry& g, const std::vector<double>& c) {
  double sum = 0;
  for (std::size_t i = 0; i < c.size(); ++i) sum += c[i] * g.cell_open[i];
  return sum * g.box.dx * g.box.dy * g.box.dz;
}

Point3 initial_relative_velocity(const SpinUpSpec& spec, const Point3& x) {
  if (spec.kind != SpinUpSpec::Kind::kImpulsive) return {0, 0, 0};
  // v = -Omega e_z x r, r = x - (-arm, 0, 0).
  const double w = final_spin_rate(spec);
  const double rx = x[0] + spec.arm, ry = x[1];
  return {w * ry, -w * rx, 0};
}

}  // namespace fsdyn::slosh
