// Height-function curvature, balanced-force CSF and the capillary limit (see surface_tension.h).
#include "solvers/slosh/surface_tension.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "solvers/slosh/grid_loops.h"
#include "solvers/slosh/slosh_solver.h"

namespace fsdyn::slosh {
namespace {

// Pure-cell thresholds of the height-function consistency test. A column end off by eps shifts the height
// by eps cells; the curvature error it causes is ~eps / h, so eps must be far below the resolved h kappa.
constexpr double kEmpty = 1e-6, kFull = 1 - 1e-6;
constexpr int kHalfColumn = 4;  // 9-cell columns: 7 (Cummins et al. 2005) miss 3D interfaces at 45 degrees

bool interface_cell(const FlowGrid& g, const std::vector<double>& c, int i, int j, int k) {
  const std::size_t q = g.cell(i, j, k);
  if (g.open(q) <= 0) return false;
  if (c[q] > kEmpty && c[q] < kFull) return true;
  const int id[3] = {i, j, k};
  for (int d = 0; d < g.dim(); ++d)
    for (int s = -1; s <= 1; s += 2) {
      int x[3] = {id[0], id[1], id[2]};
      x[d] += s;
      if (x[d] < 0 || x[d] >= g.n(d)) continue;
      const std::size_t nb = g.cell(x[0], x[1], x[2]);
      if (g.open(nb) > 0 && std::abs(c[nb] - c[q]) > 0.5) return true;
    }
  return false;
}

// Height (in cells) of the 9-cell column along d centred on row x[d]; false when the column is not
// consistent: liquid end full and gas end empty, for the orientation s (+1: liquid at the low end), no
// closed cell. Cells beyond the grid repeat the boundary cell (they must then be pure, and add the same
// amount to every column of the stencil).
bool column_height(const FlowGrid& g, const std::vector<double>& c, const int x[3], int d, int s, double& H) {
  H = 0;
  for (int t = -kHalfColumn; t <= kHalfColumn; ++t) {
    int y[3] = {x[0], x[1], x[2]};
    y[d] = std::clamp(x[d] + t, 0, g.n(d) - 1);
    const std::size_t q = g.cell(y[0], y[1], y[2]);
    if (g.open(q) <= 0) return false;
    const double v = c[q];
    if (t == -kHalfColumn && !(s > 0 ? v >= kFull : v <= kEmpty)) return false;
    if (t == kHalfColumn && !(s > 0 ? v <= kEmpty : v >= kFull)) return false;
    H += v;
  }
  return true;
}

// Height-function curvature of cell id along d (Popinet 2009; the 3D form is the mean-curvature formula of a graph).
bool height_curvature(const FlowGrid& g, const std::vector<double>& c, const int id[3], int d, int s, double& kappa) {
  int tr[2] = {-1, -1}, nt = 0;
  for (int e = 0; e < g.dim(); ++e)
    if (e != d) tr[nt++] = e;
  double H[3][3] = {};
  // Transverse neighbours beyond a wall mirror the boundary column (90 degree contact angle, spec 8.1).
  auto mirror = [&](int v, int e) { return v < 0 ? 0 : v >= g.n(e) ? g.n(e) - 1 : v; };
  for (int a = -1; a <= 1; ++a)
    for (int b = (nt == 2 ? -1 : 0); b <= (nt == 2 ? 1 : 0); ++b) {
      int x[3] = {id[0], id[1], id[2]};
      x[tr[0]] = mirror(id[tr[0]] + a, tr[0]);
      if (nt == 2) x[tr[1]] = mirror(id[tr[1]] + b, tr[1]);
      if (!column_height(g, c, x, d, s, H[a + 1][b + 1])) return false;
    }
  // kappa = div n for the height y = h_d H(x): -(H_xx (1 + H_y^2) + H_yy (1 + H_x^2) - 2 H_xy H_x H_y) /
  // (1 + H_x^2 + H_y^2)^(3/2), the same for either orientation because H counts liquid.
  const double hd = g.h(d), h0 = g.h(tr[0]);
  const double hx = (H[2][1] - H[0][1]) * hd / (2 * h0);
  const double hxx = (H[2][1] - 2 * H[1][1] + H[0][1]) * hd / (h0 * h0);
  if (nt == 1) {
    kappa = -hxx / std::pow(1 + hx * hx, 1.5);
    return true;
  }
  const double h1 = g.h(tr[1]);
  const double hy = (H[1][2] - H[1][0]) * hd / (2 * h1);
  const double hyy = (H[1][2] - 2 * H[1][1] + H[1][0]) * hd / (h1 * h1);
  const double hxy = (H[2][2] - H[2][0] - H[0][2] + H[0][0]) * hd / (4 * h0 * h1);
  kappa = -(hxx * (1 + hy * hy) + hyy * (1 + hx * hx) - 2 * hxy * hx * hy) / std::pow(1 + hx * hx + hy * hy, 1.5);
  return true;
}

// div n at the cell centre from unit normals -grad(cs)/|grad cs| at its 2^dim vertices, cs the smoothed
// fraction (cells beyond the grid or closed repeat the nearest open value: zero normal flux at walls).
double smoothed_normal_curvature(const FlowGrid& g, const std::vector<double>& cs, const int id[3]) {
  const int dim = g.dim();
  const int nv = dim == 3 ? 8 : 4;
  auto at = [&](int a, int b, int k) {
    a = std::clamp(a, 0, g.n(0) - 1);
    b = std::clamp(b, 0, g.n(1) - 1);
    k = std::clamp(k, 0, g.n(2) - 1);
    return cs[g.cell(a, b, k)];
  };
  double kappa = 0;
  std::array<Vec3, 8> n{};
  for (int v = 0; v < nv; ++v) {
    const int o[3] = {v & 1, (v >> 1) & 1, (v >> 2) & 1};  // vertex at the cell's low (0) or high (1) corner
    Vec3 grad{0, 0, 0};
    const int nc = dim == 3 ? 8 : 4;
    for (int w = 0; w < nc; ++w) {
      const int p[3] = {w & 1, (w >> 1) & 1, (w >> 2) & 1};  // the cells around the vertex
      const double val = at(id[0] + o[0] - 1 + p[0], id[1] + o[1] - 1 + p[1], dim == 3 ? id[2] + o[2] - 1 + p[2] : 0);
      for (int e = 0; e < dim; ++e) grad[e] += (p[e] ? val : -val) / ((nc / 2) * g.h(e));
    }
    const double m = std::sqrt(grad[0] * grad[0] + grad[1] * grad[1] + grad[2] * grad[2]);
    for (int e = 0; e < dim; ++e) n[v][e] = m > 0 ? -grad[e] / m : 0;
  }
  for (int e = 0; e < dim; ++e) {
    double hi = 0, lo = 0;
    for (int v = 0; v < nv; ++v) (((v >> e) & 1) ? hi : lo) += n[v][e];
    kappa += (hi - lo) / ((nv / 2) * g.h(e));
  }
  return kappa;
}

std::vector<double> smoothed_fraction(const FlowGrid& g, const std::vector<double>& c) {
  std::vector<double> a = c, b(c.size());
  for (int e = 0; e < g.dim(); ++e) {
    const std::size_t st = g.cell_stride(e);
    for_each_cell(g, [&](int i, int j, int k, std::size_t q) {
      const int id[3] = {i, j, k};
      const double lo = id[e] > 0 ? a[q - st] : a[q], hi = id[e] + 1 < g.n(e) ? a[q + st] : a[q];
      b[q] = 0.25 * lo + 0.5 * a[q] + 0.25 * hi;
    });
    std::swap(a, b);
  }
  return a;
}

}  // namespace

CurvatureField interface_curvature(const FlowGrid& g, const std::vector<double>& c,
                                   const std::function<double(const Vec3&)>& prescribed) {
  const int dim = g.dim(), n0 = g.n(0), n1 = g.n(1), n2 = g.n(2);
  CurvatureField out;
  out.kappa.assign(g.cell_count(), 0.0);
  out.source.assign(g.cell_count(), CurvatureSource::kNone);
  std::vector<unsigned char> band(g.cell_count(), 0);
  for_each_cell(g, [&](int i, int j, int k, std::size_t q) { band[q] = interface_cell(g, c, i, j, k); });

  if (prescribed) {
    for_each_cell(g, [&](int i, int j, int k, std::size_t q) {
      if (!band[q]) return;
      out.kappa[q] = prescribed({g.xc(0, i), g.xc(1, j), dim == 3 ? g.xc(2, k) : 0.0});
      out.source[q] = CurvatureSource::kPrescribed;
    });
    return out;
  }

  // 1. Height functions, the direction of the largest Youngs normal component first.
  for_each_cell_uneven(g, [&](int i, int j, int k, std::size_t q) {
        if (!band[q]) return;
        const Vec3 m = youngs_normal(g, c, i, j, k);
        int order[3] = {0, 1, 2};
        for (int a = 1; a < dim; ++a)  // insertion sort by |m_d|, largest first
          for (int b = a; b > 0 && std::abs(m[order[b]]) > std::abs(m[order[b - 1]]); --b)
            std::swap(order[b], order[b - 1]);
        const int id[3] = {i, j, k};
        for (int r = 0; r < dim; ++r) {
          const int d = order[r];
          if (m[d] == 0) break;
          double kappa;
          if (height_curvature(g, c, id, d, m[d] > 0 ? 1 : -1, kappa)) {
            out.kappa[q] = kappa;
            out.source[q] = CurvatureSource::kHeight;
            break;
          }
        }
      });

  // 2. Mean of the neighbouring height-function curvatures; 3. smoothed-normal divergence.
  std::vector<double> cs;
  bool need_smooth = false;
  for (std::size_t q = 0; q < band.size() && !need_smooth; ++q)
    need_smooth = band[q] && out.source[q] == CurvatureSource::kNone;
  if (!need_smooth) return out;
  cs = smoothed_fraction(g, c);
  const std::vector<double> kh = out.kappa;
  const std::vector<CurvatureSource> sh = out.source;
  for_each_cell_uneven(g, [&](int i, int j, int k, std::size_t q) {
        if (!band[q] || sh[q] != CurvatureSource::kNone) return;
        double sum = 0;
        int cnt = 0;
        for (int dk = (dim == 3 ? -1 : 0); dk <= (dim == 3 ? 1 : 0); ++dk)
          for (int dj = -1; dj <= 1; ++dj)
            for (int di = -1; di <= 1; ++di) {
              const int a = i + di, b = j + dj, e = k + dk;
              if (a < 0 || a >= n0 || b < 0 || b >= n1 || e < 0 || e >= n2) continue;
              const std::size_t nb = g.cell(a, b, e);
              if (sh[nb] == CurvatureSource::kHeight) {
                sum += kh[nb];
                ++cnt;
              }
            }
        const int id[3] = {i, j, k};
        if (cnt > 0) {
          out.kappa[q] = sum / cnt;
          out.source[q] = CurvatureSource::kNeighbours;
        } else {
          out.kappa[q] = smoothed_normal_curvature(g, cs, id);
          out.source[q] = CurvatureSource::kSmoothedNormal;
        }
      });
  return out;
}

std::array<std::vector<double>, 3> surface_tension_force(const FlowGrid& g, const std::vector<double>& c,
                                                         const CurvatureField& cv, double sigma) {
  std::array<std::vector<double>, 3> f;
  for (int d = 0; d < 3; ++d) f[d].assign(g.face_count(d), 0.0);
  for (int d = 0; d < g.dim(); ++d) {
    const std::size_t cs = g.cell_stride(d);
    const double hd = g.h(d);
    for_each_face(g, d, [&](int i, int j, int k, std::size_t face) {
          if (!g.active_face(d, face)) return;
          const std::size_t hi = g.cell(i, j, k), lo = hi - cs;
          const double dc = c[hi] - c[lo];
          if (dc == 0) return;
          const bool a = cv.source[lo] != CurvatureSource::kNone, b = cv.source[hi] != CurvatureSource::kNone;
          const double kappa = a && b ? 0.5 * (cv.kappa[lo] + cv.kappa[hi]) : a ? cv.kappa[lo] : b ? cv.kappa[hi] : 0.0;
          f[d][face] = sigma * kappa * dc / hd;
        });
  }
  return f;
}

double capillary_dt(double h_min, double rho_liquid, double rho_gas, double sigma) {
  if (!(sigma > 0)) return std::numeric_limits<double>::infinity();
  return std::sqrt(0.5 * (rho_liquid + rho_gas) * h_min * h_min * h_min / (2 * M_PI * sigma));
}

double capillary_dt(const FlowGrid& g, double rho_liquid, double rho_gas, double sigma) {
  double h = g.h(0);
  for (int d = 1; d < g.dim(); ++d) h = std::min(h, g.h(d));
  return capillary_dt(h, rho_liquid, rho_gas, sigma);
}

}  // namespace fsdyn::slosh
