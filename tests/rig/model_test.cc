// Kinematics and model assembly, docs/reference/rigid-pendulum.md section 6.1 (K1-K7) and the droop solver P2.
#include <cmath>
#include <random>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include "solvers/common/rotation.h"
#include "solvers/rig/equilibrium.h"
#include "solvers/rig/rig_model.h"
#include "tests/rig/seed_cases.h"

namespace fsdyn::rig {
namespace {

// K1: elementary rotations are orthonormal, R14 = Rz Ry Rx, and its third row is k4 (spec 1.3).
TEST(RigKinematics, K1RotationsOrthonormalAndK4IsThirdRow) {
  std::mt19937 gen(7);
  std::uniform_real_distribution<double> u(-3, 3);
  for (int i = 0; i < 50; ++i) {
    const double a = u(gen), b = u(gen), c = u(gen);
    EXPECT_LT(orthonormality_error(rot_x(a)), 1e-14);
    EXPECT_LT(orthonormality_error(rot_y(b)), 1e-14);
    EXPECT_LT(orthonormality_error(rot_z(c)), 1e-14);
    const Mat3 r = rot_zyx(0, b, c);
    EXPECT_LT((r - rot_y(b) * rot_x(c)).cwiseAbs().maxCoeff(), 1e-15);
    const Vec3 k4(-std::sin(b), std::cos(b) * std::sin(c), std::cos(b) * std::cos(c));
    EXPECT_LT((r.row(2).transpose() - k4).norm(), 1e-15);
  }
}

// K2: upper CG position equals the seed's Eq. 6 closed form.
TEST(RigKinematics, K2UpperCgMatchesSeedEq6) {
  const RigModel m(test::s_run(2));
  const double p = m.params().cg_height;
  std::mt19937 gen(3);
  std::uniform_real_distribution<double> u(-1.2, 1.2);
  for (int i = 0; i < 20; ++i) {
    Vec7 q = Vec7::Zero();
    q[kPsi] = 3 * u(gen);
    q[kLambda1] = u(gen);
    q[kLambda2] = u(gen);
    const double cp = std::cos(q[0]), sp = std::sin(q[0]), s1 = std::sin(q[1]), c1 = std::cos(q[1]),
                 s2 = std::sin(q[2]), c2 = std::cos(q[2]);
    const Vec3 ref(p * (cp * s1 * c2 + sp * s2), p * (sp * s1 * c2 - cp * s2), p * c1 * c2);
    EXPECT_LT((m.upper_cg_world(q) - ref).norm(), 1e-14);
  }
}

// K3: omega of spec 2.1 equals the axial vector of R14^T dR14/dt by central differences.
TEST(RigKinematics, K3AngularVelocityMatchesFiniteDifference) {
  const double psi = 0.3, l1 = 0.4, l2 = -0.7, wp = 10.5, w1 = 0.8, w2 = -1.3, h = 1e-6;
  auto r = [&](double t) { return rot_zyx(psi + wp * t, l1 + w1 * t, l2 + w2 * t); };
  const Mat3 rdot = (r(h) - r(-h)) / (2 * h);
  const Vec3 w_fd = unskew(r(0).transpose() * rdot);
  const Vec3 w(w2 - wp * std::sin(l1), wp * std::cos(l1) * std::sin(l2) + w1 * std::cos(l2),
               wp * std::cos(l1) * std::cos(l2) - w1 * std::sin(l2));
  EXPECT_LT((w - w_fd).norm(), 1e-8);
}

// K4: beta(0.05, 0.05) = 0.0706959 rad (spec 6.1).
TEST(RigKinematics, K4HalfConeAngle) {
  EXPECT_NEAR(half_cone_angle(0.05, 0.05), 0.0706959, 1e-7);
  EXPECT_NEAR(half_cone_angle(0.05, 0.05), std::acos(std::cos(0.05) * std::cos(0.05)), 1e-12);
}

// K5: M symmetric positive definite, independent of psi and g, exact pendulum block, no cross block.
TEST(RigModelTest, K5MassMatrixStructure) {
  RigParams p = test::s_run(1);
  Vec7 q;
  q << 0.3, 0.1, -0.2, -1.1, 0.3, 1.2, -0.25;
  Vec7 qd;
  qd << 10.5, 0.1, 0.2, -0.3, 0.4, 0.5, -0.6;
  Dynamics d1, d2, d3;
  RigModel(p).evaluate(q, qd, &d1);
  Vec7 q2 = q;
  q2[kPsi] = 2.1;
  RigModel(p).evaluate(q2, qd, &d2);
  p.gravity = 0;
  RigModel(p).evaluate(q, qd, &d3);
  EXPECT_LT((d1.mass - d1.mass.transpose()).cwiseAbs().maxCoeff(), 1e-16);
  EXPECT_GT(Eigen::SelfAdjointEigenSolver<Mat7>(d1.mass).eigenvalues().minCoeff(), 0);
  EXPECT_LT((d1.mass - d2.mass).cwiseAbs().maxCoeff(), 1e-16);
  EXPECT_LT((d1.mass - d3.mass).cwiseAbs().maxCoeff(), 1e-16);
  const double ml2 = p.pendulum_mass * p.pendulum_length * p.pendulum_length;
  EXPECT_NEAR(d1.mass(kTheta1, kTheta1), ml2 * std::pow(std::cos(q[kPhi1]), 2), 1e-17);
  EXPECT_NEAR(d1.mass(kPhi1, kPhi1), ml2, 1e-17);
  EXPECT_NEAR(d1.mass(kTheta2, kTheta2), ml2 * std::pow(std::cos(q[kPhi2]), 2), 1e-17);
  EXPECT_EQ(d1.mass(kTheta1, kPhi1), 0.0);
  for (int i : {kTheta1, kPhi1})
    for (int j : {kTheta2, kPhi2}) EXPECT_EQ(d1.mass(i, j), 0.0);
}

// K6: the golden state of the spec's Annex 2 (SymPy derivation), relative 1e-9.
TEST(RigModelTest, K6GoldenStateAnnex2) {
  RigParams p = test::s_run(2);
  p.cg_height = 0.07600420268;
  EXPECT_NEAR(balanced_cg_height(test::s_run(2), 10.5, test::kG), 0.07600420268, 1e-10);
  const RigModel m(p);
  Vec7 q, qd;
  q << 0.3, 0.05, -0.03, -1.2, 0.1, 1.3, -0.05;
  qd << 10.5, 0.1, -0.2, 0.3, -0.1, 0.05, 0.2;
  Mat7 mref;
  mref << 5.266387553e-01, 5.393716372e-03, -2.396863762e-02, -1.662652384e-04, 5.407170866e-03,
      -2.084019610e-04, -5.893489861e-03,  //
      5.393716372e-03, 3.457237135e-01, -8.376201604e-04, 6.813504568e-03, 3.689509695e-04, 6.612189412e-03,
      -4.152148900e-05,  //
      -2.396863762e-02, -8.376201604e-04, 4.876603064e-01, -8.654559164e-05, 4.329904101e-03,
      -4.496078409e-05, 4.256258161e-03,  //
      -1.662652384e-04, 6.813504568e-03, -8.654559164e-05, 9.254645554e-04, 0, 0, 0,  //
      5.407170866e-03, 3.689509695e-04, 4.329904101e-03, 0, 9.347812500e-04, 0, 0,    //
      -2.084019610e-04, 6.612189412e-03, -4.496078409e-05, 0, 0, 9.324462437e-04, 0,  //
      -5.893489861e-03, -4.152148900e-05, 4.256258161e-03, 0, 0, 0, 9.347812500e-04;
  Vec7 bref;
  bref << -0.025012335, -0.446613081, -0.929615932, 0.067212137, 0.047757366, 0.035432088, -0.030420137;
  Dynamics d;
  m.evaluate(q, qd, &d);
  for (int i = 0; i < 7; ++i)
    for (int j = 0; j < 7; ++j) {
      if (mref(i, j) == 0) EXPECT_LT(std::abs(d.mass(i, j)), 1e-15) << i << "," << j;
      else EXPECT_NEAR(d.mass(i, j), mref(i, j), 1e-9 * std::abs(mref(i, j)) + 1e-18) << i << "," << j;
    }
  // b is printed to 9 decimals (absolute 5e-10), so rel 1e-9 where the digits allow it.
  for (int i = 0; i < 7; ++i) EXPECT_NEAR(d.bias[i], bref[i], std::max(1e-9 * std::abs(bref[i]), 6e-10)) << i;
  Vec7 qdd;
  double tau;
  m.accelerations(q, qd, 0, false, &qdd, &tau);
  const double qdd_ref[6] = {4.913381732, 2.257948913, -109.23602615, -63.273482785, -72.839351531, 22.051933645};
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(qdd[i + 1], qdd_ref[i], 1e-9 * std::abs(qdd_ref[i])) << i;
  EXPECT_NEAR(tau, -0.491382269, 1e-9 * 0.491382269 + 5e-10);
  const Energies e = m.energies(q, qd);
  EXPECT_NEAR(e.kinetic, 29.0799916165, 1e-9 * 29.08);
  // V is printed to 10 decimals; allow one unit of the last digit (printed value truncated, not rounded).
  EXPECT_NEAR(e.potential, -0.0113374175, 1e-10);
  EXPECT_NEAR(e.p_psi, 5.5332603150, 1e-9 * 5.533);
  EXPECT_NEAR(e.jacobi, -29.0305791088, 1e-9 * 29.03);
}

// K7: V contains the l c1 s2 (s phi1 + s phi2) term that the printed Eq. 18 lacks; V is position-based.
TEST(RigModelTest, K7PotentialContainsMissingTerm) {
  RigParams p = test::s_run(2);
  const RigModel m(p);
  Vec7 q = equilibrium_coordinates(p, 10.5);
  q[kLambda2] = 0.1;
  Vec7 q0 = q;
  q[kPhi1] = q[kPhi2] = 0.2;
  // Position-based reference: g (m_u z_u + m_p (z_1 + z_2)) with world positions from R14.
  auto v_positions = [&](const Vec7& x) {
    return p.gravity * (p.upper_mass * m.upper_cg_world(x).z() +
                        p.pendulum_mass * (m.pendulum_position_world(x, 0).z() + m.pendulum_position_world(x, 1).z()));
  };
  EXPECT_NEAR(m.potential(q) - m.potential(q0), v_positions(q) - v_positions(q0), 1e-14);
  // The seed-printed variant differs by exactly m_p g l c1 s2 (s phi1 + s phi2).
  RigParams pp = p;
  pp.seed_printed_potential = true;
  const double missing = p.pendulum_mass * p.gravity * p.pendulum_length * std::cos(0.0) * std::sin(0.1) * 2 * std::sin(0.2);
  EXPECT_NEAR(m.potential(q) - RigModel(pp).potential(q), missing, 1e-14);
  EXPECT_GT(std::abs(missing), 1e-4);
}

// The gradient dV/dq returned with the dynamics equals a central difference of V (both potentials).
TEST(RigModelTest, PotentialGradientMatchesFiniteDifference) {
  for (bool printed : {false, true}) {
    RigParams p = test::s_run(3);
    p.seed_printed_potential = printed;
    const RigModel m(p);
    Vec7 q;
    q << 0.2, 0.11, -0.07, -1.0, 0.2, 1.4, -0.3;
    Dynamics d;
    m.evaluate(q, Vec7::Zero(), &d);
    for (int j = 0; j < 7; ++j) {
      Vec7 a = q, b = q;
      a[j] += 1e-6;
      b[j] -= 1e-6;
      EXPECT_NEAR(d.grad_v[j], (m.potential(a) - m.potential(b)) / 2e-6, 1e-8) << j << " printed " << printed;
    }
  }
}

// P2: the droop solver (spec 6.2).
TEST(RigEquilibrium, P2DroopAngle) {
  EXPECT_NEAR(droop_angle(0.833, 0.1625, 10.5, test::kG), 1.283825, 1e-6);
  EXPECT_NEAR(droop_angle(1.0, 0.325, 10.47198, test::kG), 1.3516, 1e-4);
  EXPECT_NEAR(droop_angle(0.833, 0.1625, 7.3304, test::kG), 1.0184, 1e-4);
  EXPECT_DOUBLE_EQ(droop_angle(0.833, 0.1625, 10.5, 0), M_PI / 2);
  const double d = droop_angle(0.833, 0.1625, 10.5, test::kG);
  EXPECT_NEAR(test::kG * std::tan(d), 10.5 * 10.5 * (0.833 + 0.1625 * std::sin(d)), 1e-10);
}

}  // namespace
}  // namespace fsdyn::rig
