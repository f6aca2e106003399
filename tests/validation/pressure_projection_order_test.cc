// Order of accuracy of the sloshing solver's pressure solver (PressureSolver, solvers/slosh/pressure_solver.h;
// the projection's Poisson equation of docs/reference/sloshing-cfd.md 8.2 item 6) on a manufactured
// variable-coefficient problem with the solver's own wall condition (zero normal flux):
//   div(beta grad p) = f on the unit square,  beta = 1 + x y / 2 (as 1/rho of a smoothly stratified fluid),
//   p = cos(pi x) cos(pi y)  (dp/dn = 0 on every wall), f from p and beta in closed form below.
// The solver's conductance form (A p)_c = sum_f T_f (p_c - p_nb), T_f = beta_f A_f / h_f, is -h^2 times the
// five-point operator in 2D, so b_c = -h^2 f(x_c). Reference: the manufactured p; error: max |p - p_exact|
// over cells after removing each one's mean (p is defined up to a constant). Grids 16, 32, 64.
// Tolerance: the five-point flux form is second order for smooth beta; asserted >= 1.9 (measured 2.00).
// Label validation (well under 1 s).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "solvers/slosh/pressure_solver.h"
#include "tests/validation/observed_order.h"

namespace fsdyn::slosh {
namespace {

constexpr double kPi = std::numbers::pi;

double beta(double x, double y) { return 1 + 0.5 * x * y; }
double p_exact(double x, double y) { return std::cos(kPi * x) * std::cos(kPi * y); }
// f = d/dx(beta p_x) + d/dy(beta p_y) for the p and beta above.
double rhs(double x, double y) {
  const double sx = std::sin(kPi * x), cx = std::cos(kPi * x), sy = std::sin(kPi * y), cy = std::cos(kPi * y);
  return 0.5 * y * (-kPi * sx * cy) + 0.5 * x * (-kPi * cx * sy) - 2 * kPi * kPi * beta(x, y) * cx * cy;
}

double max_error(int n) {
  GridBox b;
  b.nx = b.ny = n;
  b.nz = 1;
  b.dx = b.dy = 1.0 / n;
  b.dz = 1;
  const FlowGrid g(make_box_geometry(b));
  std::array<std::vector<double>, 3> t;
  for (int d = 0; d < 3; ++d) t[d].assign(g.face_count(d), 0.0);
  for (int j = 0; j < n; ++j)
    for (int i = 1; i < n; ++i) t[0][g.face(0, i, j, 0)] = beta(g.xf(0, i), g.xc(1, j)) * g.face_area(0) / g.h(0);
  for (int j = 1; j < n; ++j)
    for (int i = 0; i < n; ++i) t[1][g.face(1, i, j, 0)] = beta(g.xc(0, i), g.xf(1, j)) * g.face_area(1) / g.h(1);
  PressureSolver ps(g);
  ps.set_conductances(t);
  std::vector<double> rhs_b(g.cell_count()), p(g.cell_count(), 0.0), pe(g.cell_count());
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      rhs_b[g.cell(i, j, 0)] = -g.h(0) * g.h(1) * rhs(g.xc(0, i), g.xc(1, j));
      pe[g.cell(i, j, 0)] = p_exact(g.xc(0, i), g.xc(1, j));
    }
  const auto st = ps.solve(rhs_b, p, 1e-13, 1000);
  EXPECT_TRUE(st.converged) << "n = " << n << ": residual " << st.residual << " after " << st.iterations;
  double mp = 0, me = 0;
  for (std::size_t q = 0; q < p.size(); ++q) mp += p[q], me += pe[q];
  mp /= double(p.size());
  me /= double(p.size());
  double e = 0;
  for (std::size_t q = 0; q < p.size(); ++q) e = std::max(e, std::abs((p[q] - mp) - (pe[q] - me)));
  return e;
}

TEST(PressureProjectionOrder, ManufacturedVariableCoefficientPoissonIsSecondOrder) {
  std::vector<double> h, e;
  for (int n : {16, 32, 64}) h.push_back(1.0 / n), e.push_back(max_error(n));
  const double p = validation::observed_order(h, e);
  const auto pp = validation::pairwise_orders(h, e);
  std::printf("pressure Poisson: max errors %.3e %.3e %.3e (16, 32, 64); orders %.2f %.2f, fit %.2f\n", e[0], e[1],
              e[2], pp[0], pp[1], p);
  EXPECT_GE(p, 1.9);
}

}  // namespace
}  // namespace fsdyn::slosh
