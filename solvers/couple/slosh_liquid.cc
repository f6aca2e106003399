#include "solvers/couple/slosh_liquid.h"

#include <cassert>
#include <cmath>
#include <numbers>

#include "solvers/slosh/tank/tank_run.h"
#include "solvers/slosh/tank/wall_sensor.h"

namespace fsdyn::couple {

namespace {

slosh::Vec3 to_slosh(const flex::Vec3& v) { return {v.x(), v.y(), v.z()}; }
flex::Vec3 to_flex(const slosh::Vec3& v) { return {v[0], v[1], v[2]}; }

}  // namespace

slosh::MotionState container_motion(const flex::TankKinematics& k) {
  // The frame's origin is the tank centre (axis_point = 0), so a_c is that point's inertial acceleration;
  // Euler, centrifugal and Coriolis terms then act on x measured from the tank centre (seed-sloshing-cfd
  // 1.2). The spin axis position enters only through a_T (its centripetal part Omega x (Omega x r_T)).
  slosh::MotionState ms;
  ms.omega = to_slosh(k.omega);
  ms.omega_dot = to_slosh(k.omega_dot);
  ms.accel = to_slosh(k.absolute_acceleration);
  ms.gravity = to_slosh(k.gravity);
  ms.axis_point = {0, 0, 0};
  return ms;
}

SloshLiquid::SloshLiquid(const flex::SloshLiquidSpec& spec, const flex::Vec3& gravity_o)
    : spec_(spec), shape_(slosh::TankShape::sphere(spec.tank_radius)) {
  assert(spec.tank_radius > 0 && spec.fill_fraction > 0 && spec.fill_fraction < 1);
  slosh::TankRunSpec run;
  run.shape = slosh::TankShape::sphere(spec.tank_radius);
  run.fill_fraction = spec.fill_fraction;
  run.liquid = {spec.density, spec.viscosity};
  run.cells_per_radius = spec.cells_per_radius;
  run.cfl = spec.cfl;
  // No prescribed rotation: the motion comes from the structure through SloshSolver::advance().
  run.spin_up.kind = slosh::SpinUpSpec::Kind::kCapped;
  run.spin_up.final_rpm = 0;
  run.spin_up.gravity = gravity_o.norm();
  run.end_time = 1e30;
  slosh::SloshParams params = slosh::make_tank_params(run);
  params.max_steps = int64_t(1) << 62;
  solver_ = std::make_unique<slosh::SloshSolver>(params);
  update();
  // Before the first flow step p_d is not yet balanced: the liquid is at rest, so its wall load is its
  // weight, applied at the mass centre.
  wall_force_ = mass_properties_.mass * gravity_o;
  wall_moment_ = mass_properties_.centre.cross(wall_force_);
  last_.gravity = gravity_o;
}

void SloshLiquid::update() {
  const slosh::Diagnostics d = solver_->diagnostics();
  flex::LiquidState s;
  s.mass = spec_.density * d.liquid_volume;
  s.centre = to_flex(d.mass_centre);
  const auto& i = d.inertia;  // about the mass centre: xx, yy, zz, xy, xz, yz (products of inertia, signed)
  flex::Mat3 ig;
  ig << i[0], i[3], i[4], i[3], i[1], i[5], i[4], i[5], i[2];
  // Parallel-axis theorem to the tank centre: I_O = I_G + m (|c|^2 1 - c c^T).
  const flex::Vec3& c = s.centre;
  s.inertia = ig + s.mass * (c.squaredNorm() * flex::Mat3::Identity() - c * c.transpose());
  mass_properties_ = s;
  wall_force_ = to_flex(d.pressure_force) + to_flex(d.viscous_force);
  wall_moment_ = to_flex(d.pressure_moment) + to_flex(d.viscous_moment);
  volume_error_ = d.volume_error;
}

flex::LiquidState SloshLiquid::state() const {
  flex::LiquidState s = mass_properties_;
  if (spec_.coupling == flex::SloshLiquidSpec::Coupling::kMassProperties) return s;
  // Traction: the wall resultant minus what the rigid-equivalent liquid (carried as mass) already exerts,
  // with the kinematics the flow was advanced with (see the header).
  const flex::Vec3& c = s.centre;
  const flex::Vec3& w = last_.omega;
  const flex::Vec3& wd = last_.omega_dot;
  const flex::Vec3 a_g = last_.absolute_acceleration + wd.cross(c) + w.cross(w.cross(c));
  const flex::Vec3 f_rigid = s.mass * (last_.gravity - a_g);
  const flex::Mat3 i_g = s.inertia - s.mass * (c.squaredNorm() * flex::Mat3::Identity() - c * c.transpose());
  const flex::Vec3 m_rigid = c.cross(f_rigid) - i_g * wd - w.cross(i_g * w);
  s.wall_force = wall_force_ - f_rigid;
  s.wall_moment = wall_moment_ - m_rigid;
  return s;
}

void SloshLiquid::advance(const flex::TankKinematics& k, double dt) {
  if (!failure_.empty()) return;
  const int64_t before = solver_->steps();
  if (!solver_->advance(solver_->time() + dt, container_motion(k))) {
    failure_ = solver_->failure_reason() + ": " + solver_->failure_message() + " at t = " +
               std::to_string(solver_->time()) + " s";
    return;
  }
  last_substeps_ = solver_->steps() - before;
  last_ = k;
  update();
  if (!mass_properties_.centre.allFinite() || !wall_force_.allFinite()) failure_ = "non-finite liquid state";
}

std::vector<std::pair<std::string, double>> SloshLiquid::outputs() const {
  const flex::Vec3& c = mass_properties_.centre;
  // Sensor azimuths (wall_sensor.h): psi = 0 looks along -x; inboard is towards the spin axis, -r_T.
  const flex::Vec3& r = last_.position;
  const double psi_in = std::hypot(r.x(), r.y()) > 0 ? std::atan2(r.y(), r.x()) : 0.0;
  slosh::FlowSnapshot snap;
  snap.geometry = &*solver_->params().geometry;
  snap.liquid_fraction = solver_->volume_fraction();
  const double h_in = slosh::wall_height(shape_, snap, psi_in).at_wall;
  const double h_out = slosh::wall_height(shape_, snap, psi_in + std::numbers::pi).at_wall;
  return {{"liquid_centre_x", c.x()},
          {"liquid_centre_y", c.y()},
          {"liquid_centre_z", c.z()},
          {"flow_substeps", double(last_substeps_)},
          {"volume_error", volume_error_},
          {"h_inboard", h_in},
          {"h_outboard", h_out}};
}

flex::LiquidFactory slosh_liquid_factory() {
  return [](const flex::TankSpec& t, const flex::Vec3& gravity_o, std::string& error) -> std::unique_ptr<flex::LiquidModel> {
    if (std::abs(gravity_o.x()) + std::abs(gravity_o.y()) > 1e-12 * gravity_o.norm()) {
      error = "the coupled liquid needs gravity along -z at t = 0";
      return nullptr;
    }
    return std::make_unique<SloshLiquid>(t.slosh, gravity_o);
  };
}

}  // namespace fsdyn::couple
