#include "solvers/slosh/pressure_solver.h"

#include <algorithm>
#include <cmath>

#include "solvers/slosh/grid_loops.h"

namespace fsdyn::slosh {
namespace {
// Red-black Gauss-Seidel sweeps before and after each coarse correction: V(2,2) measured 0.80 us/cell/step
// on the 80^2 dam break, against 1.07 for V(1,1) (12.5 CG iterations) and 0.88 for V(3,3).
constexpr int kSweeps = 2;
}  // namespace

PressureSolver::PressureSolver(const FlowGrid& grid) : dim_(grid.dim()) {
  Level fine;
  fine.n = {grid.n(0), grid.n(1), grid.n(2)};
  levels_.push_back(std::move(fine));
  // Coarsen while some direction still has more than 2 cells and the level has more than 16 cells.
  for (;;) {
    const Level& f = levels_.back();
    if (f.cells() <= 16) break;
    Level c;
    bool coarsened = false;
    for (int d = 0; d < 3; ++d) {
      c.n[d] = f.n[d] > 1 ? (f.n[d] + 1) / 2 : 1;
      coarsened |= c.n[d] != f.n[d];
    }
    if (!coarsened) break;
    levels_.push_back(std::move(c));
  }
  for (auto& l : levels_) {
    for (int d = 0; d < 3; ++d) {
      const std::size_t nf = std::size_t(l.n[0] + (d == 0)) * (l.n[1] + (d == 1)) * (l.n[2] + (d == 2));
      l.t[d].assign(nf, 0.0);
    }
    l.diag.assign(l.cells(), 0.0);
    l.x.assign(l.cells(), l.guard());
    l.b.assign(l.cells(), 0.0);
    l.r.assign(l.cells(), 0.0);
  }
}

void PressureSolver::set_conductances(const std::array<std::vector<double>, 3>& t) {
  for (int d = 0; d < 3; ++d) levels_[0].t[d] = t[d];
  for (std::size_t l = 1; l < levels_.size(); ++l) {
    const Level& f = levels_[l - 1];
    Level& c = levels_[l];
    for (int d = 0; d < 3; ++d) {
      const int c0 = c.n[0] + (d == 0), c1 = c.n[1] + (d == 1), c2 = c.n[2] + (d == 2);
      for_each_point(c0, c1, c2, [&](int I, int J, int K, std::size_t) {
            const int idx[3] = {I, J, K};
            double sum = 0;
            bool boundary = idx[d] == 0 || idx[d] == c.n[d];
            if (!boundary) {
              // Fine faces across this coarse face: index 2I along d, 2J and 2J+1 along the others.
              int lo[3], hi[3];
              for (int e = 0; e < 3; ++e) {
                if (e == d) { lo[e] = hi[e] = 2 * idx[e]; continue; }
                if (c.n[e] == f.n[e]) { lo[e] = hi[e] = idx[e]; continue; }
                lo[e] = 2 * idx[e];
                hi[e] = std::min(2 * idx[e] + 1, f.n[e] - 1);
              }
              for (int k = lo[2]; k <= hi[2]; ++k)
                for (int j = lo[1]; j <= hi[1]; ++j)
                  for (int i = lo[0]; i <= hi[0]; ++i) sum += f.t[d][f.fidx(d, i, j, k)];
              const bool coarsened = c.n[d] != f.n[d];
              sum *= coarsened ? 0.5 : 1.0;
            }
            c.t[d][c.fidx(d, I, J, K)] = sum;
          });
    }
  }
  for (auto& l : levels_) {
    for_each_point(l.n[0], l.n[1], l.n[2], [&](int i, int j, int k, std::size_t q) {
          double s = l.t[0][l.fidx(0, i, j, k)] + l.t[0][l.fidx(0, i + 1, j, k)] + l.t[1][l.fidx(1, i, j, k)] +
                     l.t[1][l.fidx(1, i, j + 1, k)];
          if (l.n[2] > 1 || dim_ == 3) s += l.t[2][l.fidx(2, i, j, k)] + l.t[2][l.fidx(2, i, j, k + 1)];
          l.diag[q] = s;
        });
  }
}

void PressureSolver::apply(const std::vector<double>& x, std::vector<double>& y) {
  q_.assign(levels_[0].cells(), levels_[0].guard());
  std::copy(x.begin(), x.end(), q_.data());
  apply_level(0, q_.data(), y.data());
}

// Rows of y = A x, branch-free: the boundary conductances are zero (Padded). The terms are added in the
// order of the faces (x-, x+, y-, y+, z-, z+), as the solver always did.
template <bool kThreeD>
void PressureSolver::apply_rows(const Level& l, const double* x, double* y) const {
  const int nx = l.n[0], ny = l.n[1], nz = l.n[2];
  const std::size_t sy = nx, sz = std::size_t(nx) * ny;
  const double *t0 = l.t[0].data(), *t1 = l.t[1].data(), *t2 = l.t[2].data(), *dg = l.diag.data();
  for_each_row(ny, nz, l.cells(), [&](int j, int k) {
    const std::size_t c0 = sy * j + sz * k, f0 = std::size_t(nx + 1) * (j + std::size_t(ny) * k),
                      f1 = std::size_t(nx) * (j + std::size_t(ny + 1) * k);
    for (int i = 0; i < nx; ++i) {
      const std::size_t c = c0 + i;
      double s = dg[c] * x[c];
      s -= t0[f0 + i] * x[c - 1];
      s -= t0[f0 + i + 1] * x[c + 1];
      s -= t1[f1 + i] * x[c - sy];
      s -= t1[f1 + i + sy] * x[c + sy];
      if constexpr (kThreeD) {
        s -= t2[c] * x[c - sz];
        s -= t2[c + sz] * x[c + sz];
      }
      y[c] = s;
    }
  });
}

void PressureSolver::apply_level(int li, const double* x, double* y) const {
  const Level& l = levels_[li];
  if (l.n[2] > 1) apply_rows<true>(l, x, y);
  else apply_rows<false>(l, x, y);
}

// One red-black Gauss-Seidel pass over the cells of one colour; closed cells (no conductance) keep x.
template <bool kThreeD>
void PressureSolver::smooth_colour(Level& l, int colour) {
  const int nx = l.n[0], ny = l.n[1], nz = l.n[2];
  const std::size_t sy = nx, sz = std::size_t(nx) * ny;
  const double *t0 = l.t[0].data(), *t1 = l.t[1].data(), *t2 = l.t[2].data(), *dg = l.diag.data();
  const double* b = l.b.data();
  double* x = l.x.data();
  for_each_row(ny, nz, l.cells(), [&](int j, int k) {
    const std::size_t c0 = sy * j + sz * k, f0 = std::size_t(nx + 1) * (j + std::size_t(ny) * k),
                      f1 = std::size_t(nx) * (j + std::size_t(ny + 1) * k);
    for (int i = (j + k + colour) % 2; i < nx; i += 2) {
      const std::size_t c = c0 + i;
      if (dg[c] <= 0) continue;
      double s = b[c];
      s += t0[f0 + i] * x[c - 1];
      s += t0[f0 + i + 1] * x[c + 1];
      s += t1[f1 + i] * x[c - sy];
      s += t1[f1 + i + sy] * x[c + sy];
      if constexpr (kThreeD) {
        s += t2[c] * x[c - sz];
        s += t2[c + sz] * x[c + sz];
      }
      x[c] = s / dg[c];
    }
  });
}

void PressureSolver::smooth(int li, int colour_first, int sweeps) {
  Level& l = levels_[li];
  for (int s = 0; s < sweeps; ++s)
    for (int pass = 0; pass < 2; ++pass) {
      const int colour = (colour_first + pass) % 2;
      if (l.n[2] > 1) smooth_colour<true>(l, colour);
      else smooth_colour<false>(l, colour);
    }
}

void PressureSolver::vcycle(int li) {
  Level& l = levels_[li];
  std::fill(l.x.data(), l.x.data() + l.cells(), 0.0);
  if (li + 1 == static_cast<int>(levels_.size())) {
    for (int s = 0; s < 20; ++s) {  // symmetric sweeps: red-black then black-red
      smooth(li, 0, 1);
      smooth(li, 1, 1);
    }
    return;
  }
  smooth(li, 0, kSweeps);
  apply_level(li, l.x.data(), l.r.data());
  Level& c = levels_[li + 1];
  const int nx = l.n[0], ny = l.n[1], nz = l.n[2];
  const int rx = c.n[0] != nx ? 2 : 1, ry = c.n[1] != ny ? 2 : 1, rz = c.n[2] != nz ? 2 : 1;
  // Restriction: each coarse cell sums the residuals of its aggregate (in fine-cell order). The aggregate
  // widths are 1 or 2, so fine index / width is a shift.
  const int sx = rx - 1, sy = ry - 1, sz = rz - 1;
  const double *lb = l.b.data(), *lr = l.r.data();
  for_each_point(c.n[0], c.n[1], c.n[2], [&](int I, int J, int K, std::size_t cc) {
    double sum = 0;
    const int i0 = I << sx, i1 = std::min(i0 + rx, nx), j1 = std::min((J << sy) + ry, ny),
              k1 = std::min((K << sz) + rz, nz);
    for (int k = K << sz; k < k1; ++k)
      for (int j = J << sy; j < j1; ++j) {
        const std::size_t row = std::size_t(nx) * (j + std::size_t(ny) * k);
        for (int i = i0; i < i1; ++i) sum += lb[row + i] - lr[row + i];
      }
    c.b[cc] = sum;
  });
  vcycle(li + 1);
  // Prolongation: piecewise constant over the aggregate.
  const double* xc = c.x.data();
  double* x = l.x.data();
  for_each_row(ny, nz, l.cells(), [&](int j, int k) {
    const std::size_t row = std::size_t(nx) * (j + std::size_t(ny) * k);
    const double* xr = xc + std::size_t(c.n[0]) * ((j >> sy) + std::size_t(c.n[1]) * (k >> sz));
    for (int i = 0; i < nx; ++i) x[row + i] += xr[i >> sx];
  });
  smooth(li, 1, kSweeps);
}

PressureSolveStats PressureSolver::solve(std::vector<double> b, std::vector<double>& p, double abs_tol,
                                         int max_iter) {
  const Level& f = levels_[0];
  const std::size_t n = f.cells();
  double sum = 0;
  std::size_t active = 0;
  for (std::size_t c = 0; c < n; ++c)
    if (f.diag[c] > 0) { sum += b[c]; ++active; }
  const double mean = active ? sum / double(active) : 0.0;
  for_each_index(n, [&](std::size_t c) { b[c] = f.diag[c] > 0 ? b[c] - mean : 0.0; });

  // The CG residual r is the fine level's right side and the preconditioned residual z its V-cycle
  // correction, so the V-cycle reads and writes them in place.
  double* r = levels_[0].b.data();
  double* z = levels_[0].x.data();
  ap_.resize(n);
  std::vector<double>& ap = ap_;
  if (q_.storage.size() != n + 2 * f.guard()) q_.assign(n, f.guard());
  double* q = q_.data();
  std::copy(p.begin(), p.end(), q);
  apply_level(0, q, ap.data());
  double rmax = max_over(n, [&](std::size_t c) {
    r[c] = b[c] - ap[c];
    return std::abs(r[c]);
  });
  PressureSolveStats st;
  st.residual = rmax;
  if (rmax <= abs_tol) { st.converged = true; return st; }
  vcycle(0);
  std::copy(z, z + n, q);
  double rz = sum_over(n, [&](std::size_t c) { return r[c] * z[c]; });
  for (int it = 1; it <= max_iter; ++it) {
    apply_level(0, q, ap.data());
    const double qap = sum_over(n, [&](std::size_t c) { return q[c] * ap[c]; });
    if (!(qap > 0)) break;
    const double alpha = rz / qap;
    rmax = max_over(n, [&](std::size_t c) {
      p[c] += alpha * q[c];
      r[c] -= alpha * ap[c];
      return std::abs(r[c]);
    });
    st.iterations = it;
    st.residual = rmax;
    if (!std::isfinite(rmax)) break;
    if (rmax <= abs_tol) { st.converged = true; break; }
    vcycle(0);
    const double rz_new = sum_over(n, [&](std::size_t c) { return r[c] * z[c]; });
    const double beta = rz_new / rz;
    rz = rz_new;
    for_each_index(n, [&](std::size_t c) { q[c] = z[c] + beta * q[c]; });
  }
  return st;
}

}  // namespace fsdyn::slosh
