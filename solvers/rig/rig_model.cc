#include "solvers/rig/rig_model.h"

#include <cmath>

#include <Eigen/Cholesky>

namespace fsdyn::rig {

namespace {

struct PendulumKinematics {
  Vec3 s;        // position from O in F4
  Vec3 n_t, n_f;  // dn/dtheta, dn/dphi
  Vec3 n_tt, n_tf, n_ff;
};

PendulumKinematics pendulum_kinematics(double hx, double hz, double l, double th, double ph) {
  const double st = std::sin(th), ct = std::cos(th), sf = std::sin(ph), cf = std::cos(ph);
  PendulumKinematics k;
  // n = (-st cf, sf, -ct cf) and its derivatives (spec 1.5).
  k.s = Vec3(hx - l * st * cf, l * sf, hz - l * ct * cf);
  k.n_t = Vec3(-ct * cf, 0, st * cf);
  k.n_f = Vec3(st * sf, cf, ct * sf);
  k.n_tt = Vec3(st * cf, 0, ct * cf);
  k.n_tf = Vec3(ct * sf, 0, -st * sf);
  k.n_ff = Vec3(st * cf, -sf, ct * cf);
  return k;
}

}  // namespace

double half_cone_angle(double lambda1, double lambda2) {
  const double c = std::cos(lambda1) * std::cos(lambda2);
  return std::atan2(std::sqrt(std::max(0.0, 1 - c * c)), c);
}

Vec3 rod_direction(double theta, double phi) {
  return Vec3(-std::sin(theta) * std::cos(phi), std::sin(phi), -std::cos(theta) * std::cos(phi));
}

RigModel::RigModel(const RigParams& p) : p_(p) {
  ix_o_ = p.i_xx + p.upper_mass * p.cg_height * p.cg_height;
  iy_o_ = p.i_yy + p.upper_mass * p.cg_height * p.cg_height;
}

void RigModel::evaluate(const Vec7& q, const Vec7& qd, Dynamics* out) const {
  const double s1 = std::sin(q[kLambda1]), c1 = std::cos(q[kLambda1]);
  const double s2 = std::sin(q[kLambda2]), c2 = std::cos(q[kLambda2]);
  const double wp = qd[kPsi], w1 = qd[kLambda1], w2 = qd[kLambda2];
  const double g = p_.gravity;

  // Angular-velocity Jacobian columns in F4 (spec 2.1): omega = J_psi psidot + J_l1 l1dot + J_l2 l2dot.
  const Vec3 jw[3] = {Vec3(-s1, c1 * s2, c1 * c2), Vec3(0, c2, -s2), Vec3(1, 0, 0)};
  const Vec3 omega = jw[0] * wp + jw[1] * w1 + jw[2] * w2;
  // alpha0 = Jdot_w qdot: time derivative of omega at zero coordinate accelerations.
  const Vec3 alpha0(-wp * c1 * w1, wp * (-s1 * w1 * s2 + c1 * c2 * w2) - w1 * s2 * w2,
                    wp * (-s1 * w1 * c2 - c1 * s2 * w2) - w1 * c2 * w2);
  // World vertical in F4 = third row of R14 (spec 1.3).
  const Vec3 k4(-s1, c1 * s2, c1 * c2);

  Mat7& m = out->mass;
  Vec7& b = out->bias;
  Vec7& dv = out->grad_v;
  m.setZero();
  b.setZero();
  dv.setZero();

  // Upper assembly about the fixed joint O: I_O = diag(I_xx + m_u p^2, I_yy + m_u p^2, I_zz).
  const Vec3 io(ix_o_, iy_o_, p_.i_zz);
  const Vec3 io_omega = io.cwiseProduct(omega);
  const Vec3 body_moment = io.cwiseProduct(alpha0) + omega.cross(io_omega);
  const Vec3 s_u(0, 0, p_.cg_height);
  for (int a = 0; a < 3; ++a) {
    for (int c = 0; c < 3; ++c) m(a, c) = jw[a].dot(io.cwiseProduct(jw[c]));
    b[a] = jw[a].dot(body_moment);
    dv[a] = g * p_.upper_mass * k4.dot(jw[a].cross(s_u));
  }
  m(kPsi, kPsi) += p_.shaft_inertia;

  // Pendulums: columns (psi, l1, l2) = J_w,a x s and (theta_i, phi_i) = l n_theta, l n_phi (spec 2.2-2.3).
  const double l = p_.pendulum_length, mp = p_.pendulum_mass;
  for (int i = 0; i < 2; ++i) {
    const int it = i == 0 ? kTheta1 : kTheta2, ip = it + 1;
    const double hx = i == 0 ? p_.hinge_radius : -p_.hinge_radius;
    const PendulumKinematics k = pendulum_kinematics(hx, p_.hinge_height, l, q[it], q[ip]);
    const double td = qd[it], fd = qd[ip];
    Vec3 cols[5];
    int idx[5] = {kPsi, kLambda1, kLambda2, it, ip};
    for (int a = 0; a < 3; ++a) cols[a] = jw[a].cross(k.s);
    cols[3] = l * k.n_t;
    cols[4] = l * k.n_f;
    const Vec3 u = cols[3] * td + cols[4] * fd;  // velocity relative to F4
    // Inertial acceleration at qddot = 0, F4 components: alpha0 x s + 2 omega x u + omega x (omega x s) +
    // l (n_tt td^2 + 2 n_tf td fd + n_ff fd^2).
    const Vec3 a0 = alpha0.cross(k.s) + 2 * omega.cross(u) + omega.cross(omega.cross(k.s)) +
                    l * (k.n_tt * (td * td) + 2 * k.n_tf * (td * fd) + k.n_ff * (fd * fd));
    for (int a = 0; a < 5; ++a) {
      for (int c = a; c < 5; ++c) {
        const double v = mp * cols[a].dot(cols[c]);
        m(idx[a], idx[c]) += v;
        if (c != a) m(idx[c], idx[a]) += v;
      }
      b[idx[a]] += mp * cols[a].dot(a0);
      dv[idx[a]] += g * mp * k4.dot(cols[a]);
    }
  }
  // The exact pendulum block (spec 2.3): m_p l^2 cos^2 phi on theta, m_p l^2 on phi, no theta-phi coupling.
  // Set exactly so that round-off cannot introduce a spurious coupling.
  for (int it : {kTheta1, kTheta2}) {
    const double cf = std::cos(q[it + 1]);
    m(it, it) = mp * l * l * cf * cf;
    m(it + 1, it + 1) = mp * l * l;
    m(it, it + 1) = m(it + 1, it) = 0;
  }

  if (p_.seed_printed_potential) {
    // Remove the m_p g l c1 s2 (s phi1 + s phi2) term that the printed Eq. 18 omits (spec 2.4).
    const double sf = std::sin(q[kPhi1]) + std::sin(q[kPhi2]);
    dv[kLambda1] -= g * mp * l * (-s1 * s2) * sf;
    dv[kLambda2] -= g * mp * l * (c1 * c2) * sf;
    dv[kPhi1] -= g * mp * l * c1 * s2 * std::cos(q[kPhi1]);
    dv[kPhi2] -= g * mp * l * c1 * s2 * std::cos(q[kPhi2]);
  }
  b += dv;
}

void RigModel::accelerations(const Vec7& q, const Vec7& qd, double psi_dd, bool free_spin, Vec7* qdd,
                             double* motor_torque) const {
  Dynamics d;
  evaluate(q, qd, &d);
  Vec7 rhs = -d.bias;
  for (int i = 0; i < kNumCoords; ++i) rhs[i] -= p_.damping.c[i] * qd[i];
  if (free_spin) {
    *qdd = d.mass.ldlt().solve(rhs);
    if (motor_torque) *motor_torque = 0;
    return;
  }
  // Driven shaft: M_ff qdd_f = F_f - M_f,psi psi_dd - b_f (spec 2.5).
  using Mat6 = Eigen::Matrix<double, 6, 6>;
  using Vec6 = Eigen::Matrix<double, 6, 1>;
  const Mat6 mff = d.mass.bottomRightCorner<6, 6>();
  const Vec6 rf = rhs.tail<6>() - d.mass.block<6, 1>(1, 0) * psi_dd;
  const Vec6 af = mff.llt().solve(rf);
  (*qdd)[kPsi] = psi_dd;
  qdd->tail<6>() = af;
  // tau_psi = M_psi,psi psi_dd + M_psi,f qdd_f + b_psi + c_psi psidot.
  if (motor_torque)
    *motor_torque = d.mass(0, 0) * psi_dd + d.mass.block<1, 6>(0, 1).dot(af) + d.bias[0] +
                    p_.damping.c[kPsi] * qd[kPsi];
}

double RigModel::potential(const Vec7& q) const {
  const double s1 = std::sin(q[kLambda1]), c1 = std::cos(q[kLambda1]);
  const double s2 = std::sin(q[kLambda2]), c2 = std::cos(q[kLambda2]);
  const Vec3 k4(-s1, c1 * s2, c1 * c2);
  double v = p_.upper_mass * p_.cg_height * k4.z();
  v += p_.pendulum_mass * (k4.dot(pendulum_position_body(q, 0)) + k4.dot(pendulum_position_body(q, 1)));
  if (p_.seed_printed_potential)
    v -= p_.pendulum_mass * p_.pendulum_length * c1 * s2 * (std::sin(q[kPhi1]) + std::sin(q[kPhi2]));
  return p_.gravity * v;
}

Energies RigModel::energies(const Vec7& q, const Vec7& qd) const {
  Dynamics d;
  evaluate(q, qd, &d);
  Energies e;
  const Vec7 mq = d.mass * qd;
  e.kinetic = 0.5 * qd.dot(mq);
  e.potential = potential(q);
  e.p_psi = mq[kPsi];
  e.jacobi = e.kinetic - qd[kPsi] * e.p_psi + e.potential;
  return e;
}

Vec3 RigModel::pendulum_position_body(const Vec7& q, int i) const {
  const double hx = i == 0 ? p_.hinge_radius : -p_.hinge_radius;
  const int it = i == 0 ? kTheta1 : kTheta2;
  return Vec3(hx, 0, p_.hinge_height) + p_.pendulum_length * rod_direction(q[it], q[it + 1]);
}

Vec3 RigModel::pendulum_position_world(const Vec7& q, int i) const {
  return rot_zyx(q[kPsi], q[kLambda1], q[kLambda2]) * pendulum_position_body(q, i);
}

Vec3 RigModel::upper_cg_world(const Vec7& q) const {
  return rot_zyx(q[kPsi], q[kLambda1], q[kLambda2]) * Vec3(0, 0, p_.cg_height);
}

CompositeProperties RigModel::composite(const Vec7& q) const {
  CompositeProperties c;
  const double mp = p_.pendulum_mass;
  c.mass = p_.upper_mass + 2 * mp;
  const Vec3 s1 = pendulum_position_body(q, 0), s2 = pendulum_position_body(q, 1);
  c.center_body = (p_.upper_mass * Vec3(0, 0, p_.cg_height) + mp * (s1 + s2)) / c.mass;
  c.center_world = rot_zyx(q[kPsi], q[kLambda1], q[kLambda2]) * c.center_body;
  Mat3 io = Vec3(ix_o_, iy_o_, p_.i_zz).asDiagonal();
  for (const Vec3& s : {s1, s2}) io += mp * (s.squaredNorm() * Mat3::Identity() - s * s.transpose());
  c.inertia_o_body = io;
  return c;
}

}  // namespace fsdyn::rig
