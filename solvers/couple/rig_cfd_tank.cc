#include "solvers/couple/rig_cfd_tank.h"

#include <cassert>
#include <cmath>

#include "solvers/slosh/geometry/cut_cell_builder.h"
#include "solvers/slosh/tank/initial_state.h"
#include "solvers/slosh/tank/wall_sensor.h"

namespace fsdyn::couple {

namespace {

slosh::Vec3 to_slosh(const Vec3& v) { return {v.x(), v.y(), v.z()}; }
Vec3 to_eigen(const slosh::Vec3& v) { return {v[0], v[1], v[2]}; }

// The liquid fraction of a plane surface with unit normal n (out of the liquid) enclosing `target` m^3:
// bisection on the plane's offset (the enclosed volume is monotone in it).
std::vector<double> plane_fill(const slosh::TankShape& shape, const slosh::CutCellGeometry& geo, const Vec3& n,
                               double target) {
  const slosh::Point3 normal{n.x(), n.y(), n.z()};
  const auto half = shape.half_extent();
  const double reach = std::sqrt(half[0] * half[0] + half[1] * half[1] + half[2] * half[2]);
  double lo = -reach, hi = reach;
  std::vector<double> c;
  for (int it = 0; it < 60 && hi - lo > 1e-12 * reach; ++it) {
    const double mid = 0.5 * (lo + hi);
    c = slosh::half_space_liquid_fraction(shape, geo, normal, mid);
    (slosh::liquid_volume(geo, c) < target ? lo : hi) = mid;
  }
  return slosh::half_space_liquid_fraction(shape, geo, normal, 0.5 * (lo + hi));
}

}  // namespace

slosh::MotionState tank_motion(const Vec3& h, const Vec3& omega, const Vec3& omega_dot, const Vec3& gravity4) {
  slosh::MotionState ms;
  ms.omega = to_slosh(omega);
  ms.omega_dot = to_slosh(omega_dot);
  ms.accel = to_slosh(omega_dot.cross(h) + omega.cross(omega.cross(h)));
  ms.gravity = to_slosh(gravity4);
  ms.axis_point = {0, 0, 0};
  return ms;
}

TankLiquid::TankLiquid(const TankLiquidSpec& spec, const Vec3& centre, const slosh::MotionState& initial)
    : spec_(spec), centre_(centre) {
  assert(spec.fill_fraction > 0 && spec.fill_fraction < 1 && spec.cells_per_radius > 0);
  slosh::SloshParams p;
  p.box = slosh::bounding_grid(spec.shape, spec.cells_per_radius, 1);
  p.geometry = slosh::build_cut_cells(spec.shape, p.box, {.max_depth = 3, .min_fraction = spec.small_cell_fraction});
  p.liquid = spec.liquid;
  p.gas = spec.gas;
  p.cfl = spec.cfl;
  p.end_time = 1e30;
  p.max_steps = int64_t(1) << 62;
  p.threads = 1;
  // Before the first advance() the solver reads params.motion: a resting container under `initial`'s gravity.
  p.motion.gravity = initial.gravity;
  p.motion.rotation = slosh::MotionSpec::Rotation::kNone;
  // The effective gravity at the tank centre, b = g - a_h - Omega x (Omega x 0): relative rest.
  const Vec3 b = to_eigen(initial.gravity) - to_eigen(initial.accel);
  const Vec3 n = b.norm() > 0 ? Vec3(-b.normalized()) : Vec3(0, 0, 1);
  const std::vector<double> ones(p.geometry->cell_open.size(), 1.0);
  const double open_volume = slosh::liquid_volume(*p.geometry, ones);
  p.initial_volume_fraction = plane_fill(spec.shape, *p.geometry, n, spec.fill_fraction * open_volume);
  solver_ = std::make_unique<slosh::SloshSolver>(p);
  solver_->reset_volume_reference();
  update();
  // Before the first flow step p_d is not balanced: the liquid is at relative rest, so its wall load is the
  // rigid-body load of the initial kinematics (zero remainder).
  const Vec3 w = to_eigen(initial.omega), wd = to_eigen(initial.omega_dot), g4 = to_eigen(initial.gravity);
  const Vec3 a_g = to_eigen(initial.accel) + wd.cross(c_) + w.cross(w.cross(c_));
  force_ = mass_ * (g4 - a_g);
  moment_ = c_.cross(force_) - i_g_ * wd - w.cross(i_g_ * w);
}

void TankLiquid::update() {
  const slosh::Diagnostics d = solver_->diagnostics();
  mass_ = spec_.liquid.density * d.liquid_volume;
  c_ = to_eigen(d.mass_centre);
  const auto& i = d.inertia;  // xx, yy, zz, xy, xz, yz (signed products)
  i_g_ << i[0], i[3], i[4], i[3], i[1], i[5], i[4], i[5], i[2];
  force_ = to_eigen(d.pressure_force) + to_eigen(d.viscous_force);
  moment_ = to_eigen(d.pressure_moment) + to_eigen(d.viscous_moment);
}

bool TankLiquid::advance(double t_end, const slosh::MotionState& end) {
  if (!failure_.empty()) return false;
  const int64_t before = solver_->steps();
  if (!solver_->advance(t_end, end)) {
    failure_ = solver_->failure_reason() + ": " + solver_->failure_message();
    return false;
  }
  last_substeps_ = solver_->steps() - before;
  update();
  if (!c_.allFinite() || !force_.allFinite() || !moment_.allFinite()) {
    failure_ = "non-finite liquid state";
    return false;
  }
  return true;
}

RigidMass TankLiquid::rigid_mass() const { return RigidMass::from_centre(mass_, centre_ + c_, i_g_); }

Vec3 TankLiquid::wall_moment() const { return centre_.cross(force_) + moment_; }

Vec3 TankLiquid::remainder_moment(const Vec3& omega, const Vec3& omega_dot, const Vec3& gravity4) const {
  const Vec3 s = centre_ + c_;
  const Vec3 a_g = omega_dot.cross(s) + omega.cross(omega.cross(s));
  const Vec3 rigid = s.cross(mass_ * (gravity4 - a_g)) - i_g_ * omega_dot - omega.cross(i_g_ * omega);
  return wall_moment() - rigid;
}

LiquidEnergy TankLiquid::energy(const Vec3& omega, const Vec3& gravity4) const {
  const slosh::FlowGrid& grid = solver_->grid();
  const slosh::SloshParams& p = solver_->params();
  std::array<std::vector<double>, 3> u;
  for (int d = 0; d < 3; ++d) u[d] = solver_->cell_velocity(d);
  const std::vector<double>& c = solver_->volume_fraction();
  LiquidEnergy e;
  const double vol = grid.cell_volume();
  for (int k = 0; k < grid.n(2); ++k)
    for (int j = 0; j < grid.n(1); ++j)
      for (int i = 0; i < grid.n(0); ++i) {
        const std::size_t q = grid.cell(i, j, k);
        const double v = grid.open(q) * vol;
        if (v == 0) continue;
        const double rho = c[q] * p.liquid.density + (1 - c[q]) * p.gas.density;
        const Vec3 r = centre_ + Vec3(grid.xc(0, i), grid.xc(1, j), grid.xc(2, k));
        const Vec3 vel = Vec3(u[0][q], u[1][q], u[2][q]) + omega.cross(r);
        e.kinetic += 0.5 * rho * v * vel.squaredNorm();
        e.potential -= rho * v * gravity4.dot(r);
      }
  slosh::FlowSnapshot snap;
  snap.geometry = &*p.geometry;
  snap.liquid_fraction = c;
  for (int d = 0; d < 3; ++d) snap.face_velocity[d] = solver_->velocity(d);
  snap.liquid_density = p.liquid.density;
  snap.gas_density = p.gas.density;
  snap.liquid_viscosity = p.liquid.viscosity;
  snap.gas_viscosity = p.gas.viscosity;
  e.dissipation_rate = slosh::dissipation_rate(snap);
  return e;
}

}  // namespace fsdyn::couple
