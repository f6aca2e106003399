#include "solvers/slosh/slosh_solver.h"

#include <algorithm>
#include <cassert>
#include <cmath>

#include "solvers/slosh/surface_tension.h"

#ifdef _OPENMP
#include <omp.h>
#endif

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

CutCellGeometry geometry_of(const SloshParams& p) {
  return p.geometry ? *p.geometry : make_box_geometry(p.box);
}

}  // namespace

SloshSolver::SloshSolver(const SloshParams& params)
    : params_(params), grid_(geometry_of(params)), motion_(params.motion), pressure_(grid_) {
  vertical_ = grid_.dim() == 3 ? 2 : 1;
  for (int d = 0; d < 3; ++d) phi_ref_[d] = grid_.origin(d) + 0.5 * grid_.n(d) * grid_.h(d);
  if (grid_.dim() == 2) phi_ref_[2] = 0;
  c_.assign(grid_.cell_count(), 0.0);
  p_.assign(grid_.cell_count(), 0.0);
  for (int d = 0; d < 3; ++d) {
    u_[d].assign(grid_.face_count(d), 0.0);
    rho_face_[d].assign(grid_.face_count(d), 0.0);
  }
  initialise_fill();
  if (!params_.initial_volume_fraction.empty())
    for (std::size_t q = 0; q < c_.size(); ++q)
      c_[q] = grid_.open(q) > 0 ? std::clamp(params_.initial_volume_fraction[q], 0.0, 1.0) : 0.0;
  if (params_.initial_velocity)
    for (int d = 0; d < grid_.dim(); ++d)
      for (int k = 0; k < grid_.fn(d, 2); ++k)
        for (int j = 0; j < grid_.fn(d, 1); ++j)
          for (int i = 0; i < grid_.fn(d, 0); ++i) {
            const std::size_t f = grid_.face(d, i, j, k);
            if (grid_.active_face(d, f)) u_[d][f] = params_.initial_velocity(face_centre(d, i, j, k))[d];
          }
  reset_volume_reference();
}

void SloshSolver::reset_volume_reference() {
  double v = 0;
  for (std::size_t q = 0; q < c_.size(); ++q) v += c_[q] * grid_.open(q) * grid_.cell_volume();
  volume0_ = v;
}

void SloshSolver::initialise_fill() {
  const Fill& f = params_.fill;
  const int nx = grid_.n(0), ny = grid_.n(1), nz = grid_.n(2), vd = vertical_;
  const double lx = nx * grid_.h(0), x0 = grid_.origin(0);
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const std::size_t q = grid_.cell(i, j, k);
        const int id[3] = {i, j, k};
        double c = 0;
        switch (f.kind) {
          case Fill::Kind::kFull: c = 1; break;
          case Fill::Kind::kLevel: {
            // Average over 16 sub-columns in x of the exact fraction below eta(x).
            const int ns = 16;
            const double lo = grid_.xf(vd, id[vd]), h = grid_.h(vd);
            for (int s = 0; s < ns; ++s) {
              const double x = grid_.xf(0, i) + (s + 0.5) / ns * grid_.h(0);
              const double eta = f.level + f.wave_amplitude * std::cos(f.wave_mode * M_PI * (x - x0) / lx);
              c += std::clamp((eta - lo) / h, 0.0, 1.0);
            }
            c /= ns;
            break;
          }
          case Fill::Kind::kBlocks:
            for (const auto& b : f.blocks) {
              double frac = 1;
              for (int d = 0; d < grid_.dim(); ++d) {
                const double a = grid_.xf(d, id[d]), e = a + grid_.h(d);
                frac *= std::max(0.0, std::min(e, b.hi[d]) - std::max(a, b.lo[d])) / grid_.h(d);
              }
              c += frac;
            }
            c = std::min(c, 1.0);
            break;
        }
        c_[q] = grid_.open(q) > 0 ? c : 0.0;
      }
}

Vec3 SloshSolver::face_centre(int d, int i, int j, int k) const {
  const int id[3] = {i, j, k};
  Vec3 x;
  for (int e = 0; e < 3; ++e) x[e] = e == d ? grid_.xf(e, id[e]) : grid_.xc(e, id[e]);
  if (grid_.dim() == 2) x[2] = 0;
  return x;
}

void SloshSolver::update_face_properties() {
  for (int d = 0; d < grid_.dim(); ++d) {
    const int f0 = grid_.fn(d, 0), f1 = grid_.fn(d, 1), f2 = grid_.fn(d, 2);
    const std::size_t cs = grid_.cell_stride(d);
#pragma omp parallel for collapse(2) schedule(static)
    for (int k = 0; k < f2; ++k)
      for (int j = 0; j < f1; ++j)
        for (int i = 0; i < f0; ++i) {
          const std::size_t f = grid_.face(d, i, j, k);
          const int id[3] = {i, j, k};
          if (id[d] == 0 || id[d] == grid_.n(d)) { rho_face_[d][f] = params_.gas.density; continue; }
          const std::size_t hi = grid_.cell(i, j, k), lo = hi - cs;
          const double ol = grid_.open(lo), oh = grid_.open(hi);
          rho_face_[d][f] = ol + oh > 0 ? (ol * cell_density(lo) + oh * cell_density(hi)) / (ol + oh)
                                        : 0.5 * (cell_density(lo) + cell_density(hi));
        }
  }
}

void SloshSolver::advect_momentum(double dt) {
  const int dim = grid_.dim();
  std::array<std::vector<double>, 3> rho_new, u_new;
  for (int d = 0; d < dim; ++d) {
    const std::size_t nf = grid_.face_count(d);
    std::vector<double> rho = rho_face_[d], mom(nf);
    for (std::size_t f = 0; f < nf; ++f) mom[f] = rho_face_[d][f] * u_[d][f];
    const int f0 = grid_.fn(d, 0), f1 = grid_.fn(d, 1), f2 = grid_.fn(d, 2);
    for (int e = 0; e < dim; ++e) {
      const std::size_t se = grid_.face_stride(d, e);
      const int ne = grid_.fn(d, e);
      std::vector<double> mflux(nf, 0.0), pflux(nf, 0.0);  // through the upper e-face of each CV
      const double area_e = grid_.face_area(e);
#pragma omp parallel for collapse(2) schedule(static)
      for (int k = 0; k < f2; ++k)
        for (int j = 0; j < f1; ++j)
          for (int i = 0; i < f0; ++i) {
            const int id[3] = {i, j, k};
            const std::size_t P = grid_.face(d, i, j, k);
            double U;
            if (e == d) {
              if (id[d] >= grid_.n(d)) continue;
              U = 0.5 * (grid_.aperture(d, P) * u_[d][P] + grid_.aperture(d, P + se) * u_[d][P + se]) * area_e;
            } else {
              if (id[e] + 1 >= grid_.n(e) || id[d] == 0 || id[d] == grid_.n(d)) continue;
              int cl[3] = {i, j, k};
              cl[d] -= 1;
              cl[e] += 1;
              int cr[3] = {i, j, k};
              cr[e] += 1;
              const std::size_t fl = grid_.face(e, cl[0], cl[1], cl[2]), fr = grid_.face(e, cr[0], cr[1], cr[2]);
              U = 0.5 * (grid_.aperture(e, fl) * u_[e][fl] + grid_.aperture(e, fr) * u_[e][fr]) * area_e;
            }
            if (U == 0) continue;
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
          }
#pragma omp parallel for collapse(2) schedule(static)
      for (int k = 0; k < f2; ++k)
        for (int j = 0; j < f1; ++j)
          for (int i = 0; i < f0; ++i) {
            const int id[3] = {i, j, k};
            const std::size_t P = grid_.face(d, i, j, k);
            if (!grid_.active_face(d, P)) continue;
            const double w = dt / grid_.face_volume(d, P);
            double m_out = mflux[P], p_out = pflux[P];
            if (id[e] >= 1) { m_out -= mflux[P - se]; p_out -= pflux[P - se]; }
            rho_face_[d][P] -= w * m_out;
            mom[P] -= w * p_out;
          }
    }
    rho_new[d] = std::move(rho);  // unused: kept for clarity of the two-array update above
    u_new[d].assign(nf, 0.0);
    for (std::size_t f = 0; f < nf; ++f)
      u_new[d][f] = grid_.active_face(d, f) && rho_face_[d][f] > 0 ? mom[f] / rho_face_[d][f] : 0.0;
  }
  for (int d = 0; d < dim; ++d) u_[d] = std::move(u_new[d]);
}

void SloshSolver::add_body_forces(double dt, const MotionState& ms) {
  const bool rotating = dot(ms.omega, ms.omega) > 0 || dot(ms.omega_dot, ms.omega_dot) > 0;
  if (!rotating) return;
  const int dim = grid_.dim();
  std::array<std::vector<double>, 3> un = u_;
  for (int d = 0; d < dim; ++d) {
    const int f0 = grid_.fn(d, 0), f1 = grid_.fn(d, 1), f2 = grid_.fn(d, 2);
#pragma omp parallel for collapse(2) schedule(static)
    for (int k = 0; k < f2; ++k)
      for (int j = 0; j < f1; ++j)
        for (int i = 0; i < f0; ++i) {
          const std::size_t P = grid_.face(d, i, j, k);
          if (!grid_.active_face(d, P)) continue;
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
        }
  }
  u_ = std::move(un);
}

double SloshSolver::velocity_scale() const {
  double umax = 0;
  for (int d = 0; d < grid_.dim(); ++d)
    for (double v : u_[d]) umax = std::max(umax, std::abs(v));
  double lmax = 0;
  for (int d = 0; d < grid_.dim(); ++d) lmax = std::max(lmax, grid_.n(d) * grid_.h(d));
  const MotionState ms = motion_at(t_);
  Vec3 ge;
  for (int d = 0; d < 3; ++d) ge[d] = ms.gravity[d] - ms.accel[d];
  double s = std::max(umax, std::sqrt(std::sqrt(dot(ge, ge)) * lmax));
  s = std::max(s, std::sqrt(dot(ms.omega, ms.omega)) * lmax);
  for (const auto& w : params_.walls) s = std::max(s, std::sqrt(dot(w.velocity, w.velocity)));
  return std::max(s, 1e-6);
}

void SloshSolver::project(double dt, const MotionState& ms) {
  const int dim = grid_.dim();
  std::array<std::vector<double>, 3> t;
  std::vector<double> rho_c(grid_.cell_count()), phi_c;
  for (std::size_t q = 0; q < rho_c.size(); ++q) rho_c[q] = cell_density(q);
  for (int d = 0; d < 3; ++d) t[d].assign(grid_.face_count(d), 0.0);
  // Surface tension at faces with the same difference as grad p_d (balanced force, surface_tension.h).
  std::array<std::vector<double>, 3> fst;
  if (params_.surface_tension > 0)
    fst = surface_tension_force(grid_, c_, interface_curvature(grid_, c_, params_.prescribed_curvature),
                                params_.surface_tension);
  for (int d = 0; d < dim; ++d) {
    const int f0 = grid_.fn(d, 0), f1 = grid_.fn(d, 1), f2 = grid_.fn(d, 2);
    const std::size_t cs = grid_.cell_stride(d);
    const double hd = grid_.h(d), area = grid_.face_area(d);
#pragma omp parallel for collapse(2) schedule(static)
    for (int k = 0; k < f2; ++k)
      for (int j = 0; j < f1; ++j)
        for (int i = 0; i < f0; ++i) {
          const std::size_t f = grid_.face(d, i, j, k);
          if (!grid_.active_face(d, f)) continue;
          const std::size_t hi = grid_.cell(i, j, k), lo = hi - cs;
          const double rf = rho_face_[d][f];
          // Balanced-force potential term Phi_f (rho_R - rho_L) / h / rho_f (spec 8.2 item 5).
          const double phi = body_potential(ms, face_centre(d, i, j, k), phi_ref_);
          u_[d][f] += dt * phi * (rho_c[hi] - rho_c[lo]) / (hd * rf);
          if (!fst[d].empty()) u_[d][f] += dt * fst[d][f] / rf;
          t[d][f] = dt * grid_.aperture(d, f) * area / (rf * hd);
        }
  }
  pressure_.set_conductances(t);
  std::vector<double> b(grid_.cell_count(), 0.0);
  const int nx = grid_.n(0), ny = grid_.n(1), nz = grid_.n(2);
#pragma omp parallel for collapse(2) schedule(static)
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        double div = 0;
        for (int d = 0; d < dim; ++d) {
          const std::size_t lo = grid_.face(d, i, j, k), hi = lo + grid_.face_stride(d, d);
          div += (grid_.aperture(d, hi) * u_[d][hi] - grid_.aperture(d, lo) * u_[d][lo]) * grid_.face_area(d);
        }
        b[grid_.cell(i, j, k)] = -div;
      }
  double hmin = grid_.h(0);
  for (int d = 1; d < dim; ++d) hmin = std::min(hmin, grid_.h(d));
  const double tol = params_.pressure_tolerance * velocity_scale() * grid_.cell_volume() / hmin;
  const auto st = pressure_.solve(std::move(b), p_, tol, params_.max_pressure_iterations);
  info_.pressure_iterations = st.iterations;
  info_.pressure_residual = st.residual;
  for (int d = 0; d < dim; ++d) {
    const int f0 = grid_.fn(d, 0), f1 = grid_.fn(d, 1), f2 = grid_.fn(d, 2);
    const std::size_t cs = grid_.cell_stride(d);
    const double hd = grid_.h(d);
#pragma omp parallel for collapse(2) schedule(static)
    for (int k = 0; k < f2; ++k)
      for (int j = 0; j < f1; ++j)
        for (int i = 0; i < f0; ++i) {
          const std::size_t f = grid_.face(d, i, j, k);
          if (!grid_.active_face(d, f)) continue;
          const std::size_t hi = grid_.cell(i, j, k), lo = hi - cs;
          u_[d][f] -= dt / (rho_face_[d][f] * hd) * (p_[hi] - p_[lo]);
        }
  }
}

double SloshSolver::stable_dt() const {
  const int dim = grid_.dim();
  // Split VOF needs the Courant number of each 1D sweep <= 0.5 (Weymouth & Yue 2010): max over directions
  // of max |u_d| dt / h_d <= cfl.
  double rate = 0;
  for (int d = 0; d < dim; ++d) {
    double m = 0;
    for (double v : u_[d]) m = std::max(m, std::abs(v));
    rate = std::max(rate, m / grid_.h(d));
  }
  double dt = rate > 0 ? params_.cfl / rate : params_.max_dt;
  const MotionState ms = motion_at(t_);
  double lmax = 0, hmin = grid_.h(0);
  for (int d = 0; d < dim; ++d) {
    lmax = std::max(lmax, grid_.n(d) * grid_.h(d));
    hmin = std::min(hmin, grid_.h(d));
  }
  Vec3 ge;
  for (int d = 0; d < 3; ++d) ge[d] = ms.gravity[d] - ms.accel[d];
  const double w = std::sqrt(dot(ms.omega, ms.omega)), wd = std::sqrt(dot(ms.omega_dot, ms.omega_dot));
  const double b = std::sqrt(dot(ge, ge)) + w * w * lmax + wd * lmax;
  // Body-force limit: a fluid particle starting at rest moves less than cfl h in one step.
  if (b > 0) dt = std::min(dt, std::sqrt(2 * params_.cfl * hmin / b));
  // Coriolis (explicit): Omega dt <= 0.2.
  if (w > 0) dt = std::min(dt, 0.2 / w);
  // Capillary waves (explicit surface tension): Brackbill et al. 1992.
  dt = std::min(dt, capillary_dt(grid_, params_.liquid.density, params_.gas.density, params_.surface_tension));
  return std::min(dt, params_.max_dt);
}

bool SloshSolver::step(double max_dt) {
#ifdef _OPENMP
  if (params_.threads > 0) omp_set_num_threads(params_.threads);
#endif
  double dt = stable_dt();
  if (info_.dt > 0) dt = std::min(dt, 1.25 * info_.dt);  // smooth growth of the step
  if (!(dt >= params_.min_dt)) {
    failure_reason_ = "TIME_STEP_UNDERFLOW";
    failure_message_ = "stable time step " + std::to_string(dt) + " s is below min_dt";
    return false;
  }
  dt = std::min(dt, max_dt);  // a short step requested by the caller (sample times, end time) is fine
  info_ = StepInfo{};
  info_.dt = dt;
  const MotionState ms_half = motion_at(t_ + 0.5 * dt), ms_new = motion_at(t_ + dt);
  update_face_properties();
  info_.clipped_volume = advect_volume_fraction(grid_, c_, u_, dt, int(step_ % grid_.dim()));
  advect_momentum(dt);
  add_body_forces(dt, ms_half);
  info_.viscous_iterations = solve_viscosity(dt);
  project(dt, ms_new);
  t_ += dt;
  ++step_;
  double umax = 0;
  bool finite = true;
  for (int d = 0; d < grid_.dim(); ++d)
    for (double v : u_[d]) {
      if (!std::isfinite(v)) finite = false;
      umax = std::max(umax, std::abs(v));
    }
  if (!finite || umax > 1e4 * velocity_scale() + 1e6) {
    failure_reason_ = "SOLVER_DIVERGED";
    failure_message_ = finite ? "velocity blew up" : "non-finite velocity";
    return false;
  }
  return true;
}

MotionState SloshSolver::motion_at(double t) const {
  if (!ext_end_) return motion_.at(t);
  // Linear in time over the segment, held constant outside it (sub-steps never leave it by more than
  // round-off).
  const double span = ext_t1_ - ext_t0_;
  const double w = span > 0 ? std::clamp((t - ext_t0_) / span, 0.0, 1.0) : 1.0;
  MotionState s;
  auto mix = [w](const Vec3& a, const Vec3& b) {
    return Vec3{a[0] + w * (b[0] - a[0]), a[1] + w * (b[1] - a[1]), a[2] + w * (b[2] - a[2])};
  };
  s.omega = mix(ext_start_->omega, ext_end_->omega);
  s.omega_dot = mix(ext_start_->omega_dot, ext_end_->omega_dot);
  s.accel = mix(ext_start_->accel, ext_end_->accel);
  s.gravity = mix(ext_start_->gravity, ext_end_->gravity);
  s.axis_point = mix(ext_start_->axis_point, ext_end_->axis_point);
  return s;
}

bool SloshSolver::advance(double t_end, const MotionState& end) {
  assert(t_end >= t_);
  ext_start_ = ext_end_ ? *ext_end_ : end;
  ext_end_ = end;
  ext_t0_ = t_;
  ext_t1_ = t_end;
  // Steps of at most the remaining time; a remainder below 1e-9 of the segment is absorbed (no tiny step).
  const double eps = 1e-9 * std::max(t_end - ext_t0_, 1e-12);
  while (t_end - t_ > eps)
    if (!step(t_end - t_)) return false;
  return true;
}

std::vector<double> SloshSolver::pressure() const {
  const MotionState ms = motion_at(t_);
  std::vector<double> p(grid_.cell_count());
  for (int k = 0; k < grid_.n(2); ++k)
    for (int j = 0; j < grid_.n(1); ++j)
      for (int i = 0; i < grid_.n(0); ++i) {
        const std::size_t q = grid_.cell(i, j, k);
        Vec3 x{grid_.xc(0, i), grid_.xc(1, j), grid_.dim() == 3 ? grid_.xc(2, k) : 0.0};
        p[q] = p_[q] - cell_density(q) * body_potential(ms, x, phi_ref_);
      }
  return p;
}

std::vector<double> SloshSolver::cell_velocity(int d) const {
  std::vector<double> v(grid_.cell_count(), 0.0);
  if (d >= grid_.dim()) return v;
  for (int k = 0; k < grid_.n(2); ++k)
    for (int j = 0; j < grid_.n(1); ++j)
      for (int i = 0; i < grid_.n(0); ++i) {
        const std::size_t f = grid_.face(d, i, j, k);
        v[grid_.cell(i, j, k)] = 0.5 * (u_[d][f] + u_[d][f + grid_.face_stride(d, d)]);
      }
  return v;
}

double SloshSolver::estimate_memory_bytes(const SloshParams& p) {
  const double cells = double(p.box.nx) * p.box.ny * p.box.nz;
  // ~45 doubles per cell: fields, face properties, work arrays of VOF, momentum, CG and the multigrid levels.
  return cells * 45 * sizeof(double) + 4e6;
}

}  // namespace fsdyn::slosh
