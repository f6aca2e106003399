// Implicit viscosity (docs/reference/sloshing-cfd.md 8.2 item 4): for each velocity component d, backward Euler
//   rho_f V (u - u*) / dt = sum_e [ mu A_e / h_e (u_{P+e} - u_P) ]_{faces},
// i.e. div(mu grad u). The transpose part div(mu (grad u)^T) vanishes in each constant-viscosity phase and
// lives only at the interface; taken explicitly it is unstable there for viscous liquids (gas-side faces
// with mixed mu but gas density: nu_eff dt / h^2 >> 1, solvers/slosh/REQUESTS.md item 5), so it is left out
// (docs/slosh.md, "Limitations").
// on the staggered control volume of the d-face P. Viscosities: cell value on the CV faces normal to d,
// the average of the 4 cells around the edge on the others; no-slip walls put the wall velocity at the
// wall (half a cell away), free-slip walls carry no shear. The symmetric positive definite system is
// solved matrix-free by Jacobi-preconditioned CG (diagonally dominant through rho V / dt).
#include <algorithm>
#include <cmath>

#include "solvers/slosh/slosh_solver.h"

namespace fsdyn::slosh {

int SloshSolver::solve_viscosity(double dt) {
  const int dim = grid_.dim();
  if (params_.liquid.viscosity <= 0 && params_.gas.viscosity <= 0) return 0;
  std::vector<double> mu(grid_.cell_count());
  for (std::size_t q = 0; q < mu.size(); ++q) mu[q] = cell_viscosity(q);
  auto edge_mu = [&](int d, int e, const int id[3]) {
    // Cells around the edge above face P in e: (P - e_d, P) x (row idx_e, idx_e + 1).
    double s = 0;
    int n = 0;
    for (int a = -1; a <= 0; ++a)
      for (int b = 0; b <= 1; ++b) {
        int c[3] = {id[0], id[1], id[2]};
        c[d] += a;
        c[e] += b;
        if (c[e] < 0 || c[e] >= grid_.n(e)) continue;
        s += mu[grid_.cell(c[0], c[1], c[2])];
        ++n;
      }
    return n ? s / n : 0.0;
  };
  const auto& geo = grid_.geometry();
  const bool has_walls = !geo.wall_area.empty();
  int total_iterations = 0;
  for (int d = 0; d < dim; ++d) {
    const std::size_t nf = grid_.face_count(d);
    const int f0 = grid_.fn(d, 0), f1 = grid_.fn(d, 1), f2 = grid_.fn(d, 2);
    // Conductances of the upper e-face of each CV (G_up[e][P]) and wall terms.
    std::array<std::vector<double>, 3> gup;
    std::vector<double> diag(nf, 0.0), rhs(nf, 0.0);
    for (int e = 0; e < dim; ++e) gup[e].assign(nf, 0.0);
    const double vol = grid_.cell_volume();
#pragma omp parallel for collapse(2) schedule(static)
    for (int k = 0; k < f2; ++k)
      for (int j = 0; j < f1; ++j)
        for (int i = 0; i < f0; ++i) {
          const int id[3] = {i, j, k};
          const std::size_t P = grid_.face(d, i, j, k);
          if (id[d] == 0 || id[d] == grid_.n(d)) continue;
          for (int e = 0; e < dim; ++e) {
            const double a = vol / (grid_.h(e) * grid_.h(e));
            if (e == d) {
              if (id[d] >= grid_.n(d)) continue;
              const std::size_t q = grid_.cell(i, j, k);
              gup[e][P] = mu[q] * grid_.open(q) * a;
            } else {
              if (id[e] + 1 >= grid_.n(e)) continue;
              int cl[3] = {i, j, k};
              cl[d] -= 1;
              cl[e] += 1;
              int cr[3] = {i, j, k};
              cr[e] += 1;
              const double w = 0.5 * (grid_.aperture(e, grid_.face(e, cl[0], cl[1], cl[2])) +
                                      grid_.aperture(e, grid_.face(e, cr[0], cr[1], cr[2])));
              gup[e][P] = edge_mu(d, e, id) * w * a;
            }
          }
        }
    // Diagonal, right side (mass term, explicit transpose stress, wall velocities).
#pragma omp parallel for collapse(2) schedule(static)
    for (int k = 0; k < f2; ++k)
      for (int j = 0; j < f1; ++j)
        for (int i = 0; i < f0; ++i) {
          const int id[3] = {i, j, k};
          const std::size_t P = grid_.face(d, i, j, k);
          if (!grid_.active_face(d, P)) continue;
          const double m = rho_face_[d][P] * grid_.face_volume(d, P) / dt;
          double dg = m, r = m * u_[d][P];
          for (int e = 0; e < dim; ++e) {
            const std::size_t se = grid_.face_stride(d, e);
            dg += gup[e][P];
            if (id[e] >= 1) dg += gup[e][P - se];
            if (e != d) {
              // Walls normal to e: ghost value 2 u_w - u_P (no slip) at half a cell.
              int cl[3] = {i, j, k};
              cl[d] -= 1;
              const double wmu = 0.5 * (mu[grid_.cell(cl[0], cl[1], cl[2])] + mu[grid_.cell(i, j, k)]);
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
          }
          // No-slip embedded walls (cut cells, REQUESTS.md item 8): first-order wall shear mu A_w / d on the
          // half of each neighbouring cut cell in this control volume on the tangential part (1 - n_d^2), relative
          // wall velocity 0 (as
          // Basilisk's embed.h); d = distance of the open part's centroid from the wall, ~ open h / 2.
          if (has_walls) {
            int cl[3] = {i, j, k};
            cl[d] -= 1;
            for (std::size_t q : {grid_.cell(cl[0], cl[1], cl[2]), grid_.cell(i, j, k)})
              if (q < geo.wall_area.size() && geo.wall_area[q] > 0) {
                // Tangential part only: the normal velocity is already held by the apertures.
                const double nd = q < geo.wall_normal.size() ? geo.wall_normal[q][d] : 0.0;
                dg += 0.5 * mu[q] * geo.wall_area[q] / wall_distance(q) * (1 - nd * nd);
              }
          }
          diag[P] = dg;
          rhs[P] = r;
        }
    auto apply = [&](const std::vector<double>& x, std::vector<double>& y) {
#pragma omp parallel for collapse(2) schedule(static)
      for (int k = 0; k < f2; ++k)
        for (int j = 0; j < f1; ++j)
          for (int i = 0; i < f0; ++i) {
            const int id[3] = {i, j, k};
            const std::size_t P = grid_.face(d, i, j, k);
            if (!grid_.active_face(d, P)) { y[P] = 0; continue; }
            double s = diag[P] * x[P];
            for (int e = 0; e < dim; ++e) {
              const std::size_t se = grid_.face_stride(d, e);
              if (id[e] + 1 < grid_.fn(d, e) && grid_.active_face(d, P + se)) s -= gup[e][P] * x[P + se];
              if (id[e] >= 1 && grid_.active_face(d, P - se)) s -= gup[e][P - se] * x[P - se];
            }
            y[P] = s;
          }
    };
    // Jacobi-preconditioned CG from u*.
    std::vector<double> x = u_[d], r(nf), z(nf), q(nf), aq(nf);
    apply(x, aq);
    double rmax = 0, scale = 0;
    for (std::size_t f = 0; f < nf; ++f) {
      r[f] = grid_.active_face(d, f) ? rhs[f] - aq[f] : 0.0;
      rmax = std::max(rmax, std::abs(r[f]));
      scale = std::max(scale, std::abs(rhs[f]));
    }
    const double tol = 1e-9 * std::max(scale, 1e-300);  // relative to the largest term of the right side
    int it = 0;
    if (rmax > tol) {
      for (std::size_t f = 0; f < nf; ++f) z[f] = diag[f] > 0 ? r[f] / diag[f] : 0.0;
      q = z;
      double rz = 0;
      for (std::size_t f = 0; f < nf; ++f) rz += r[f] * z[f];
      for (it = 1; it <= 200; ++it) {
        apply(q, aq);
        double qaq = 0;
        for (std::size_t f = 0; f < nf; ++f) qaq += q[f] * aq[f];
        if (!(qaq > 0)) break;
        const double al = rz / qaq;
        rmax = 0;
        for (std::size_t f = 0; f < nf; ++f) {
          x[f] += al * q[f];
          r[f] -= al * aq[f];
          rmax = std::max(rmax, std::abs(r[f]));
        }
        if (rmax <= tol) break;
        double rzn = 0;
        for (std::size_t f = 0; f < nf; ++f) {
          z[f] = diag[f] > 0 ? r[f] / diag[f] : 0.0;
          rzn += r[f] * z[f];
        }
        const double be = rzn / rz;
        rz = rzn;
        for (std::size_t f = 0; f < nf; ++f) q[f] = z[f] + be * q[f];
      }
    }
    total_iterations += it;
    u_[d] = std::move(x);
  }
  return total_iterations;
}

}  // namespace fsdyn::slosh
