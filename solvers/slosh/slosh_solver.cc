#include "solvers/slosh/slosh_solver.h"

#include <algorithm>
#include <cassert>
#include <cmath>

#include "solvers/slosh/grid_loops.h"
#include "solvers/slosh/surface_tension.h"
#include "solvers/slosh/thread_policy.h"

#ifdef _OPENMP
#include <omp.h>
#endif

namespace fsdyn::slosh {
namespace {

CutCellGeometry geometry_of(const SloshParams& p) {
  return p.geometry ? *p.geometry : make_box_geometry(p.box);
}

}  // namespace

SloshSolver::SloshSolver(const SloshParams& params)
    : params_(params), grid_(geometry_of(params)), motion_(params.motion), pressure_(grid_),
      governor_(params.threads, grid_.cell_count(), params.cap_threads_by_load) {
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

namespace {

// Explicit Coriolis force: Omega dt <= kCoriolisLimit. Forward Euler turns a velocity by 2 Omega dt per step
// and lengthens it by sqrt(1 + (2 Omega dt)^2) (0.4 rad and 7.7 % at the limit, before the viscous and
// projection damping); the spec's production solver takes the term implicitly so that Omega dt does not
// limit (docs/reference/sloshing-cfd.md 8.2 item 4), this one keeps it explicit (docs/slosh.md,
// Limitations). 0.2 is the value chosen with the solver core (issue 5); at 60 rpm it allows 32 ms, looser
// than the CFL limit of every seed case (docs/slosh_tanks.md, Speed).
constexpr double kCoriolisLimit = 0.2;
// The step grows by at most this factor per step, the kind of bound adaptive CFD steppers use (interFoam's
// setDeltaT.H caps the growth at 1.2 per step; the interFoam runs of docs/reference/openfoam-baseline.md
// use it): a sudden long step after a slow phase would put the explicit momentum transport and the split
// VOF sweeps beyond their Courant limits before the faster velocities are seen. 1.25 is the value chosen
// with the solver core (issue 5).
constexpr double kDtGrowth = 1.25;

}  // namespace

double SloshSolver::stable_dt() const {
  const int dim = grid_.dim();
  // Split VOF needs the Courant number of each 1D sweep <= 0.5 (Weymouth & Yue 2010): max over directions
  // of max |u_d| dt / h_d <= cfl.
  double rate = 0;
  for (int d = 0; d < dim; ++d)
    rate = std::max(rate, max_over(u_[d].size(), [&](std::size_t f) { return std::abs(u_[d][f]); }) / grid_.h(d));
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
  if (w > 0) dt = std::min(dt, kCoriolisLimit / w);
  // Capillary waves (explicit surface tension): Brackbill et al. 1992.
  dt = std::min(dt, capillary_dt(grid_, params_.liquid.density, params_.gas.density, params_.surface_tension));
  return std::min(dt, params_.max_dt);
}

bool SloshSolver::choose_dt(double max_dt, double& dt) {
  dt = stable_dt();
  if (info_.dt > 0) dt = std::min(dt, kDtGrowth * info_.dt);
  if (!(dt >= params_.min_dt)) {
    failure_reason_ = "TIME_STEP_UNDERFLOW";
    failure_message_ = "stable time step " + std::to_string(dt) + " s is below min_dt";
    return false;
  }
  dt = std::min(dt, max_dt);  // a short step requested by the caller (sample times, end time) is fine
  return true;
}

bool SloshSolver::state_is_finite() {
  bool finite = true;
  double umax = 0;
  for (int d = 0; d < grid_.dim(); ++d)
    for (double v : u_[d]) {
      if (!std::isfinite(v)) finite = false;
      umax = std::max(umax, std::abs(v));
    }
  if (finite && umax <= 1e4 * velocity_scale() + 1e6) return true;
  failure_reason_ = "SOLVER_DIVERGED";
  failure_message_ = finite ? "velocity blew up" : "non-finite velocity";
  return false;
}

// One step, as the list of its stages (docs/slosh.md, Method); each is timed into profile_.
bool SloshSolver::step(double max_dt) {
  apply_thread_policy();
  double dt = 0;
  bool ok = true;
  timed_stage(profile_, Stage::kTimeStep, [&] { ok = choose_dt(max_dt, dt); });
  if (!ok) return false;
  info_ = StepInfo{};
  info_.dt = dt;
  const MotionState ms_half = motion_at(t_ + 0.5 * dt), ms_new = motion_at(t_ + dt);
  const int sweep_offset = int(step_ % grid_.dim());
  timed_stage(profile_, Stage::kFaceDensity, [&] { update_face_properties(); });
  timed_stage(profile_, Stage::kVof,
              [&] { info_.clipped_volume = advect_volume_fraction(grid_, c_, u_, dt, sweep_offset); });
  timed_stage(profile_, Stage::kMomentum, [&] { advect_momentum(dt); });
  timed_stage(profile_, Stage::kRotation, [&] { add_rotation_forces(dt, ms_half); });
  timed_stage(profile_, Stage::kViscosity, [&] { info_.viscous_iterations = solve_viscosity(dt); });
  timed_stage(profile_, Stage::kBodyForce, [&] { add_potential_force(dt, ms_new); });
  timed_stage(profile_, Stage::kCapillary, [&] { add_capillary_force(dt); });
  timed_stage(profile_, Stage::kPressure, [&] { project(dt); });
  t_ += dt;
  ++step_;
  timed_stage(profile_, Stage::kCheck, [&] { ok = state_is_finite(); });
  return ok;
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
