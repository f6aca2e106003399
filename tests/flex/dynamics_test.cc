// Rig model checks G1 (DOF count) and C3 (Lagrangian oracle) of docs/reference/flexible-rig.md 6.4-6.5.
// C3 reference: M and h re-derived by central finite differences of an independently coded kinetic and
// potential energy (T, V written from spec 2.2-2.5 with explicit rotation matrices, not from dynamics.cc):
// M = d2T/dqd2, h = (d2T/dqd dq) qd - dT/dq + dV/dq. Tolerance 1e-5 relative (FD); the O(n^2) fast path
// and the point route must agree to 1e-10.
#include <gtest/gtest.h>

#include <random>

#include "solvers/common/rotation.h"
#include "solvers/flex/dynamics.h"
#include "solvers/flex/seed_rig.h"

namespace fsdyn::flex {
namespace {

TEST(RigModel, G1DegreesOfFreedom) {
  FieldViolations v;
  const FlexModel m1 = seed_rig({});
  validate_model(m1, v);
  ASSERT_TRUE(v.empty()) << v.list()[0].field << ": " << v.list()[0].description;
  EXPECT_EQ(3 + assemble(m1).n, 19);
  SeedRigOptions o;
  o.arm_elements = o.rod_elements = 2;
  EXPECT_EQ(3 + assemble(seed_rig(o)).n, 43);
  // General count 3 + 2 (4 n_a + 8 n_r - 4) [spec 1.5].
  o.arm_elements = 3;
  o.rod_elements = 4;
  EXPECT_EQ(3 + assemble(seed_rig(o)).n, 3 + 2 * (4 * 3 + 8 * 4 - 4));
}

// Independent energies (spec 2.2, 2.5): omega from the rotation sequence, b = T^T e3.
Vec3 omega_of(const Eigen::Vector3d& l, const Eigen::Vector3d& ld) {
  return rot_x(l(1)).transpose() * rot_y(l(0)).transpose() * Vec3(0, 0, ld(2)) +
         rot_x(l(1)).transpose() * Vec3(0, ld(0), 0) + Vec3(ld(1), 0, 0);
}
double kinetic(const AssembledModel& am, const Eigen::VectorXd& q, const Eigen::VectorXd& qd) {
  const Vec3 w = omega_of(q.head<3>(), qd.head<3>());
  const Eigen::VectorXd d = q.tail(am.n), dd = qd.tail(am.n);
  double t = 0.5 * am.lower_shaft_inertia * qd(2) * qd(2);
  for (const auto& p : am.points) {
    const Vec3 v = w.cross(p.r0 + p.s * d) + p.s * dd;
    t += 0.5 * p.mass * v.squaredNorm();
  }
  for (const auto& r : am.rotors) {
    const Vec3 wc = w + r.psi * dd;
    t += 0.5 * wc.dot(r.inertia * wc);
  }
  return t;
}
double potential(const AssembledModel& am, const Eigen::VectorXd& q) {
  const Mat3 t = rot_z(q(2)) * rot_y(q(0)) * rot_x(q(1));
  const Vec3 b = t.transpose() * Vec3::UnitZ();
  const Eigen::VectorXd d = q.tail(am.n);
  double v = 0.5 * d.dot(am.k * d);
  for (const auto& p : am.points) v += am.gravity * p.mass * b.dot(p.r0 + p.s * d);
  return v;
}

TEST(RigModel, C3EquationsMatchLagrangianOracle) {
  SeedRigOptions o;
  o.arm_elements = 2;
  o.rod_elements = 2;
  for (auto mode : {AttachmentMode::kSeed, AttachmentMode::kConsistent}) {
    FlexModel m = seed_rig(o);
    m.attachment = mode;
    const AssembledModel am = assemble(m);
    const int nt = 3 + am.n;
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-1, 1);
    Eigen::VectorXd q(nt), qd(nt);
    for (int i = 0; i < nt; ++i) {
      q(i) = i < 3 ? 0.3 * u(rng) : 2e-3 * u(rng);
      qd(i) = i < 3 ? 3.0 * u(rng) : 0.05 * u(rng);
    }
    Evaluation fast, pw;
    evaluate(am, q, qd, {}, fast);
    evaluate_pointwise(am, q, qd, {}, pw);
    EXPECT_LT((fast.m - pw.m).norm(), 1e-10 * pw.m.norm());
    EXPECT_LT((fast.h - pw.h).norm(), 1e-10 * pw.h.norm());
    EXPECT_LT((fast.c_ee - pw.c_ee).norm(), 1e-10 * (1 + pw.c_ee.norm()));

    // FD oracle. p_i(q, qd) = dT/dqd_i (exact by central differences: T is quadratic in qd).
    const double eps_v = 1e-3, eps_q = 1e-6;
    auto momentum = [&](const Eigen::VectorXd& qq, const Eigen::VectorXd& vv) {
      Eigen::VectorXd p(nt);
      for (int i = 0; i < nt; ++i) {
        Eigen::VectorXd a = vv, b = vv;
        a(i) += eps_v;
        b(i) -= eps_v;
        p(i) = (kinetic(am, qq, a) - kinetic(am, qq, b)) / (2 * eps_v);
      }
      return p;
    };
    Eigen::MatrixXd m_fd(nt, nt);
    for (int j = 0; j < nt; ++j) {
      Eigen::VectorXd a = qd, b = qd;
      a(j) += eps_v;
      b(j) -= eps_v;
      m_fd.col(j) = (momentum(q, a) - momentum(q, b)) / (2 * eps_v);
    }
    EXPECT_LT((m_fd - fast.m).norm(), 1e-5 * fast.m.norm()) << "M, mode " << int(mode);
    const Eigen::VectorXd pdot = (momentum(q + eps_q * qd, qd) - momentum(q - eps_q * qd, qd)) / (2 * eps_q);
    Eigen::VectorXd dtdq(nt), dvdq(nt);
    for (int i = 0; i < nt; ++i) {
      Eigen::VectorXd a = q, b = q;
      const double e = i < 3 ? 1e-6 : 1e-8;
      a(i) += e;
      b(i) -= e;
      dtdq(i) = (kinetic(am, a, qd) - kinetic(am, b, qd)) / (2 * e);
      dvdq(i) = (potential(am, a) - potential(am, b)) / (2 * e);
    }
    const Eigen::VectorXd h_fd = pdot - dtdq + dvdq;
    EXPECT_LT((h_fd - fast.h).norm(), 1e-5 * fast.h.norm()) << "h, mode " << int(mode);
  }
}

}  // namespace
}  // namespace fsdyn::flex
