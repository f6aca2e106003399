// Panel method and added-mass checks, spec section 11 T1-T7.
// References: analytic added masses of a circle and an ellipse in 2D potential flow (per unit depth):
// translation normal to the semi-axis a: rho_f pi a^2; along it: rho_f pi b^2; rotation
// rho_f pi (a^2 - b^2)^2 / 8 (Milne-Thomson, Theoretical Hydrodynamics, 9.23; spec 11 T1-T3).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "solvers/swim/added_mass.h"
#include "solvers/swim/outline.h"

namespace fsdyn::swim {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kRho = 10.0;

// Ellipse with semi-axes a (along x) and b, P nodes uniform in the parameter angle, counterclockwise.
PanelBody ellipse_body(double a, double b, int p) {
  PanelBody body;
  body.n_elements = 1;
  body.element_centre = {Vec2::Zero()};
  body.element_angle = {0.0};
  for (int i = 0; i < p; ++i) {
    const double t = 2 * kPi * i / p;
    body.nodes.emplace_back(a * std::cos(t), b * std::sin(t));
    body.panels.push_back({i, (i + 1) % p, 0});
  }
  return body;
}

double rel(double x, double ref) { return (x - ref) / ref; }

TEST(PanelCircle, T1_AddedMassErrorBoundAndOrder) {
  const double ref = kRho * kPi;  // a = 1
  double err100 = 0, err400 = 0;
  for (int p : {36, 100, 108, 400}) {
    const Eigen::Matrix3d m = rigid_added_mass(ellipse_body(1, 1, p), kRho, Vec2::Zero());
    for (int d = 0; d < 2; ++d) {
      const double e = rel(m(d, d), ref);
      EXPECT_GT(e, 0) << "P = " << p;
      EXPECT_LE(e, 2.0 / p) << "P = " << p;
    }
    EXPECT_LT(std::abs(m(0, 1)) / ref, 1e-10);
    EXPECT_LT(std::abs(m(1, 0)) / ref, 1e-10);
    EXPECT_LT(std::abs(m(2, 2)) / ref, 1e-10);
    EXPECT_LT(std::abs(m(0, 2)) / ref, 1e-10);
    if (p == 100) err100 = rel(m(1, 1), ref);
    if (p == 400) err400 = rel(m(1, 1), ref);
    std::printf("circle P = %4d: m_yy rel. error %.3e (prototype 36: 3.5e-2, 400: 3.4e-3)\n", p, rel(m(1, 1), ref));
  }
  const double order = std::log(err100 / err400) / std::log(4.0);
  std::printf("observed order P = 100 -> 400: %.3f\n", order);
  EXPECT_GE(order, 0.8);
  EXPECT_LE(order, 2.2);
}

TEST(PanelEllipse, T2_AddedMassAndRotation) {
  const double a = 0.5;
  for (double ratio : {1.0, 0.2, 0.04}) {
    const double b = ratio * a;
    const double myy = kRho * kPi * a * a, mxx = kRho * kPi * b * b;
    const double jr = kRho * kPi * std::pow(a * a - b * b, 2) / 8;
    for (int p : {36, 108, 400}) {
      const Eigen::Matrix3d m = rigid_added_mass(ellipse_body(a, b, p), kRho, Vec2::Zero());
      const double tol = p == 400 ? 0.005 : 2.0 / p;
      EXPECT_LE(std::abs(rel(m(1, 1), myy)), tol) << "b/a " << ratio << " P " << p;
      EXPECT_LE(std::abs(rel(m(0, 0), mxx)), std::max(tol, 2.0 / p)) << "b/a " << ratio << " P " << p;
      if (ratio < 1) {
        EXPECT_LE(std::abs(rel(m(2, 2), jr)), tol) << "b/a " << ratio << " P " << p;
      } else {
        EXPECT_LT(std::abs(m(2, 2)) / myy, 1e-10);
      }
      std::printf("ellipse b/a %.2f P %3d: m_yy %+.3e m_xx %+.3e J %+.3e (rel. errors)\n", ratio, p,
                  rel(m(1, 1), myy), rel(m(0, 0), mxx), ratio < 1 ? rel(m(2, 2), jr) : m(2, 2));
    }
  }
}

TEST(PanelEllipse, T3_FlatPlateLimit) {
  const double a = 0.5, b = 0.04 * a;
  const Eigen::Matrix3d m = rigid_added_mass(ellipse_body(a, b, 1600), kRho, Vec2::Zero());
  const double eyy = rel(m(1, 1), kRho * kPi * a * a), exx = rel(m(0, 0), kRho * kPi * b * b);
  std::printf("plate limit P = 1600: m_yy %.3e (tol 2e-3), m_xx %.3e (tol 0.1)\n", eyy, exx);
  EXPECT_LE(std::abs(eyy), 2e-3);
  EXPECT_LE(std::abs(exx), 0.1);
}

// Straight chain outline (default ellipse-taper, h0 = 0.1, l = 1) and its MM.
ElementAddedMass chain_mm(int n, int panels, const VecX& q, bool derivs = false) {
  const Chain ch(n, 1.0 / n);
  const HalfWidth h = ellipse_taper(0.1, 1.0);
  const PanelBody body = build_outline(ch, q, h, panels / 2);
  std::vector<ShapeDirection> dirs;
  if (derivs) dirs = outline_shape_directions(ch, q, h, panels / 2);
  return element_added_mass(body, kRho, dirs);
}

VecX straight(int n) {
  VecX q = VecX::Zero(n + 2);
  q[0] = 0.5 / n;
  return q;
}

TEST(ChainOutline, T4_RigidModeSumsMatchEllipse) {
  const double mv = kRho * kPi * 0.25, jr = kRho * kPi * std::pow(0.25 - 0.01, 2) / 8;
  struct Case { int n; double tol_normal, tol_rot; };
  for (Case c : {Case{9, 0.02, 0.005}, Case{27, 0.01, 0.005}}) {
    const ElementAddedMass am = chain_mm(c.n, 4, straight(c.n));
    double normal = 0;
    VecX e = VecX::Zero(2 * c.n);
    for (int i = 0; i < c.n; ++i) {
      for (int k = 0; k < c.n; ++k) normal += am.mm(2 * i, 2 * k);
      e[2 * i] = (i + 0.5) / c.n - 0.5;
      e[2 * i + 1] = 1;
    }
    const double rot = e.dot(am.mm * e);
    std::printf("chain N = %d, 4 p/el: normal %+.3e (prototype %s), rotation %+.3e (prototype %s)\n", c.n,
                rel(normal, mv), c.n == 9 ? "+1.46e-2" : "+6.4e-3", rel(rot, jr), c.n == 9 ? "+2.1e-3" : "+1.6e-3");
    EXPECT_LE(std::abs(rel(normal, mv)), c.tol_normal);
    EXPECT_LE(std::abs(rel(rot, jr)), c.tol_rot);
  }
}

VecX bent(int n, std::mt19937& rng, double amp) {
  std::uniform_real_distribution<double> u(-amp, amp);
  VecX q = straight(n);
  double th = u(rng);
  q[2] = th;
  for (int k = 1; k < n; ++k) q[2 + k] = (th += u(rng));
  return q;
}

TEST(ChainOutline, T5_MatrixProperties) {
  std::mt19937 rng(7);
  const int n = 9;
  const VecX q = bent(n, rng, 0.3);
  const ElementAddedMass am = chain_mm(n, 4, q);
  std::printf("raw asymmetry %.3e (prototype 6e-3), tol 2e-2\n", am.raw_asymmetry);
  EXPECT_LT(am.raw_asymmetry, 0.02);
  EXPECT_EQ((am.mm - am.mm.transpose()).cwiseAbs().maxCoeff(), 0.0);
  const Eigen::SelfAdjointEigenSolver<MatX> eig(am.mm);
  EXPECT_GT(eig.eigenvalues().minCoeff(), 0.0);
  const double scale = am.mm.cwiseAbs().maxCoeff();
  // Rigid motion: translate and rotate the whole configuration (X, Y, all theta + phi).
  VecX q2 = q;
  const double phi = 0.7;
  q2[0] = 3.0;
  q2[1] = -2.0;
  for (int k = 0; k < n; ++k) q2[2 + k] += phi;
  const ElementAddedMass am2 = chain_mm(n, 4, q2);
  EXPECT_LT((am2.mm - am.mm).cwiseAbs().maxCoeff() / scale, 1e-12);
  // Mirror: psi -> -psi.
  VecX qm = q;
  for (int k = 0; k < n; ++k) qm[2 + k] = -q[2 + k];
  const ElementAddedMass amm = chain_mm(n, 4, qm);
  EXPECT_LT((amm.mm - am.mm).cwiseAbs().maxCoeff() / scale, 1e-12);
  // dMM/dpsi vanishes at the straight shape.
  const ElementAddedMass am0 = chain_mm(n, 4, straight(n), true);
  for (const MatX& d : am0.dmm) EXPECT_LT(d.cwiseAbs().maxCoeff() / am0.mm.cwiseAbs().maxCoeff(), 1e-8);
}

TEST(ChainOutline, T6_ShapeDerivativeMatchesCentralDifferences) {
  std::mt19937 rng(11);
  for (int n : {3, 9}) {
    const int panels = n == 3 ? 12 : 4;
    const VecX q = bent(n, rng, 0.3);
    const ElementAddedMass am = chain_mm(n, panels, q, true);
    const double h = 1e-6;
    double worst = 0;
    for (int j = 0; j + 1 < n; ++j) {
      VecX qp = q, qm = q;
      for (int k = j + 1; k < n; ++k) {
        qp[2 + k] += h;
        qm[2 + k] -= h;
      }
      const MatX fd = (chain_mm(n, panels, qp).mm - chain_mm(n, panels, qm).mm) / (2 * h);
      worst = std::max(worst, (fd - am.dmm[j]).cwiseAbs().maxCoeff() / fd.cwiseAbs().maxCoeff());
    }
    std::printf("N = %d: max rel. error of dMM/dpsi vs central differences %.3e (tol 1e-6)\n", n, worst);
    EXPECT_LT(worst, 1e-6);
  }
}

// The two evaluations of dMM_j eta (docs/swim.md "Speed"): block matrix-vector products with the stored
// influence derivatives, and the dense dMM_j formed by matrix-matrix products (densify). Reference: each
// other, an independent order of the same sums; tolerance 1e-12 relative (rounding only).
TEST(ChainOutline, T6_ShapeDerivativeOperatorMatchesDenseForm) {
  std::mt19937 rng(17);
  for (int n : {3, 9, 27}) {
    const int panels = n == 3 ? 12 : 4;
    const VecX q = bent(n, rng, 0.3);
    ElementAddedMass am = chain_mm(n, panels, q, true);
    std::uniform_real_distribution<double> u(-1, 1);
    VecX eta(2 * n);
    for (int i = 0; i < 2 * n; ++i) eta[i] = u(rng);
    const MatX op = am.derivative.apply(eta);
    am.derivative.densify();
    ASSERT_TRUE(am.derivative.dense());
    const MatX dense = am.derivative.apply(eta);
    const double err = (op - dense).cwiseAbs().maxCoeff() / dense.cwiseAbs().maxCoeff();
    std::printf("N = %d: dMM eta, operator vs dense form, max rel. difference %.3e (tol 1e-12)\n", n, err);
    EXPECT_LT(err, 1e-12);
  }
}

TEST(ChainOutline, T7_FluxBalancing) {
  std::mt19937 rng(3);
  const int n = 9;
  const Chain ch(n, 1.0 / n);
  const HalfWidth hw = ellipse_taper(0.1, 1.0);
  for (const VecX& q : {straight(n), bent(n, rng, 0.3)}) {
    const PanelBody body = build_outline(ch, q, hw, 2);
    const MatX raw = element_boundary_data(body, false), bal = element_boundary_data(body, true);
    // Panel lengths.
    VecX len(body.panels.size());
    for (std::size_t i = 0; i < body.panels.size(); ++i)
      len[i] = (body.nodes[body.panels[i].b] - body.nodes[body.panels[i].a]).norm();
    const VecX flux = bal.transpose() * len;
    EXPECT_LT(flux.cwiseAbs().maxCoeff(), 1e-14);
    if (q.tail(n).isZero()) {
      EXPECT_LT((raw - bal).cwiseAbs().maxCoeff(), 1e-14);
    }
  }
}

}  // namespace
}  // namespace fsdyn::swim
