// Geometric VOF advection (specs/seed-sloshing-cfd.md 8.2 item 3): PLIC reconstruction with Youngs normals
// and direction-split flux polygons, made conservative by Weymouth & Yue (2010): each 1D sweep adds
// c_c dt d(u_d)/dx_d with c_c = H(c^n - 1/2) frozen over the step, so the sweeps sum to c_c div(u) = 0.
#include <algorithm>
#include <cmath>

#include "solvers/slosh/plic.h"
#include "solvers/slosh/slosh_solver.h"

namespace fsdyn::slosh {
namespace {
constexpr double kPure = 1e-12;  // |c| or |1 - c| below this: a pure cell, no reconstruction
}

Vec3 youngs_normal(const FlowGrid& g, const std::vector<double>& c, int i, int j, int k) {
  const int nx = g.n(0), ny = g.n(1), nz = g.n(2);
  const std::size_t centre = g.cell(i, j, k);
  auto val = [&](int a, int b, int cc) {
    if (a < 0 || a >= nx || b < 0 || b >= ny || cc < 0 || cc >= nz) return c[centre];
    const std::size_t q = g.cell(a, b, cc);
    return g.open(q) > 0 ? c[q] : c[centre];
  };
  Vec3 m{0, 0, 0};
  if (g.dim() == 2) {
    // 3x3 Youngs stencil: weights 1-2-1 across the difference direction.
    for (int s = -1; s <= 1; ++s) {
      const double w = s == 0 ? 2.0 : 1.0;
      m[0] -= w * (val(i + 1, j + s, k) - val(i - 1, j + s, k));
      m[1] -= w * (val(i + s, j + 1, k) - val(i + s, j - 1, k));
    }
  } else {
    for (int s = -1; s <= 1; ++s)
      for (int q = -1; q <= 1; ++q) {
        const double w = (s == 0 ? 2.0 : 1.0) * (q == 0 ? 2.0 : 1.0);
        m[0] -= w * (val(i + 1, j + s, k + q) - val(i - 1, j + s, k + q));
        m[1] -= w * (val(i + s, j + 1, k + q) - val(i + s, j - 1, k + q));
        m[2] -= w * (val(i + s, j + q, k + 1) - val(i + s, j + q, k - 1));
      }
  }
  return m;
}

double advect_volume_fraction(const FlowGrid& g, std::vector<double>& c, const std::array<std::vector<double>, 3>& u,
                              double dt, int sweep_offset) {
  const int dim = g.dim();
  const int nx = g.n(0), ny = g.n(1), nz = g.n(2);
  const std::size_t ncell = g.cell_count();
  std::vector<unsigned char> cc(ncell);
  for (std::size_t q = 0; q < ncell; ++q) cc[q] = c[q] > 0.5 ? 1 : 0;
  std::vector<Vec3> normal(ncell);
  std::vector<double> alpha(ncell);
  double clipped = 0;
  for (int sweep = 0; sweep < dim; ++sweep) {
    const int d = (sweep + sweep_offset) % dim;
    const double hd = g.h(d), area = g.face_area(d), vol = g.cell_volume();
    // Reconstruction in the cells that hold an interface.
#pragma omp parallel for collapse(2) schedule(static)
    for (int k = 0; k < nz; ++k)
      for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) {
          const std::size_t q = g.cell(i, j, k);
          if (c[q] <= kPure || c[q] >= 1 - kPure) continue;
          Vec3 m = youngs_normal(g, c, i, j, k);
          double s = std::abs(m[0]) + std::abs(m[1]) + std::abs(m[2]);
          if (s < 1e-12) { normal[q] = {0, 0, 0}; continue; }
          // Cell-unit normal scaled to physical aspect: m . x in cell units with x_d in [0, 1].
          for (int e = 0; e < 3; ++e) m[e] = m[e] / g.h(e) * g.h(e);
          for (double& x : m) x /= s;
          normal[q] = m;
          alpha[q] = plic_alpha(m, c[q], dim);
        }
    // Fluxes through the d-faces (volume, m^3).
    std::vector<double> flux(g.face_count(d), 0.0);
    const int f0 = g.fn(d, 0), f1 = g.fn(d, 1), f2 = g.fn(d, 2);
    const std::size_t cs = g.cell_stride(d);
#pragma omp parallel for collapse(2) schedule(static)
    for (int k = 0; k < f2; ++k)
      for (int j = 0; j < f1; ++j)
        for (int i = 0; i < f0; ++i) {
          const std::size_t f = g.face(d, i, j, k);
          if (!g.active_face(d, f)) continue;
          const double U = u[d][f];
          if (U == 0) continue;
          const std::size_t hi = g.cell(i, j, k), lo = hi - cs;
          const std::size_t donor = U > 0 ? lo : hi;
          const double s = std::min(std::abs(U) * dt / hd, 1.0);
          const double cd = c[donor];
          double frac;
          if (cd <= kPure) frac = 0;
          else if (cd >= 1 - kPure) frac = 1;
          else {
            const Vec3& m = normal[donor];
            if (m[0] == 0 && m[1] == 0 && m[2] == 0) frac = cd;
            else frac = U > 0 ? plic_sub_volume(m, alpha[donor], dim, d, 1 - s, 1)
                              : plic_sub_volume(m, alpha[donor], dim, d, 0, s);
          }
          flux[f] = g.aperture(d, f) * U * dt * area * frac;
        }
    // Conservative update with the Weymouth-Yue divergence term.
    const std::size_t fs = g.face_stride(d, d);
    double clip_sweep = 0;
#pragma omp parallel for collapse(2) schedule(static) reduction(+ : clip_sweep)
    for (int k = 0; k < nz; ++k)
      for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) {
          const std::size_t q = g.cell(i, j, k);
          const double o = g.open(q);
          if (o <= 0) continue;
          const std::size_t flo = g.face(d, i, j, k), fhi = flo + fs;
          const double div = (g.aperture(d, fhi) * u[d][fhi] - g.aperture(d, flo) * u[d][flo]) * dt * area;
          double v = c[q] * o * vol - (flux[fhi] - flux[flo]) + cc[q] * div;
          double cn = v / (o * vol);
          if (cn < 0) { clip_sweep += -cn * o * vol; cn = 0; }
          else if (cn > 1) { clip_sweep += (cn - 1) * o * vol; cn = 1; }
          c[q] = cn;
        }
    clipped += clip_sweep;
  }
  return clipped;
}

}  // namespace fsdyn::slosh
