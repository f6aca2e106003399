// Element checks U1-U6 of docs/reference/flexible-rig.md 6.1. References: Euler-Bernoulli closed forms
// (tip load P L^3/3EI, uniform load w L^4/8EI), the exact cantilever roots beta_n L (3.51602, 22.0345, 61.6972,
// 120.902) and the spec's [D] FE values (re-derived here, not only compared).
// Tolerances: closed forms exact at the nodes to 1e-10 (Hermite elements are exact for end loads); the FE
// frequency tables to 1e-4 (their printed digits); the convergence order of the first frequency >= 3.8
// (theory 4); the rod's converged frequencies (U6) to 1e-3. Label unit (as in tests/flex before the move).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include <Eigen/Dense>

#include "solvers/flex/beam_element.h"

namespace fsdyn::flex {
namespace {

// Cantilever of n equal elements, one bending plane (v, using Izz): K, M over nodes 1..n (4 DOF per node,
// both planes kept), root clamped.
struct Cantilever {
  Eigen::MatrixXd k, m;
  Eigen::VectorXd f;
};
Cantilever cantilever(const BeamSection& s, double l, int n) {
  const int nd = 4 * n;
  Cantilever c{Eigen::MatrixXd::Zero(nd, nd), Eigen::MatrixXd::Zero(nd, nd), Eigen::VectorXd::Zero(nd)};
  const double le = l / n;
  const Mat8 ke = element_stiffness(s, le), me = element_mass(s, le);
  for (int e = 0; e < n; ++e)
    for (int i = 0; i < 8; ++i)
      for (int j = 0; j < 8; ++j) {
        const int gi = 4 * (e - 1) + i, gj = 4 * (e - 1) + j;
        if (gi < 0 || gj < 0) continue;
        c.k(gi, gj) += ke(i, j);
        c.m(gi, gj) += me(i, j);
      }
  return c;
}

Eigen::VectorXd frequencies(const Cantilever& c) {  // rad/s, ascending
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(c.k, c.m);
  return es.eigenvalues().cwiseSqrt();
}

const BeamSection kRod = BeamSection::circular(0.005);
constexpr double kRodL = 0.29;

TEST(BeamElement, U1StiffnessHasFourRigidModesMassIsSpdGaussIsExact) {
  const double l = 0.37;
  BeamSection s = kRod;
  s.iyy *= 2.5;
  const Mat8 k = element_stiffness(s, l), m = element_mass(s, l);
  EXPECT_LT((k - k.transpose()).norm(), 1e-12 * k.norm());
  Eigen::SelfAdjointEigenSolver<Mat8> ek(k);
  int zeros = 0;
  for (int i = 0; i < 8; ++i) {
    EXPECT_GT(ek.eigenvalues()(i), -1e-12 * ek.eigenvalues().maxCoeff());
    if (std::abs(ek.eigenvalues()(i)) < 1e-12 * ek.eigenvalues().maxCoeff()) ++zeros;
  }
  EXPECT_EQ(zeros, 4);
  Eigen::SelfAdjointEigenSolver<Mat8> em(m);
  EXPECT_GT(em.eigenvalues().minCoeff(), 0);
  // Gauss material points reproduce the closed forms: m = sum w rhoA (v^T v + w^T w),
  // k = sum w (EIzz v''^T v'' + EIyy w''^T w'').
  const GaussRule g = gauss4(l);
  Mat8 mg = Mat8::Zero(), kg = Mat8::Zero();
  for (int i = 0; i < 4; ++i) {
    const Row8 v = v_row(g.s[i], l), w = w_row(g.s[i], l);
    mg += g.w[i] * s.mass_per_length() * (v.transpose() * v + w.transpose() * w);
    const auto h2 = hermite_ds2(g.s[i] / l, l);
    Row8 v2 = Row8::Zero(), w2 = Row8::Zero();
    const int iv[4] = {0, 1, 4, 5}, iw[4] = {2, 3, 6, 7};
    for (int j = 0; j < 4; ++j) v2(iv[j]) = h2[j], w2(iw[j]) = h2[j];
    kg += g.w[i] * s.youngs_modulus * (s.izz * v2.transpose() * v2 + s.iyy * w2.transpose() * w2);
  }
  EXPECT_LT((mg - m).norm(), 1e-12 * m.norm());
  EXPECT_LT((kg - k).norm(), 1e-12 * k.norm());
}

TEST(BeamElement, U2TipLoadExactAtNodesForAnyMesh) {
  const double ei = kRod.youngs_modulus * kRod.izz;
  for (int n : {1, 2, 5}) {
    const Cantilever c = cantilever(kRod, kRodL, n);
    Eigen::VectorXd f = Eigen::VectorXd::Zero(4 * n);
    f(4 * (n - 1)) = 1.0;  // 1 N along v at the tip
    const Eigen::VectorXd d = c.k.ldlt().solve(f);
    EXPECT_NEAR(d(4 * (n - 1)), std::pow(kRodL, 3) / (3 * ei), 1e-10 * 1.26184e-3) << n;
    EXPECT_NEAR(d(4 * (n - 1) + 1), kRodL * kRodL / (2 * ei), 1e-10 * 6.5267e-3) << n;
    EXPECT_NEAR(d(4 * (n - 1)), 1.26184e-3, 1e-8);  // spec value, 6 digits
  }
}

TEST(BeamElement, U3UniformLoadTipExactWithConsistentLoads) {
  const double ei = kRod.youngs_modulus * kRod.iyy, q = 3.0;
  for (int n : {1, 3}) {
    Cantilever c = cantilever(kRod, kRodL, n);
    Eigen::VectorXd f = Eigen::VectorXd::Zero(4 * n);
    const auto fe = element_uniform_load(0, q, kRodL / n);
    for (int e = 0; e < n; ++e)
      for (int i = 0; i < 8; ++i)
        if (4 * (e - 1) + i >= 0) f(4 * (e - 1) + i) += fe(i);
    const Eigen::VectorXd d = c.k.ldlt().solve(f);
    const double ref = q * std::pow(kRodL, 4) / (8 * ei);
    EXPECT_NEAR(d(4 * (n - 1) + 2), ref, 1e-10 * ref) << n;
  }
}

TEST(BeamElement, U4CantileverFrequenciesConvergeAtOrderFour) {
  BeamSection s;  // any section: hat(w) = w sqrt(rhoA L^4 / EI)
  s.area = 1e-4;
  s.iyy = s.izz = 1e-9;
  const double l = 1.0, scale = std::sqrt(s.mass_per_length() * std::pow(l, 4) / (s.youngs_modulus * s.izz));
  auto hat = [&](int n) { return Eigen::VectorXd(frequencies(cantilever(s, l, n)) * scale); };
  // Each frequency appears twice (two identical planes): take every other one.
  const Eigen::VectorXd h1 = hat(1), h2 = hat(2), h4 = hat(4), h8 = hat(8);
  EXPECT_NEAR(h1(0), 3.5327, 1e-4 * 3.5327);
  EXPECT_NEAR(h1(2), 34.807, 1e-4 * 34.807);
  EXPECT_NEAR(h2(0), 3.5177, 1e-4 * 3.5177);
  EXPECT_NEAR(h2(2), 22.2215, 1e-4 * 22.2215);
  const double r4[4] = {3.5161, 22.0602, 62.1749, 122.658}, r8[4] = {3.5160, 22.0363, 61.7347, 121.173};
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(h4(2 * i), r4[i], 1e-4 * r4[i]) << i;
    EXPECT_NEAR(h8(2 * i), r8[i], 1e-4 * r8[i]) << i;
  }
  // Observed order of the first frequency error against the exact root 3.51602 (1.87510407^2).
  const double exact = std::pow(1.875104069, 2);
  const double e2 = h2(0) - exact, e4 = h4(0) - exact, e8 = h8(0) - exact;
  EXPECT_GT(std::log2(e2 / e4), 3.8);
  EXPECT_GT(std::log2(e4 / e8), 3.8);
}

TEST(BeamElement, U5TwoPlanesSeparateWithoutCrossCoupling) {
  BeamSection s = kRod;
  s.iyy = 4.0 * s.izz;  // w-plane twice as stiff in frequency
  const Cantilever c = cantilever(s, kRodL, 4);
  // No entry couples a v-DOF (local 0, 1) with a w-DOF (local 2, 3).
  double cross = 0;
  for (int i = 0; i < c.k.rows(); ++i)
    for (int j = 0; j < c.k.cols(); ++j)
      if ((i % 4 < 2) != (j % 4 < 2)) cross = std::max({cross, std::abs(c.k(i, j)), std::abs(c.m(i, j))});
  EXPECT_LE(cross, 1e-12);
  const Eigen::VectorXd w = frequencies(c);
  // The two families: w-plane frequencies are exactly 2x the v-plane ones.
  const Cantilever cv = cantilever(kRod, kRodL, 4);
  const Eigen::VectorXd wv = frequencies(cv);
  EXPECT_NEAR(w(0), wv(0), 1e-10 * wv(0));  // eigen-solver round-off
  EXPECT_NEAR(w(1), 2.0 * wv(0), 1e-10 * wv(0));
}

TEST(BeamElement, U6RodCantileverHz) {
  const Eigen::VectorXd w = frequencies(cantilever(kRod, kRodL, 40)) / (2 * std::numbers::pi);
  const double ref[3] = {43.066, 269.89, 755.69};
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(w(2 * i), ref[i], 1e-3 * ref[i]) << i;
}

}  // namespace
}  // namespace fsdyn::flex
