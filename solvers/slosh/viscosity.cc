// Implicit viscosity (docs/reference/sloshing-cfd.md 8.2 item 4): for each velocity component d, backward
// Euler
//   rho_f V (u - u*) / dt = sum_e [ mu A_e / h_e (u_{P+e} - u_P) ]_{faces},
// i.e. div(mu grad u), on the staggered control volume of the d-face P. The transpose part
// div(mu (grad u)^T) vanishes in each constant-viscosity phase and lives only at the interface; taken
// explicitly it is unstable there for viscous liquids (gas-side faces with mixed mu but gas density:
// nu_eff dt / h^2 >> 1, solvers/slosh/REQUESTS.md item 5), so it is left out (docs/slosh.md, "Limitations").
// Viscosities: cell value on the CV faces normal to d, the average of the 4 cells around the edge on the
// others; no-slip walls put the wall velocity at the wall (half a cell away), free-slip walls carry no
// shear. The symmetric positive definite system is solved matrix-free by Jacobi-preconditioned CG
// (diagonally dominant through rho V / dt).
#include <algorithm>
#include <cmath>

#include "solvers/slosh/grid_loops.h"
#include "solvers/slosh/slosh_solver.h"

namespace fsdyn::slosh {
namespace {

constexpr double kViscousTolerance = 1e-9;  // max |residual| relative to the largest term of the right side
constexpr int kMaxViscousIterations = 200;

}  // namespace

// Conductances mu A / h of the upper e-face of each d-control volume (gup), and the same where both control
// volumes carry unknowns (link, what the operator couples).
void SloshSolver::viscous_conductances(int d, const std::vector<double>& mu, ViscousSystem& s) const {
  const int dim = grid_.dim();
  const double vol = grid_.cell_volume();
  // Every entry is written below, so the arrays are only sized, not cleared.
  for (int e = 0; e < dim; ++e) {
    s.gup[e].resize(grid_.face_count(d));
    s.link[e].resize(grid_.face_count(d));
  }
  for_each_face(grid_, d, [&](int i, int j, int k, std::size_t P) {
    const int id[3] = {i, j, k};
    const bool interior = id[d] != 0 && id[d] != grid_.n(d);
    const std::size_t q = grid_.cell(i, j, k), lo = q - grid_.cell_stride(d);
    for (int e = 0; e < dim; ++e) {
      const double a = vol / (grid_.h(e) * grid_.h(e));
      double g = 0;
      if (interior && e == d) {
        g = mu[q] * grid_.open(q) * a;
      } else if (interior && id[e] + 1 < grid_.n(e)) {
        // The edge above P in e: the cells (P - e_d, P) x (rows id_e, id_e + 1), all inside the grid here.
        const std::size_t ce = grid_.cell_stride(e);
        const double edge_mu = (mu[lo] + mu[lo + ce] + mu[q] + mu[q + ce]) / 4;
        int cl[3] = {i, j, k};
        cl[d] -= 1;
        cl[e] += 1;
        int cr[3] = {i, j, k};
        cr[e] += 1;
        const double w = 0.5 * (grid_.aperture(e, grid_.face(e, cl[0], cl[1], cl[2])) +
                                grid_.aperture(e, grid_.face(e, cr[0], cr[1], cr[2])));
        g = edge_mu * w * a;
      }
      s.gup[e][P] = g;
      const std::size_t se = grid_.face_stride(d, e);
      const bool linked = id[e] + 1 < grid_.fn(d, e) && grid_.active_face(d, P) && grid_.active_face(d, P + se);
      s.link[e][P] = linked ? g : 0.0;
    }
  });
}

// Diagonal and right side: mass term rho V / dt, the conductances, no-slip walls (box walls: the ghost
// value 2 u_w - u_P half a cell away; embedded cut-cell walls: a first-order wall shear).
void SloshSolver::viscous_diagonal(int d, double dt, const std::vector<double>& mu, ViscousSystem& s) const {
  const int dim = grid_.dim();
  const double vol = grid_.cell_volume();
  const auto& geo = grid_.geometry();
  const bool has_walls = !geo.wall_area.empty();
  s.diag.resize(grid_.face_count(d));
  s.rhs.resize(grid_.face_count(d));
  for_each_face(grid_, d, [&](int i, int j, int k, std::size_t P) {
    if (!grid_.active_face(d, P)) { s.diag[P] = s.rhs[P] = 0; return; }
    const int id[3] = {i, j, k};
    const double m = rho_face_[d][P] * grid_.face_volume(d, P) / dt;
    double dg = m, r = m * u_[d][P];
    const std::size_t hi = grid_.cell(i, j, k), lo = hi - grid_.cell_stride(d);
    for (int e = 0; e < dim; ++e) {
      const std::size_t se = grid_.face_stride(d, e);
      dg += s.gup[e][P];
      if (id[e] >= 1) dg += s.gup[e][P - se];
      if (e == d) continue;
      // Walls normal to e: ghost value 2 u_w - u_P (no slip) at half a cell.
      const double wmu = 0.5 * (mu[lo] + mu[hi]);
      const double a = 2 * vol / (grid_.h(e) * grid_.h(e));
      if (id[e] == 0 && params_.walls[2 * e].no_slip) {
        dg += wmu * a;
        r += wmu * a * params_.walls[2 * e].velocity[d];
      }
      if (id[e] == grid_.n(e) - 1 && params_.walls[2 * e + 1].no_slip) {
        dg += wmu * a;
        r += wmu * a * params_.walls[2 * e + 1].velocity[d];
      }
    }
    // No-slip embedded walls (cut cells, REQUESTS.md item 8): first-order wall shear mu A_w / d on the half
    // of each neighbouring cut cell in this control volume, on the tangential part (1 - n_d^2; the normal
    // velocity is held by the apertures), relative wall velocity 0 (as Basilisk's embed.h); d = distance of
    // the open part's centroid from the wall, ~ open h / 2.
    if (has_walls)
      for (std::size_t q : {lo, hi})
        if (q < geo.wall_area.size() && geo.wall_area[q] > 0) {
          const double nd = q < geo.wall_normal.size() ? geo.wall_normal[q][d] : 0.0;
          dg += 0.5 * mu[q] * geo.wall_area[q] / wall_distance(q) * (1 - nd * nd);
        }
    s.diag[P] = dg;
    s.rhs[P] = r;
  });
}

// y = (M + K) x on the d-faces (zero on faces without an unknown).
void SloshSolver::apply_viscous(int d, const ViscousSystem& s, const std::vector<double>& x,
                                std::vector<double>& y) const {
  const int dim = grid_.dim();
  for_each_face(grid_, d, [&](int i, int j, int k, std::size_t P) {
    if (!grid_.active_face(d, P)) { y[P] = 0; return; }
    const int id[3] = {i, j, k};
    double v = s.diag[P] * x[P];
    for (int e = 0; e < dim; ++e) {
      const std::size_t se = grid_.face_stride(d, e);
      if (id[e] + 1 < grid_.fn(d, e)) v -= s.link[e][P] * x[P + se];
      if (id[e] >= 1) v -= s.link[e][P - se] * x[P - se];
    }
    y[P] = v;
  });
}

// Jacobi-preconditioned CG for component d from x = u*; returns the iterations.
int SloshSolver::solve_viscous_component(int d, const ViscousSystem& s, std::vector<double>& x) {
  const std::size_t nf = grid_.face_count(d);
  auto& [r, z, q, aq] = viscous_work_;
  for (auto* v : {&r, &z, &q, &aq}) v->resize(nf);
  apply_viscous(d, s, x, aq);
  double rmax = max_over(nf, [&](std::size_t f) {
    r[f] = grid_.active_face(d, f) ? s.rhs[f] - aq[f] : 0.0;
    return std::abs(r[f]);
  });
  const double scale = max_over(nf, [&](std::size_t f) { return std::abs(s.rhs[f]); });
  const double tol = kViscousTolerance * std::max(scale, 1e-300);
  if (rmax <= tol) return 0;
  for_each_index(nf, [&](std::size_t f) { q[f] = z[f] = s.diag[f] > 0 ? r[f] / s.diag[f] : 0.0; });
  double rz = sum_over(nf, [&](std::size_t f) { return r[f] * z[f]; });
  int it = 1;
  for (; it <= kMaxViscousIterations; ++it) {
    apply_viscous(d, s, q, aq);
    const double qaq = sum_over(nf, [&](std::size_t f) { return q[f] * aq[f]; });
    if (!(qaq > 0)) break;
    const double al = rz / qaq;
    rmax = max_over(nf, [&](std::size_t f) {
      x[f] += al * q[f];
      r[f] -= al * aq[f];
      return std::abs(r[f]);
    });
    if (rmax <= tol) break;
    const double rzn = sum_over(nf, [&](std::size_t f) {
      z[f] = s.diag[f] > 0 ? r[f] / s.diag[f] : 0.0;
      return r[f] * z[f];
    });
    const double be = rzn / rz;
    rz = rzn;
    for_each_index(nf, [&](std::size_t f) { q[f] = z[f] + be * q[f]; });
  }
  return it;  // kMaxViscousIterations + 1 when it did not converge
}

int SloshSolver::solve_viscosity(double dt) {
  if (params_.liquid.viscosity <= 0 && params_.gas.viscosity <= 0) return 0;
  std::vector<double>& mu = work_cells_;
  mu.resize(grid_.cell_count());
  for_each_index(mu.size(), [&](std::size_t q) { mu[q] = cell_viscosity(q); });
  int total_iterations = 0;
  for (int d = 0; d < grid_.dim(); ++d) {
    viscous_conductances(d, mu, viscous_);
    viscous_diagonal(d, dt, mu, viscous_);
    total_iterations += solve_viscous_component(d, viscous_, u_[d]);
  }
  return total_iterations;
}

}  // namespace fsdyn::slosh
