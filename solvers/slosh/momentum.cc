// Momentum stages of the step (docs/slosh.md, Method items 3 and 4): face densities, mass-momentum
// consistent advection on the staggered control volumes (Nangia, Patankar & Bhalla, J. Comput. Phys. 390
// (2019) 548), and the explicit Euler and Coriolis forces of the rotating frame
// (docs/reference/sloshing-cfd.md 1.2).
#include <cmath>

#include "solvers/slosh/grid_loops.h"
#include "solvers/slosh/slosh_solver.h"

namespace fsdyn::slosh {
namespace {

// van Leer-limited upwind value at a face between q0 (upwind) and qp (downwind); qm is the value upwind of
// q0 (has_m false at a boundary: first order).
inline double limited(double qm, double q0, double qp, bool has_m) {
  if (!has_m) return q0;
  const double dq = qp - q0;
  if (dq == 0) return q0;
  const double r = (q0 - qm) / dq, ar = std::abs(r);
  return q0 + 0.5 * (r + ar) / (1 + ar) * dq;
}

}  // namespace

void SloshSolver::update_face_properties() {
  for (int d = 0; d < grid_.dim(); ++d) {
    const std::size_t cs = grid_.cell_stride(d);
    for_each_face(grid_, d, [&](int i, int j, int k, std::size_t f) {
      const int id[3] = {i, j, k};
      if (id[d] == 0 || id[d] == grid_.n(d)) { rho_face_[d][f] = params_.gas.density; return; }
      const std::size_t hi = grid_.cell(i, j, k), lo = hi - cs;
      const double ol = grid_.open(lo), oh = grid_.open(hi);
      rho_face_[d][f] = ol + oh > 0 ? (ol * cell_density(lo) + oh * cell_density(hi)) / (ol + oh)
                                    : 0.5 * (cell_density(lo) + cell_density(hi));
    });
  }
}

// Mass and momentum fluxes through the upper e-face of each d-control volume: the advecting velocity is the
// aperture-weighted mean of the two e-face velocities there; density and velocity are van Leer upwind values.
void SloshSolver::momentum_fluxes(int d, int e, const std::vector<double>& rho, std::vector<double>& mflux,
                                  std::vector<double>& pflux) const {
  const std::size_t se = grid_.face_stride(d, e);
  const int ne = grid_.fn(d, e);
  const double area_e = grid_.face_area(e);
  for_each_face(grid_, d, [&](int i, int j, int k, std::size_t P) {
    const int id[3] = {i, j, k};
    mflux[P] = pflux[P] = 0;
    double U;
    if (e == d) {
      if (id[d] >= grid_.n(d)) return;
      U = 0.5 * (grid_.aperture(d, P) * u_[d][P] + grid_.aperture(d, P + se) * u_[d][P + se]) * area_e;
    } else {
      if (id[e] + 1 >= grid_.n(e) || id[d] == 0 || id[d] == grid_.n(d)) return;
      int cl[3] = {i, j, k};
      cl[d] -= 1;
      cl[e] += 1;
      int cr[3] = {i, j, k};
      cr[e] += 1;
      const std::size_t fl = grid_.face(e, cl[0], cl[1], cl[2]), fr = grid_.face(e, cr[0], cr[1], cr[2]);
      U = 0.5 * (grid_.aperture(e, fl) * u_[e][fl] + grid_.aperture(e, fr) * u_[e][fr]) * area_e;
    }
    if (U == 0) return;
    double rf, uf;
    if (U > 0) {
      // The far point of the limiter stencil must carry a velocity (closed faces do not).
      const bool has = id[e] >= 1 && grid_.active_face(d, P - se);
      const std::size_t m = has ? P - se : P;
      rf = limited(rho[m], rho[P], rho[P + se], has);
      uf = limited(u_[d][m], u_[d][P], u_[d][P + se], has);
    } else {
      const bool has = id[e] + 2 < ne && grid_.active_face(d, P + 2 * se);
      const std::size_t m = has ? P + 2 * se : P;
      rf = limited(rho[m], rho[P + se], rho[P], has);
      uf = limited(u_[d][m], u_[d][P + se], u_[d][P], has);
    }
    mflux[P] = U * rf;
    pflux[P] = U * rf * uf;
  });
}

void SloshSolver::advect_momentum(double dt) {
  const int dim = grid_.dim();
  // Work arrays kept between steps; every entry is written before it is read.
  auto& [rho, mom, mflux, pflux] = momentum_work_;
  for (int d = 0; d < dim; ++d) {
    const std::size_t nf = grid_.face_count(d);
    // The fluxes of all directions are taken from the densities at the start of the step (unsplit).
    rho = rho_face_[d];
    for (auto* v : {&mom, &mflux, &pflux}) v->resize(nf);
    for_each_index(nf, [&](std::size_t f) { mom[f] = rho_face_[d][f] * u_[d][f]; });
    for (int e = 0; e < dim; ++e) {
      const std::size_t se = grid_.face_stride(d, e);
      momentum_fluxes(d, e, rho, mflux, pflux);
      for_each_face(grid_, d, [&](int i, int j, int k, std::size_t P) {
        if (!grid_.active_face(d, P)) return;
        const int id[3] = {i, j, k};
        const double w = dt / grid_.face_volume(d, P);
        double m_out = mflux[P], p_out = pflux[P];
        if (id[e] >= 1) { m_out -= mflux[P - se]; p_out -= pflux[P - se]; }
        rho_face_[d][P] -= w * m_out;
        mom[P] -= w * p_out;
      });
    }
    // The new velocities of this component; the other components' fluxes above used the old ones, so the
    // new u_d is only stored once every component is done.
    u_new_[d].resize(nf);
    for_each_index(nf, [&](std::size_t f) {
      u_new_[d][f] = grid_.active_face(d, f) && rho_face_[d][f] > 0 ? mom[f] / rho_face_[d][f] : 0.0;
    });
  }
  for (int d = 0; d < dim; ++d) u_[d].swap(u_new_[d]);
}

void SloshSolver::add_rotation_forces(double dt, const MotionState& ms) {
  const bool rotating = dot(ms.omega, ms.omega) > 0 || dot(ms.omega_dot, ms.omega_dot) > 0;
  if (!rotating) return;
  const int dim = grid_.dim();
  std::array<std::vector<double>, 3> un = u_;
  for (int d = 0; d < dim; ++d)
    for_each_face(grid_, d, [&](int i, int j, int k, std::size_t P) {
      if (!grid_.active_face(d, P)) return;
      // Velocity vector at the face: other components averaged over the 4 faces of the two cells.
      Vec3 v{0, 0, 0};
      v[d] = u_[d][P];
      for (int e = 0; e < dim; ++e) {
        if (e == d) continue;
        int cl[3] = {i, j, k};
        cl[d] -= 1;
        const std::size_t se = grid_.face_stride(e, e);
        const std::size_t a = grid_.face(e, cl[0], cl[1], cl[2]), b = grid_.face(e, i, j, k);
        v[e] = 0.25 * (u_[e][a] + u_[e][a + se] + u_[e][b] + u_[e][b + se]);
      }
      const Vec3 x = face_centre(d, i, j, k);
      Vec3 r;
      for (int e = 0; e < 3; ++e) r[e] = x[e] - ms.axis_point[e];
      const Vec3 eu = cross(ms.omega_dot, r), co = cross(ms.omega, v);
      un[d][P] += dt * (-eu[d] - 2 * co[d]);
    });
  u_ = std::move(un);
}

}  // namespace fsdyn::slosh
