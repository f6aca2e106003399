#include "solvers/slosh/tank/wall_sensor.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <numbers>

namespace fsdyn::slosh {
namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Open-volume-weighted trilinear interpolation of cell-centred c at x (2D: bilinear in x, y).
double interpolate(const FlowSnapshot& s, const Point3& x) {
  const GridBox& b = s.geometry->box;
  const double h[3] = {b.dx, b.dy, b.dz};
  const int n[3] = {b.nx, b.ny, b.nz};
  int i0[3];
  double w1[3];
  for (int d = 0; d < 3; ++d) {
    const double u = (x[d] - b.origin[d]) / h[d] - 0.5;
    i0[d] = static_cast<int>(std::floor(u));
    w1[d] = u - i0[d];
    if (n[d] == 1) { i0[d] = 0; w1[d] = 0; }
  }
  double sw = 0, sc = 0;
  for (int a = 0; a < 2; ++a)
    for (int bb = 0; bb < 2; ++bb)
      for (int e = 0; e < 2; ++e) {
        const int i = i0[0] + a, j = i0[1] + bb, k = i0[2] + e;
        if (i < 0 || j < 0 || k < 0 || i >= b.nx || j >= b.ny || k >= b.nz) continue;
        const double w = (a ? w1[0] : 1 - w1[0]) * (bb ? w1[1] : 1 - w1[1]) * (e ? w1[2] : 1 - w1[2]);
        const std::size_t c = b.cell_index(i, j, k);
        const double ow = w * s.geometry->cell_open[c];
        sw += ow;
        sc += ow * s.liquid_fraction[c];
      }
  return sw > 0 ? sc / sw : kNaN;
}

// Point of the sensor path at elevation t (rad) and inset delta: on the ray from the centre in direction
// cos(t) e + sin(t) z find the wall (bisection on the signed distance; the shapes are star-shaped about the
// centre), then step delta inward along the wall normal.
Point3 path_point(const TankShape& shape, double ex, double ey, double t, double delta) {
  const Point3 dir{std::cos(t) * ex, std::cos(t) * ey, std::sin(t)};
  const Point3 half = shape.half_extent();
  double lo = 0, hi = 2 * std::sqrt(half[0] * half[0] + half[1] * half[1] + half[2] * half[2]);
  for (int it = 0; it < 60; ++it) {
    const double mid = 0.5 * (lo + hi);
    (shape.signed_distance({mid * dir[0], mid * dir[1], mid * dir[2]}) < 0 ? lo : hi) = mid;
  }
  const Point3 w{lo * dir[0], lo * dir[1], lo * dir[2]};
  const Point3 nrm = shape.outward_normal(w);
  return {w[0] - delta * nrm[0], w[1] - delta * nrm[1], w[2] - delta * nrm[2]};
}

// Height z of the free surface on the path at inset delta; NaN if the path holds no surface. The first
// crossing of c = 1/2 going up locates the surface to a cell; the position is then refined as a height
// function along the path: over a window of +-4 cells about the crossing (liquid below, gas above),
// the liquid length is the integral of c along the path, s* = s_a + int c ds. For a plane surface normal to
// the path this is exact for piecewise-linear c; the bare 1/2-crossing errs by up to ~0.09 dx.
double crossing_height(const TankShape& shape, const FlowSnapshot& s, double psi, double delta) {
  const double ex = -std::cos(psi), ey = -std::sin(psi);
  const double pi = std::numbers::pi;
  const double dx = s.geometry->box.dx, l = shape.reference_length();
  const int n = std::max(200, static_cast<int>(8 * pi * l / dx));
  const double t_bottom = -pi / 2 + 1e-3, t_top = pi / 2 - 1e-3;
  auto c_at = [&](double t) { return interpolate(s, path_point(shape, ex, ey, t, delta)); };
  double t_prev = t_bottom, c_prev = c_at(t_prev);
  if (!(c_prev >= 0.5)) return kNaN;
  double t_cross = kNaN;
  for (int i = 1; i <= n; ++i) {
    const double t = t_bottom + (t_top - t_bottom) * i / n;
    const double c = c_at(t);
    if (c < 0.5) {
      t_cross = t_prev + (c_prev - 0.5) / (c_prev - c) * (t - t_prev);
      break;
    }
    t_prev = t;
    c_prev = c;
  }
  if (!std::isfinite(t_cross)) return kNaN;
  // Window in elevation: +-4 cells of arc at the path's local radius of curvature ~ l.
  const double half = 4 * dx / l;
  const double ta = std::max(t_bottom, t_cross - half), tb = std::min(t_top, t_cross + half);
  const int m = 64;
  std::array<double, 65> arc{};  // cumulative arc length at the sub-interval ends
  double liquid = 0;
  Point3 prev = path_point(shape, ex, ey, ta, delta);
  for (int q = 0; q < m; ++q) {
    const double t0 = ta + (tb - ta) * q / m, t1 = ta + (tb - ta) * (q + 1) / m;
    const Point3 next = path_point(shape, ex, ey, t1, delta);
    const double ds = std::sqrt((next[0] - prev[0]) * (next[0] - prev[0]) + (next[1] - prev[1]) * (next[1] - prev[1]) +
                                (next[2] - prev[2]) * (next[2] - prev[2]));
    const double c = c_at(0.5 * (t0 + t1));
    liquid += (std::isfinite(c) ? c : 0.0) * ds;
    arc[q + 1] = arc[q] + ds;
    prev = next;
  }
  // Elevation where the arc from ta equals the liquid length (linear within a sub-interval).
  for (int q = 0; q < m; ++q)
    if (arc[q + 1] >= liquid) {
      const double f = arc[q + 1] > arc[q] ? (liquid - arc[q]) / (arc[q + 1] - arc[q]) : 0.0;
      return path_point(shape, ex, ey, ta + (tb - ta) * (q + f) / m, delta)[2];
    }
  return path_point(shape, ex, ey, tb, delta)[2];
}

double mixture(double c, double liquid, double gas) { return c * liquid + (1 - c) * gas; }

// Cell-centre relative velocity: average of the two faces normal to each axis (0 without velocities).
Point3 cell_velocity(const FlowSnapshot& s, int i, int j, int k) {
  const GridBox& b = s.geometry->box;
  Point3 u{0, 0, 0};
  if (!s.face_velocity[0].empty()) u[0] = 0.5 * (s.face_velocity[0][b.x_face_index(i, j, k)] + s.face_velocity[0][b.x_face_index(i + 1, j, k)]);
  if (!s.face_velocity[1].empty()) u[1] = 0.5 * (s.face_velocity[1][b.y_face_index(i, j, k)] + s.face_velocity[1][b.y_face_index(i, j + 1, k)]);
  if (!s.face_velocity[2].empty() && b.nz > 1)
    u[2] = 0.5 * (s.face_velocity[2][b.z_face_index(i, j, k)] + s.face_velocity[2][b.z_face_index(i, j, k + 1)]);
  return u;
}

}  // namespace

WallHeight wall_height(const TankShape& shape, const FlowSnapshot& s, double psi) {
  assert(s.geometry && s.liquid_fraction.size() == s.geometry->cell_open.size());
  const double dx = s.geometry->box.dx, l = shape.reference_length();
  const double z15 = crossing_height(shape, s, psi, 1.5 * dx), z3 = crossing_height(shape, s, psi, 3 * dx);
  const double z2 = crossing_height(shape, s, psi, 2 * dx);
  return {(2 * z15 - z3) / l, z2 / l};
}

LiquidInertia liquid_inertia(const FlowSnapshot& s) {
  const GridBox& b = s.geometry->box;
  const double vol = b.dx * b.dy * b.dz;
  LiquidInertia out;
  double sx = 0, sy = 0, sz = 0;
  std::array<double, 6> second{};  // xx yy zz xy xz yz
  for (int k = 0; k < b.nz; ++k)
    for (int j = 0; j < b.ny; ++j)
      for (int i = 0; i < b.nx; ++i) {
        const std::size_t c = b.cell_index(i, j, k);
        const double v = s.liquid_fraction[c] * s.geometry->cell_open[c] * vol;
        if (v <= 0) continue;
        const double x = b.origin[0] + (i + 0.5) * b.dx, y = b.origin[1] + (j + 0.5) * b.dy,
                     z = b.nz > 1 ? b.origin[2] + (k + 0.5) * b.dz : 0.0;
        out.volume += v;
        sx += v * x; sy += v * y; sz += v * z;
        // Cell's own second moment (dx^2 / 12) added so that a uniform field is exact.
        second[0] += v * (x * x + b.dx * b.dx / 12);
        second[1] += v * (y * y + b.dy * b.dy / 12);
        second[2] += v * (z * z + (b.nz > 1 ? b.dz * b.dz / 12 : 0));
        second[3] += v * x * y; second[4] += v * x * z; second[5] += v * y * z;
      }
  const double rho = s.liquid_density;
  out.mass = rho * out.volume;
  if (out.volume > 0) out.centre = {sx / out.volume, sy / out.volume, sz / out.volume};
  const double xx = rho * second[0], yy = rho * second[1], zz = rho * second[2];
  out.inertia = {yy + zz, -rho * second[3], -rho * second[4],
                 -rho * second[3], xx + zz, -rho * second[5],
                 -rho * second[4], -rho * second[5], xx + yy};
  return out;
}

WallLoad wall_load(const TankShape& shape, const FlowSnapshot& s) {
  assert(!s.pressure.empty());
  const CutCellGeometry& g = *s.geometry;
  const GridBox& b = g.box;
  WallLoad out;
  if (g.wall_area.empty()) return out;
  for (int k = 0; k < b.nz; ++k)
    for (int j = 0; j < b.ny; ++j)
      for (int i = 0; i < b.nx; ++i) {
        const std::size_t c = b.cell_index(i, j, k);
        const double a = g.wall_area[c];
        if (a <= 0) continue;
        const Point3 xc{b.origin[0] + (i + 0.5) * b.dx, b.origin[1] + (j + 0.5) * b.dy, b.origin[2] + (k + 0.5) * b.dz};
        const Point3& n = g.wall_normal[c];
        // Wall point: the cell centre moved onto the wall along the wall normal.
        const double phi = shape.signed_distance(xc);
        const Point3 xw{xc[0] - phi * n[0], xc[1] - phi * n[1], xc[2] - phi * n[2]};
        Point3 f{s.pressure[c] * n[0] * a, s.pressure[c] * n[1] * a, s.pressure[c] * n[2] * a};
        if (!s.face_velocity[0].empty()) {
          // Shear: mu u_t / d along the tangential part of the cell velocity, d >= dx / 4 keeps it bounded.
          const Point3 u = cell_velocity(s, i, j, k);
          const double un = u[0] * n[0] + u[1] * n[1] + u[2] * n[2];
          const double mu = mixture(s.liquid_fraction[c], s.liquid_viscosity, s.gas_viscosity);
          const double d = std::max(-phi, 0.25 * b.dx);
          for (int e = 0; e < 3; ++e) f[e] += mu * (u[e] - un * n[e]) / d * a;
        }
        for (int e = 0; e < 3; ++e) out.force[e] += f[e];
        out.moment[0] += xw[1] * f[2] - xw[2] * f[1];
        out.moment[1] += xw[2] * f[0] - xw[0] * f[2];
        out.moment[2] += xw[0] * f[1] - xw[1] * f[0];
      }
  return out;
}

double relative_kinetic_energy(const FlowSnapshot& s) {
  const CutCellGeometry& g = *s.geometry;
  const GridBox& b = g.box;
  const double vol = b.dx * b.dy * b.dz;
  double e = 0;
  auto cell = [&](int i, int j, int k) -> std::pair<double, double> {  // (open volume / 2, density)
    if (i < 0 || j < 0 || k < 0 || i >= b.nx || j >= b.ny || k >= b.nz) return {0.0, 0.0};
    const std::size_t c = b.cell_index(i, j, k);
    return {0.5 * g.cell_open[c] * vol, mixture(s.liquid_fraction[c], s.liquid_density, s.gas_density)};
  };
  for (int d = 0; d < (b.nz > 1 ? 3 : 2); ++d) {
    if (s.face_velocity[d].empty()) continue;
    const int fx = b.nx + (d == 0), fy = b.ny + (d == 1), fz = b.nz + (d == 2);
    for (int k = 0; k < fz; ++k)
      for (int j = 0; j < fy; ++j)
        for (int i = 0; i < fx; ++i) {
          const std::size_t f = std::size_t(i) + std::size_t(fx) * (j + std::size_t(fy) * k);
          const double u = s.face_velocity[d][f];
          if (u == 0) continue;
          const auto lo = cell(i - (d == 0), j - (d == 1), k - (d == 2)), hi = cell(i, j, k);
          const double v = lo.first + hi.first;
          if (v <= 0) continue;
          const double rho = (lo.first * lo.second + hi.first * hi.second) / v;
          e += 0.5 * rho * u * u * v;
        }
  }
  return e;
}

double dissipation_rate(const FlowSnapshot& s) {
  const CutCellGeometry& g = *s.geometry;
  const GridBox& b = g.box;
  if (s.face_velocity[0].empty()) return 0;
  const double vol = b.dx * b.dy * b.dz, h[3] = {b.dx, b.dy, b.dz};
  const int dims = b.nz > 1 ? 3 : 2;
  double total = 0;
  for (int k = 0; k < b.nz; ++k)
    for (int j = 0; j < b.ny; ++j)
      for (int i = 0; i < b.nx; ++i) {
        const std::size_t c = b.cell_index(i, j, k);
        if (g.cell_open[c] <= 0) continue;
        // grad u by central differences of cell velocities; one-sided next to closed or missing cells.
        double grad[3][3] = {};
        for (int e = 0; e < dims; ++e) {
          int lo[3] = {i, j, k}, hi[3] = {i, j, k};
          lo[e] -= 1; hi[e] += 1;
          const int n[3] = {b.nx, b.ny, b.nz};
          auto ok = [&](const int* q) {
            return q[e] >= 0 && q[e] < n[e] && g.cell_open[b.cell_index(q[0], q[1], q[2])] > 0;
          };
          const bool l = ok(lo), r = ok(hi);
          if (!l && !r) continue;
          const Point3 ul = l ? cell_velocity(s, lo[0], lo[1], lo[2]) : cell_velocity(s, i, j, k);
          const Point3 ur = r ? cell_velocity(s, hi[0], hi[1], hi[2]) : cell_velocity(s, i, j, k);
          const double span = (l ? 1 : 0) + (r ? 1 : 0);
          for (int a = 0; a < 3; ++a) grad[a][e] = (ur[a] - ul[a]) / (span * h[e]);
        }
        double ss = 0;
        for (int a = 0; a < 3; ++a)
          for (int e = 0; e < 3; ++e) {
            const double sae = 0.5 * (grad[a][e] + grad[e][a]);
            ss += sae * sae;
          }
        const double mu = mixture(s.liquid_fraction[c], s.liquid_viscosity, s.gas_viscosity);
        total += 2 * mu * ss * g.cell_open[c] * vol;
      }
  return total;
}

SurfaceDeviation paraboloid_deviation(const TankShape& sphere, const FlowSnapshot& s, const SteadyParaboloid& p) {
  const GridBox& b = s.geometry->box;
  const double r = sphere.radius();
  SurfaceDeviation out;
  double sum2 = 0;
  for (int j = 0; j < b.ny; ++j)
    for (int i = 0; i < b.nx; ++i) {
      const double x = b.origin[0] + (i + 0.5) * b.dx, y = b.origin[1] + (j + 0.5) * b.dy;
      // The analytic surface must stay 2 cells from the wall over the whole footprint (its corners).
      bool inside = true;
      for (int corner = 0; corner < 4 && inside; ++corner) {
        const double cx = x + ((corner & 1) ? 0.5 : -0.5) * b.dx, cy = y + ((corner & 2) ? 0.5 : -0.5) * b.dy;
        const double q = r * r - cx * cx - cy * cy;
        const double zs = r * p.height(cx / r, cy / r);
        inside = q > 0 && std::abs(zs) < std::sqrt(q) - 2 * b.dz;
      }
      if (!inside) continue;
      double open_len = 0, liquid_len = 0;
      for (int k = 0; k < b.nz; ++k) {
        const std::size_t c = b.cell_index(i, j, k);
        open_len += s.geometry->cell_open[c] * b.dz;
        liquid_len += s.liquid_fraction[c] * s.geometry->cell_open[c] * b.dz;
      }
      const double dev = std::abs(-0.5 * open_len + liquid_len - r * p.height(x / r, y / r)) / r;
      out.max = std::max(out.max, dev);
      sum2 += dev * dev;
      ++out.columns;
    }
  if (out.columns > 0) out.rms = std::sqrt(sum2 / out.columns);
  return out;
}

}  // namespace fsdyn::slosh
