#include "solvers/couple/rig_cfd_body.h"

#include <cmath>

#include <Eigen/Cholesky>
#include <Eigen/LU>

namespace fsdyn::couple {

RigidMass RigidMass::from_centre(double m, const Vec3& s, const Mat3& i_g) {
  RigidMass r;
  r.mass = m;
  r.first_moment = m * s;
  // Parallel-axis theorem: I_O = I_G + m (|s|^2 1 - s s^T).
  r.inertia_o = i_g + m * (s.squaredNorm() * Mat3::Identity() - s * s.transpose());
  return r;
}

RigidMass& RigidMass::operator+=(const RigidMass& o) {
  mass += o.mass;
  first_moment += o.first_moment;
  inertia_o += o.inertia_o;
  return *this;
}

RigidMass RigidMass::blend(const RigidMass& a, const RigidMass& b, double w) {
  RigidMass r;
  r.mass = (1 - w) * a.mass + w * b.mass;
  r.first_moment = (1 - w) * a.first_moment + w * b.first_moment;
  r.inertia_o = (1 - w) * a.inertia_o + w * b.inertia_o;
  return r;
}

JointKinematics joint_kinematics(const Vec3& q, const Vec3& qd) {
  const double s1 = std::sin(q[1]), c1 = std::cos(q[1]), s2 = std::sin(q[2]), c2 = std::cos(q[2]);
  const double wp = qd[0], w1 = qd[1], w2 = qd[2];
  JointKinematics k;
  // docs/reference/rigid-pendulum.md 2.1: omega = psidot (-s1, c1 s2, c1 c2) + l1dot (0, c2, -s2) + l2dot (1, 0, 0).
  k.jw.col(0) = Vec3(-s1, c1 * s2, c1 * c2);
  k.jw.col(1) = Vec3(0, c2, -s2);
  k.jw.col(2) = Vec3(1, 0, 0);
  k.omega = k.jw * qd;
  k.alpha0 = Vec3(-wp * c1 * w1, wp * (-s1 * w1 * s2 + c1 * c2 * w2) - w1 * s2 * w2,
                  wp * (-s1 * w1 * c2 - c1 * s2 * w2) - w1 * c2 * w2);
  k.up = Vec3(-s1, c1 * s2, c1 * c2);
  return k;
}

BodyEquations body_equations(const RigidMass& body, const JointKinematics& k, double gravity, double shaft_inertia) {
  BodyEquations e;
  const Mat3& io = body.inertia_o;
  e.mass = k.jw.transpose() * io * k.jw;
  e.mass(0, 0) += shaft_inertia;
  const Vec3 g4 = -gravity * k.up;
  const Vec3 moment = io * k.alpha0 + k.omega.cross(io * k.omega) - body.first_moment.cross(g4);
  e.bias = k.jw.transpose() * moment;
  return e;
}

Vec3 body_accelerations(const BodyEquations& e, const Vec3& q_force, double psi_dd, bool free_spin,
                        double* motor_torque) {
  const Vec3 rhs = q_force - e.bias;
  if (free_spin) {
    if (motor_torque) *motor_torque = 0;
    return e.mass.ldlt().solve(rhs);
  }
  const Eigen::Matrix2d mff = e.mass.bottomRightCorner<2, 2>();
  const Eigen::Vector2d rf = rhs.tail<2>() - e.mass.block<2, 1>(1, 0) * psi_dd;
  const Eigen::Vector2d af = mff.inverse() * rf;
  Vec3 qdd(psi_dd, af[0], af[1]);
  // The psi row: tau = M_psi. qdd + b_psi - Q_psi (the part of the force the motor must add).
  if (motor_torque) *motor_torque = e.mass.row(0).dot(qdd) - rhs[0];
  return qdd;
}

double body_kinetic_energy(const RigidMass& body, const JointKinematics& k, double psi_rate, double shaft_inertia) {
  return 0.5 * k.omega.dot(body.inertia_o * k.omega) + 0.5 * shaft_inertia * psi_rate * psi_rate;
}

double body_potential_energy(const RigidMass& body, const JointKinematics& k, double gravity) {
  return gravity * k.up.dot(body.first_moment);
}

}  // namespace fsdyn::couple
