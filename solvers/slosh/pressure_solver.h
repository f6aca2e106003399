// PressureSolver solves the variable-coefficient pressure Poisson equation of the projection step
// (docs/reference/sloshing-cfd.md 8.2 item 6), written in finite-volume "conductance" form on the cells of a
// FlowGrid:
//
//     (A p)_c = sum over faces f of c of T_f (p_c - p_nb(f)) = b_c,   T_f = dt a_f A_f / (rho_f h),
//
// with a_f the face aperture, so that walls (T = 0) and cut cells need no special rows. A is symmetric
// positive semi-definite (constants are its null space; b must sum to zero over each connected region).
//
// Method: conjugate gradients preconditioned by one symmetric geometric-multigrid V-cycle, matrix-free.
// Coarse levels aggregate 2 x 2 (x 2) cells (odd counts leave a single-cell layer) and take half the sum of
// the fine conductances across each coarse face, which is the rediscretised operator for a uniform
// coefficient and stays aperture-weighted for cut cells. Smoother: red-black Gauss-Seidel, red-black before
// and black-red after the coarse correction, so the V-cycle is a symmetric preconditioner as CG needs.
//
// Thread safety: one instance per solver run; solve() uses OpenMP threads inside.
#pragma once

#include <array>
#include <vector>

#include "solvers/slosh/flow_grid.h"

namespace fsdyn::slosh {

struct PressureSolveStats {
  int iterations = 0;
  double residual = 0;  // max |b - A p| at exit
  bool converged = false;
};

class PressureSolver {
 public:
  explicit PressureSolver(const FlowGrid& grid);

  // Sets the fine-level conductances T (one array per direction, d-face layout of FlowGrid; boundary faces
  // must be zero) and rebuilds the coarse levels.
  void set_conductances(const std::array<std::vector<double>, 3>& t);

  // Solves A p = b starting from p. Stops when max |b - A p| <= abs_tol or after max_iter iterations.
  // b is projected onto the range of A first (its mean over active cells is removed).
  PressureSolveStats solve(std::vector<double> b, std::vector<double>& p, double abs_tol, int max_iter);

  // y = A x on the fine level.
  void apply(const std::vector<double>& x, std::vector<double>& y);

  int level_count() const { return static_cast<int>(levels_.size()); }

 private:
  // Cell arrays that smoothing and apply_level read at the six neighbours are padded by `guard` entries on
  // each side (one row in 2D, one plane in 3D), so the stencil loops need no boundary tests: a neighbour
  // beyond the grid is read from the padding (zeros) or the adjacent row, always times a boundary
  // conductance, which is zero.
  struct Padded {
    std::vector<double> storage;
    std::size_t guard = 0;
    void assign(std::size_t cells, std::size_t g) { guard = g; storage.assign(cells + 2 * g, 0.0); }
    double* data() { return storage.data() + guard; }
    const double* data() const { return storage.data() + guard; }
  };
  struct Level {
    std::array<int, 3> n{1, 1, 1};
    std::array<std::vector<double>, 3> t;  // conductances on the faces of this level
    std::vector<double> diag;
    Padded x;                              // V-cycle correction
    std::vector<double> b, r;              // V-cycle right side and residual
    std::size_t cells() const { return std::size_t(n[0]) * n[1] * n[2]; }
    std::size_t guard() const { return n[2] > 1 ? std::size_t(n[0]) * n[1] : std::size_t(n[0]); }
    std::size_t fidx(int d, int i, int j, int k) const {
      const int f0 = n[0] + (d == 0), f1 = n[1] + (d == 1);
      return std::size_t(i) + std::size_t(f0) * (j + std::size_t(f1) * k);
    }
  };

  // y = A x on level l; x points into a Padded array of that level.
  void apply_level(int l, const double* x, double* y) const;
  template <bool kThreeD>
  void apply_rows(const Level& l, const double* x, double* y) const;
  void smooth(int l, int colour_first, int sweeps);
  template <bool kThreeD>
  void smooth_colour(Level& l, int colour);
  void vcycle(int l);

  int dim_;
  std::vector<Level> levels_;
  // CG work arrays, kept between solves: allocating and zeroing four cell arrays per step cost ~5 % of a
  // tank step (perf, 12 cells per radius).
  std::vector<double> ap_;
  Padded q_;  // the search direction (and the initial guess at the start), read by apply_level
};

}  // namespace fsdyn::slosh
