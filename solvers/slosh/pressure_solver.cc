#include "solvers/slosh/pressure_solver.h"

#include <algorithm>
#include <cmath>

namespace fsdyn::slosh {
namespace {
// Levels below this many cells run serially: a parallel region costs two futex round trips (tens of
// microseconds in a VM), more than a sweep over a few thousand cells (docs/slosh.md, Threads).
constexpr std::size_t kParallelCells = 16384;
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
    l.x.assign(l.cells(), 0.0);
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
#pragma omp parallel for collapse(2) schedule(static)
      for (int K = 0; K < c2; ++K)
        for (int J = 0; J < c1; ++J)
          for (int I = 0; I < c0; ++I) {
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
          }
    }
  }
  for (auto& l : levels_) {
#pragma omp parallel for collapse(2) schedule(static)
    for (int k = 0; k < l.n[2]; ++k)
      for (int j = 0; j < l.n[1]; ++j)
        for (int i = 0; i < l.n[0]; ++i) {
          double s = l.t[0][l.fidx(0, i, j, k)] + l.t[0][l.fidx(0, i + 1, j, k)] + l.t[1][l.fidx(1, i, j, k)] +
                     l.t[1][l.fidx(1, i, j + 1, k)];
          if (l.n[2] > 1 || dim_ == 3) s += l.t[2][l.fidx(2, i, j, k)] + l.t[2][l.fidx(2, i, j, k + 1)];
          l.diag[i + std::size_t(l.n[0]) * (j + std::size_t(l.n[1]) * k)] = s;
        }
  }
}

void PressureSolver::apply_level(int li, const std::vector<double>& x, std::vector<double>& y) const {
  const Level& l = levels_[li];
  const int nx = l.n[0], ny = l.n[1], nz = l.n[2];
  const std::size_t sy = nx, sz = std::size_t(nx) * ny;
#pragma omp parallel for collapse(2) schedule(static) if (sz * nz >= kParallelCells)
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const std::size_t c = i + sy * j + sz * k;
        double s = l.diag[c] * x[c];
        if (i > 0) s -= l.t[0][l.fidx(0, i, j, k)] * x[c - 1];
        if (i < nx - 1) s -= l.t[0][l.fidx(0, i + 1, j, k)] * x[c + 1];
        if (j > 0) s -= l.t[1][l.fidx(1, i, j, k)] * x[c - sy];
        if (j < ny - 1) s -= l.t[1][l.fidx(1, i, j + 1, k)] * x[c + sy];
        if (k > 0) s -= l.t[2][l.fidx(2, i, j, k)] * x[c - sz];
        if (k < nz - 1) s -= l.t[2][l.fidx(2, i, j, k + 1)] * x[c + sz];
        y[c] = s;
      }
}

void PressureSolver::smooth(int li, int colour_first, int sweeps) {
  Level& l = levels_[li];
  const int nx = l.n[0], ny = l.n[1], nz = l.n[2];
  const std::size_t sy = nx, sz = std::size_t(nx) * ny;
  for (int s = 0; s < sweeps; ++s)
    for (int pass = 0; pass < 2; ++pass) {
      const int colour = (colour_first + pass) % 2;
#pragma omp parallel for collapse(2) schedule(static) if (sz * nz >= kParallelCells)
      for (int k = 0; k < nz; ++k)
        for (int j = 0; j < ny; ++j)
          for (int i = (j + k + colour) % 2; i < nx; i += 2) {
            const std::size_t c = i + sy * j + sz * k;
            if (l.diag[c] <= 0) continue;
            double s = l.b[c];
            if (i > 0) s += l.t[0][l.fidx(0, i, j, k)] * l.x[c - 1];
            if (i < nx - 1) s += l.t[0][l.fidx(0, i + 1, j, k)] * l.x[c + 1];
            if (j > 0) s += l.t[1][l.fidx(1, i, j, k)] * l.x[c - sy];
            if (j < ny - 1) s += l.t[1][l.fidx(1, i, j + 1, k)] * l.x[c + sy];
            if (k > 0) s += l.t[2][l.fidx(2, i, j, k)] * l.x[c - sz];
            if (k < nz - 1) s += l.t[2][l.fidx(2, i, j, k + 1)] * l.x[c + sz];
            l.x[c] = s / l.diag[c];
          }
    }
}

void PressureSolver::vcycle(int li) {
  Level& l = levels_[li];
  if (li + 1 == static_cast<int>(levels_.size())) {
    std::fill(l.x.begin(), l.x.end(), 0.0);
    for (int s = 0; s < 20; ++s) {  // symmetric sweeps: red-black then black-red
      smooth(li, 0, 1);
      smooth(li, 1, 1);
    }
    return;
  }
  std::fill(l.x.begin(), l.x.end(), 0.0);
  smooth(li, 0, kSweeps);
  apply_level(li, l.x, l.r);
  Level& c = levels_[li + 1];
  std::fill(c.b.begin(), c.b.end(), 0.0);
  const int nx = l.n[0], ny = l.n[1], nz = l.n[2];
  const int rx = c.n[0] != nx ? 2 : 1, ry = c.n[1] != ny ? 2 : 1, rz = c.n[2] != nz ? 2 : 1;
  // Restriction (sum over the aggregate), serial over coarse rows to avoid write races.
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const std::size_t f = i + std::size_t(nx) * (j + std::size_t(ny) * k);
        const std::size_t cc = i / rx + std::size_t(c.n[0]) * (j / ry + std::size_t(c.n[1]) * (k / rz));
        c.b[cc] += l.b[f] - l.r[f];
      }
  vcycle(li + 1);
#pragma omp parallel for collapse(2) schedule(static) if (l.cells() >= kParallelCells)
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const std::size_t f = i + std::size_t(nx) * (j + std::size_t(ny) * k);
        const std::size_t cc = i / rx + std::size_t(c.n[0]) * (j / ry + std::size_t(c.n[1]) * (k / rz));
        l.x[f] += c.x[cc];
      }
  smooth(li, 1, kSweeps);
}

void PressureSolver::precondition(const std::vector<double>& r, std::vector<double>& z) {
  std::copy(r.begin(), r.end(), levels_[0].b.begin());
  vcycle(0);
  std::copy(levels_[0].x.begin(), levels_[0].x.end(), z.begin());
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
  for (std::size_t c = 0; c < n; ++c) b[c] = f.diag[c] > 0 ? b[c] - mean : 0.0;

  r_.resize(n);
  z_.resize(n);
  q_.resize(n);
  ap_.resize(n);
  std::vector<double>& r = r_;
  std::vector<double>& z = z_;
  std::vector<double>& q = q_;
  std::vector<double>& ap = ap_;
  apply(p, ap);
  double rmax = 0;
  for (std::size_t c = 0; c < n; ++c) {
    r[c] = b[c] - ap[c];
    rmax = std::max(rmax, std::abs(r[c]));
  }
  PressureSolveStats st;
  st.residual = rmax;
  if (rmax <= abs_tol) { st.converged = true; return st; }
  precondition(r, z);
  std::copy(z.begin(), z.end(), q.begin());
  double rz = 0;
#pragma omp parallel for reduction(+ : rz)
  for (std::size_t c = 0; c < n; ++c) rz += r[c] * z[c];
  for (int it = 1; it <= max_iter; ++it) {
    apply(q, ap);
    double qap = 0;
#pragma omp parallel for reduction(+ : qap)
    for (std::size_t c = 0; c < n; ++c) qap += q[c] * ap[c];
    if (!(qap > 0)) break;
    const double alpha = rz / qap;
    rmax = 0;
#pragma omp parallel for reduction(max : rmax)
    for (std::size_t c = 0; c < n; ++c) {
      p[c] += alpha * q[c];
      r[c] -= alpha * ap[c];
      rmax = std::max(rmax, std::abs(r[c]));
    }
    st.iterations = it;
    st.residual = rmax;
    if (!std::isfinite(rmax)) break;
    if (rmax <= abs_tol) { st.converged = true; break; }
    precondition(r, z);
    double rz_new = 0;
#pragma omp parallel for reduction(+ : rz_new)
    for (std::size_t c = 0; c < n; ++c) rz_new += r[c] * z[c];
    const double beta = rz_new / rz;
    rz = rz_new;
#pragma omp parallel for
    for (std::size_t c = 0; c < n; ++c) q[c] = z[c] + beta * q[c];
  }
  return st;
}

}  // namespace fsdyn::slosh
