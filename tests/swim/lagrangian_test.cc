// Discrete beam and discrete Lagrangian checks, spec section 11 T8-T9.
// References: central finite differences of L_d and of the residual R (independent of the hand-written
// derivatives of spec 7.4-7.5); the closed forms K_2 = sin(psi)/dl, W = sum EI sin^2(psi)/(2 dl) (4.3-4.4).
#include <gtest/gtest.h>

#include <random>

#include "solvers/swim/swim.h"

namespace fsdyn::swim {
namespace {

struct Pair {
  VecX a, b;
};

Pair random_pair(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  Pair p;
  p.a = VecX::Zero(n + 2);
  p.a[0] = 0.3;
  p.a[1] = -0.1;
  double th = 0.4 * u(rng);
  for (int k = 0; k < n; ++k) p.a[2 + k] = (th += 0.25 * u(rng));
  p.b = p.a;
  for (int i = 0; i < n + 2; ++i) p.b[i] += 2e-3 * u(rng);
  return p;
}

double rel_err(const VecX& x, const VecX& ref) { return (x - ref).cwiseAbs().maxCoeff() / ref.cwiseAbs().maxCoeff(); }

class LagrangianTest : public ::testing::TestWithParam<LagrangianVariant> {};

TEST_P(LagrangianTest, T8_SlotDerivativesAndJacobian) {
  SwimParams prm;  // case i): N = 9, 4 panels per element
  prm.variant = GetParam();
  prm.stiffness.kind = StiffnessProfile::Kind::kLinear;  // non-uniform to exercise EI_j
  prm.stiffness.ei_head = 10;
  prm.stiffness.ei_tail = 3;
  const Swimmer sw(prm);
  const DiscreteLagrangian ld(sw.model(), prm.time_step);
  const Pair pr = random_pair(prm.elements, 5);
  const FrozenMetric fa = sw.metric(pr.a, true);
  const int nq = prm.elements + 2;
  const double h = 1e-6;
  VecX fd1(nq), fd2(nq);
  for (int i = 0; i < nq; ++i) {
    VecX ap = pr.a, am = pr.a, bp = pr.b, bm = pr.b;
    ap[i] += h;
    am[i] -= h;
    bp[i] += h;
    bm[i] -= h;
    fd1[i] = (ld.value(sw.metric(ap, false), pr.b) - ld.value(sw.metric(am, false), pr.b)) / (2 * h);
    fd2[i] = (ld.value(fa, bp) - ld.value(fa, bm)) / (2 * h);
  }
  const double e1 = rel_err(ld.d1(fa, pr.b), fd1), e2 = rel_err(ld.d2(fa, pr.b), fd2);
  std::printf("D1 L_d rel. error %.3e, D2 L_d rel. error %.3e (tol 1e-7)\n", e1, e2);
  EXPECT_LT(e1, 1e-7);
  EXPECT_LT(e2, 1e-7);
  // Newton Jacobian dR/db = dD1/db against central differences of D1 in b (metric frozen at a).
  const MatX kj = ld.d1_jacobian(fa, pr.b);
  MatX fdj(nq, nq);
  for (int i = 0; i < nq; ++i) {
    VecX bp = pr.b, bm = pr.b;
    bp[i] += h;
    bm[i] -= h;
    fdj.col(i) = (ld.d1(fa, bp) - ld.d1(fa, bm)) / (2 * h);
  }
  const double ej = (kj - fdj).cwiseAbs().maxCoeff() / fdj.cwiseAbs().maxCoeff();
  std::printf("Newton Jacobian rel. error %.3e (tol 1e-6)\n", ej);
  EXPECT_LT(ej, 1e-6);
}

INSTANTIATE_TEST_SUITE_P(Variants, LagrangianTest,
                         ::testing::Values(LagrangianVariant::kPaper, LagrangianVariant::kAngle));

TEST(Kinematics, T9_ConstraintsCurvatureAndEnergy) {
  const int n = 9;
  const double dl = 1.0 / n;
  const Chain ch(n, dl);
  const Pair pr = random_pair(n, 9);
  EXPECT_LT(ch.constraint_residual(ch.centres(pr.a), pr.a), 1e-14);
  // W(a, a) = sum EI sin^2(psi)/(2 dl), i.e. K_2 = sin(psi)/dl (4.3-4.4).
  std::vector<double> ei(n - 1);
  for (int j = 0; j < n - 1; ++j) ei[j] = 1.0 + j;
  const MidpointStoredEnergy w(ei, dl, LagrangianVariant::kPaper);
  const VecX psi = ch.joint_angles(pr.a);
  double ref = 0;
  for (int j = 0; j < n - 1; ++j) ref += ei[j] * std::pow(std::sin(psi[j]) / dl, 2) * dl / 2;
  EXPECT_NEAR(w.value(pr.a, pr.a), ref, 1e-14 * ref);
  // Small angle: torsional spring EI psi^2/(2 dl) within 1e-8 relative at psi = 1e-4.
  VecX q = VecX::Zero(n + 2);
  q[2 + 5] = 1e-4;  // psi_5 = 1e-4, psi_6 = -1e-4 (theta_6 alone raised)
  const double spring = (ei[4] + ei[5]) * 1e-8 / (2 * dl);
  EXPECT_NEAR(w.value(q, q), spring, 1e-8 * spring);
}

}  // namespace
}  // namespace fsdyn::swim
