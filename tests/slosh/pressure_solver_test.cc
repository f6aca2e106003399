// MG-preconditioned CG (solvers/slosh/pressure_solver.h) against an independent formulation: the same
// conductance matrix assembled explicitly and solved by Eigen's sparse LDLT (one pressure pinned, the
// null space removed by comparing differences). Also: iteration counts that do not grow with the grid
// (the property multigrid buys, spec 8.1 "CSIP" row) for a density ratio of 1000.
#include <gtest/gtest.h>

#include <Eigen/Sparse>
#include <cmath>
#include <random>

#include "solvers/slosh/pressure_solver.h"

namespace fsdyn::slosh {
namespace {

// Conductances of a two-layer medium (density 1000 below y = 0.37 L, 1 above), random apertures.
std::array<std::vector<double>, 3> layered(const FlowGrid& g, bool random_apertures, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> ap(0.2, 1.0);
  std::array<std::vector<double>, 3> t;
  for (int d = 0; d < 3; ++d) {
    t[d].assign(g.face_count(d), 0.0);
    if (d >= g.dim()) continue;
    for (int k = 0; k < g.fn(d, 2); ++k)
      for (int j = 0; j < g.fn(d, 1); ++j)
        for (int i = 0; i < g.fn(d, 0); ++i) {
          const int id[3] = {i, j, k};
          if (id[d] == 0 || id[d] == g.n(d)) continue;
          const double y = d == 1 ? g.xf(1, j) : g.xc(1, j);
          const double rho = y < 0.37 ? 1000.0 : 1.0;
          t[d][g.face(d, i, j, k)] = (random_apertures ? ap(rng) : 1.0) * g.face_area(d) / (rho * g.h(d));
        }
  }
  return t;
}

FlowGrid square_grid(int n, int nz = 1) {
  GridBox b;
  b.nx = n;
  b.ny = n;
  b.nz = nz;
  b.dx = b.dy = 1.0 / n;
  b.dz = nz > 1 ? 1.0 / nz : 1.0;
  return FlowGrid(make_box_geometry(b));
}

TEST(PressureSolver, MatchesDirectSparseSolve) {
  for (int nz : {1, 8}) {
    const FlowGrid g = square_grid(nz > 1 ? 8 : 24, nz);
    const auto t = layered(g, true, 5);
    PressureSolver ps(g);
    ps.set_conductances(t);
    const std::size_t n = g.cell_count();
    std::vector<double> b(n), p(n, 0.0);
    std::mt19937 rng(1);
    std::normal_distribution<double> nd;
    double s = 0;
    for (auto& x : b) s += (x = nd(rng));
    for (auto& x : b) x -= s / n;
    const auto st = ps.solve(b, p, 1e-11, 500);
    ASSERT_TRUE(st.converged);
    // Direct solve with p_0 = 0 (replace row 0 by the pin).
    std::vector<Eigen::Triplet<double>> trip;
    std::vector<double> diag(n, 0.0);
    for (int d = 0; d < g.dim(); ++d)
      for (int k = 0; k < g.fn(d, 2); ++k)
        for (int j = 0; j < g.fn(d, 1); ++j)
          for (int i = 0; i < g.fn(d, 0); ++i) {
            const int id[3] = {i, j, k};
            if (id[d] == 0 || id[d] == g.n(d)) continue;
            const double tf = t[d][g.face(d, i, j, k)];
            const std::size_t hi = g.cell(i, j, k), lo = hi - g.cell_stride(d);
            diag[hi] += tf;
            diag[lo] += tf;
            if (hi != 0 && lo != 0) {  // row and column 0 belong to the pin
              trip.emplace_back(hi, lo, -tf);
              trip.emplace_back(lo, hi, -tf);
            }
          }
    for (std::size_t c = 1; c < n; ++c) trip.emplace_back(c, c, diag[c]);
    trip.emplace_back(0, 0, 1.0);
    Eigen::SparseMatrix<double> A(n, n);
    A.setFromTriplets(trip.begin(), trip.end());
    Eigen::VectorXd rhs(n);
    for (std::size_t c = 0; c < n; ++c) rhs[c] = b[c];
    rhs[0] = 0;
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(A);
    const Eigen::VectorXd x = ldlt.solve(rhs);
    double scale = 0;
    for (std::size_t c = 0; c < n; ++c) scale = std::max(scale, std::abs(x[c]));
    for (std::size_t c = 0; c < n; ++c) EXPECT_NEAR(p[c] - p[0], x[c], 1e-8 * scale) << "cell " << c;
  }
}

TEST(PressureSolver, IterationsDoNotGrowWithGrid) {
  int its[2];
  for (int m = 0; m < 2; ++m) {
    const FlowGrid g = square_grid(m == 0 ? 64 : 256);
    PressureSolver ps(g);
    ps.set_conductances(layered(g, false, 2));
    std::vector<double> b(g.cell_count()), p(g.cell_count(), 0.0);
    for (int j = 0; j < g.n(1); ++j)
      for (int i = 0; i < g.n(0); ++i)
        b[g.cell(i, j, 0)] = std::sin(2 * M_PI * g.xc(0, i)) * std::cos(3 * M_PI * g.xc(1, j)) * g.cell_volume();
    double bmax = 0;
    for (double x : b) bmax = std::max(bmax, std::abs(x));
    const auto st = ps.solve(b, p, 1e-10 * bmax, 500);
    ASSERT_TRUE(st.converged);
    its[m] = st.iterations;
  }
  // Reference: a 16x larger grid; plain CG would need ~4x the iterations. MG-PCG: at most +50 %.
  EXPECT_LE(its[1], 1.5 * its[0] + 2) << its[0] << " -> " << its[1];
  EXPECT_LE(its[1], 40);
}

}  // namespace
}  // namespace fsdyn::slosh
