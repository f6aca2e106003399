#include "solvers/flex/liquid.h"

#include <cmath>

namespace fsdyn::flex {

PendulumLiquid::PendulumLiquid(PendulumParameters p, LiquidState fixed, const Vec3& gravity_o)
    : p_(p), fixed_(fixed) {
  down_ = gravity_o.norm() > 0 ? Vec3(gravity_o.normalized()) : Vec3(0, 0, -1);
  rho_ = p_.length * down_;
  rhod_.setZero();
  rod_force_on_tank_ = p_.mass * gravity_o;  // hanging at rest
}

LiquidState PendulumLiquid::state() const {
  LiquidState s = fixed_;
  s.wall_force += rod_force_on_tank_;
  s.wall_moment += p_.pivot.cross(rod_force_on_tank_);
  return s;
}

Vec3 PendulumLiquid::rhs(const TankKinematics& k, const Vec3& rho, const Vec3& rhod) const {
  const Vec3& w = k.omega;
  const double g_l = k.gravity.norm() / p_.length;
  const double c = 2.0 * p_.damping_ratio * std::sqrt(std::max(g_l, 1e-12));
  // Pivot acceleration: tank centre plus the pivot offset carried by the frame rotation (tank rotation small).
  const Vec3 a_p = k.absolute_acceleration + k.omega_dot.cross(p_.pivot) + w.cross(w.cross(p_.pivot));
  const Vec3 f = k.gravity - a_p - k.omega_dot.cross(rho) - w.cross(w.cross(rho)) - 2.0 * w.cross(rhod) - c * rhod;
  const Vec3 n = rho / rho.norm();
  return f - n * n.dot(f) - rhod.squaredNorm() / rho.squaredNorm() * rho;
}

void PendulumLiquid::advance(const TankKinematics& k, double dt) {
  // RK4 in (rho, rho'), tank motion frozen over the step, then projected back onto the sphere.
  const int sub = 4;
  const double h = dt / sub;
  for (int i = 0; i < sub; ++i) {
    const Vec3 k1v = rhs(k, rho_, rhod_), k1x = rhod_;
    const Vec3 k2v = rhs(k, rho_ + 0.5 * h * k1x, rhod_ + 0.5 * h * k1v), k2x = rhod_ + 0.5 * h * k1v;
    const Vec3 k3v = rhs(k, rho_ + 0.5 * h * k2x, rhod_ + 0.5 * h * k2v), k3x = rhod_ + 0.5 * h * k2v;
    const Vec3 k4v = rhs(k, rho_ + h * k3x, rhod_ + h * k3v), k4x = rhod_ + h * k3v;
    rho_ += h / 6 * (k1x + 2 * k2x + 2 * k3x + k4x);
    rhod_ += h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
    rho_ *= p_.length / rho_.norm();
    rhod_ -= rho_ * rho_.dot(rhod_) / rho_.squaredNorm();
  }
  // Rod force on the tank = -(m a_bob - m g).
  const Vec3 rel_acc = rhs(k, rho_, rhod_);
  const Vec3& w = k.omega;
  const Vec3 a_p = k.absolute_acceleration + k.omega_dot.cross(p_.pivot) + w.cross(w.cross(p_.pivot));
  const Vec3 a_bob = a_p + k.omega_dot.cross(rho_) + w.cross(w.cross(rho_)) + 2.0 * w.cross(rhod_) + rel_acc;
  rod_force_on_tank_ = -p_.mass * (a_bob - k.gravity);
}

std::vector<std::pair<std::string, double>> PendulumLiquid::outputs() const {
  const double c = std::clamp(rho_.normalized().dot(down_), -1.0, 1.0);
  return {{"pendulum_angle", std::acos(c)}};
}

}  // namespace fsdyn::flex
