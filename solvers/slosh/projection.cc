// Force and projection stages of the step (docs/slosh.md, Method items 4, 6 and 7): the balanced-force
// potential term Phi grad(rho) (docs/reference/sloshing-cfd.md 8.2 item 5), the surface-tension face force
// (surface_tension.h), and the pressure projection div(dt / rho_f grad p_d) = div(u*) (pressure_solver.h).
// All three use the same two-point face difference, so a static balance stays exact (balanced force).
#include <algorithm>

#include "solvers/slosh/grid_loops.h"
#include "solvers/slosh/slosh_solver.h"
#include "solvers/slosh/surface_tension.h"

namespace fsdyn::slosh {

void SloshSolver::add_potential_force(double dt, const MotionState& ms) {
  std::vector<double>& rho_c = work_cells_;
  rho_c.resize(grid_.cell_count());
  for_each_index(rho_c.size(), [&](std::size_t q) { rho_c[q] = cell_density(q); });
  for (int d = 0; d < grid_.dim(); ++d) {
    const std::size_t cs = grid_.cell_stride(d);
    const double hd = grid_.h(d);
    for_each_face(grid_, d, [&](int i, int j, int k, std::size_t f) {
      if (!grid_.active_face(d, f)) return;
      const std::size_t hi = grid_.cell(i, j, k), lo = hi - cs;
      // Phi_f (rho_R - rho_L) / h / rho_f (docs/reference/sloshing-cfd.md 8.2 item 5): zero away from the
      // interface, where most faces are (and Phi costs a cross product).
      if (rho_c[hi] == rho_c[lo]) return;
      const double phi = body_potential(ms, face_centre(d, i, j, k), phi_ref_);
      u_[d][f] += dt * phi * (rho_c[hi] - rho_c[lo]) / (hd * rho_face_[d][f]);
    });
  }
}

void SloshSolver::add_capillary_force(double dt) {
  if (params_.surface_tension <= 0) return;
  const auto fst = surface_tension_force(grid_, c_, interface_curvature(grid_, c_, params_.prescribed_curvature),
                                         params_.surface_tension);
  for (int d = 0; d < grid_.dim(); ++d)
    for_each_index(grid_.face_count(d), [&](std::size_t f) {
      if (grid_.active_face(d, f)) u_[d][f] += dt * fst[d][f] / rho_face_[d][f];
    });
}

void SloshSolver::project(double dt) {
  const int dim = grid_.dim();
  // Conductances T_f = dt a_f A_f / (rho_f h) (pressure_solver.h).
  // Every entry is written (zero where no velocity is solved), so the arrays are not cleared per step.
  for (int d = 0; d < 3; ++d)
    if (conductance_[d].size() != grid_.face_count(d)) conductance_[d].assign(grid_.face_count(d), 0.0);
  for (int d = 0; d < dim; ++d) {
    const double hd = grid_.h(d), area = grid_.face_area(d);
    for_each_index(grid_.face_count(d), [&](std::size_t f) {
      conductance_[d][f] =
          grid_.active_face(d, f) ? dt * grid_.aperture(d, f) * area / (rho_face_[d][f] * hd) : 0.0;
    });
  }
  pressure_.set_conductances(conductance_);
  std::vector<double> b(grid_.cell_count());
  for_each_cell(grid_, [&](int i, int j, int k, std::size_t q) {
    double div = 0;
    for (int d = 0; d < dim; ++d) {
      const std::size_t lo = grid_.face(d, i, j, k), hi = lo + grid_.face_stride(d, d);
      div += (grid_.aperture(d, hi) * u_[d][hi] - grid_.aperture(d, lo) * u_[d][lo]) * grid_.face_area(d);
    }
    b[q] = -div;
  });
  double hmin = grid_.h(0);
  for (int d = 1; d < dim; ++d) hmin = std::min(hmin, grid_.h(d));
  const double tol = params_.pressure_tolerance * velocity_scale() * grid_.cell_volume() / hmin;
  const auto st = pressure_.solve(std::move(b), p_, tol, params_.max_pressure_iterations);
  info_.pressure_iterations = st.iterations;
  info_.pressure_residual = st.residual;
  for (int d = 0; d < dim; ++d) {
    const std::size_t cs = grid_.cell_stride(d);
    const double hd = grid_.h(d);
    for_each_face(grid_, d, [&](int i, int j, int k, std::size_t f) {
      if (!grid_.active_face(d, f)) return;
      const std::size_t hi = grid_.cell(i, j, k), lo = hi - cs;
      u_[d][f] -= dt / (rho_face_[d][f] * hd) * (p_[hi] - p_[lo]);
    });
  }
}

}  // namespace fsdyn::slosh
