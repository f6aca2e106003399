#include "solvers/rig/stability.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include "solvers/rig/equilibrium.h"

namespace fsdyn::rig {

namespace {

// b_f at (q, qdot) with qdot_psi = Omega: the free rows of the bias.
Eigen::Matrix<double, 6, 1> free_bias(const RigModel& model, const Vec7& q, const Vec7& qd) {
  Dynamics d;
  model.evaluate(q, qd, &d);
  return d.bias.tail<6>();
}

}  // namespace

Linearization linearize(const RigParams& p) {
  const RigModel model(p);
  const double omega = p.spin.rate;
  Linearization lin;
  lin.q_eq = equilibrium_coordinates(p, omega);
  Vec7 qd0 = Vec7::Zero();
  qd0[kPsi] = omega;

  // Residual: accelerations at the equilibrium (spec test P1).
  Vec7 qdd;
  model.accelerations(lin.q_eq, qd0, 0, false, &qdd, nullptr);
  lin.residual = qdd.tail<6>().cwiseAbs().maxCoeff();

  Dynamics d;
  model.evaluate(lin.q_eq, qd0, &d);
  lin.mass = d.mass.bottomRightCorner<6, 6>();

  // K_ij = d b_i / d q_j: central differences at h and h/2, Richardson-combined (error O(h^4)).
  const double h = 1e-3;
  Mat6 k;
  for (int j = 0; j < 6; ++j) {
    auto diff = [&](double step) {
      Vec7 qp = lin.q_eq, qm = lin.q_eq;
      qp[j + 1] += step;
      qm[j + 1] -= step;
      return Eigen::Matrix<double, 6, 1>((free_bias(model, qp, qd0) - free_bias(model, qm, qd0)) / (2 * step));
    };
    k.col(j) = (4 * diff(h / 2) - diff(h)) / 3;
  }
  lin.stiffness = 0.5 * (k + k.transpose());

  // d b_i / d qdot_j: b is quadratic in the rates, so a central difference is exact up to round-off.
  Mat6 gc;
  for (int j = 0; j < 6; ++j) {
    Vec7 vp = qd0, vm = qd0;
    vp[j + 1] += 1e-2;
    vm[j + 1] -= 1e-2;
    gc.col(j) = (free_bias(model, lin.q_eq, vp) - free_bias(model, lin.q_eq, vm)) / 2e-2;
  }
  lin.gyroscopic = 0.5 * (gc - gc.transpose());
  lin.damping = 0.5 * (gc + gc.transpose());
  for (int j = 0; j < 6; ++j) lin.damping(j, j) += p.damping.c[j + 1];

  const Eigen::LLT<Mat6> llt(lin.mass);
  lin.state.setZero();
  lin.state.topRightCorner<6, 6>().setIdentity();
  lin.state.bottomLeftCorner<6, 6>() = -llt.solve(lin.stiffness);
  lin.state.bottomRightCorner<6, 6>() = -llt.solve(Mat6(lin.gyroscopic + lin.damping));
  return lin;
}

BalanceRules seed_balance_rules(double i_x, double i_y, double i_z, double m_p, double l, double r, double cg,
                                double total_mass) {
  BalanceRules b;
  // Eq. 11 with the "+" reading (spec 5.3 and ambiguity 2).
  b.eq11_threshold = cg * cg / (r / (2 * m_p * l) + 1 / total_mass);
  b.eq11_margin = (i_z - i_y) - b.eq11_threshold;
  // Eq. 15.
  b.eq15_threshold = 2 * m_p * l * (r + l);
  b.eq15_margin = (i_z - i_x) - b.eq15_threshold;
  return b;
}

StabilityAnalysis analyze_stability(const RigParams& p) {
  StabilityAnalysis s;
  s.spin_rate = p.spin.rate;
  s.droop = droop_angle(p.hinge_radius, p.pendulum_length, p.spin.rate, p.gravity);
  s.lin = linearize(p);

  const Eigen::EigenSolver<Mat12> es(s.lin.state, false);
  s.eigenvalues.assign(es.eigenvalues().data(), es.eigenvalues().data() + 12);
  std::sort(s.eigenvalues.begin(), s.eigenvalues.end(), [](auto a, auto b) {
    return a.real() != b.real() ? a.real() > b.real() : a.imag() > b.imag();
  });
  double radius = 0;
  for (auto e : s.eigenvalues) radius = std::max(radius, std::abs(e));
  s.max_real_part = s.eigenvalues.front().real();
  // Zero band for the verdict: the eigenvalues carry errors ~1e-10 relative from K; 1e-8 of the spectral
  // radius keeps neutral pairs (undamped, or zero g's +-i Omega) neutral without hiding slow real growth.
  s.tolerance = 1e-8 * std::max(1.0, radius);
  s.verdict = s.max_real_part > s.tolerance    ? Verdict::kUnstable
              : s.max_real_part < -s.tolerance ? Verdict::kAsymptoticallyStable
                                               : Verdict::kMarginallyStable;

  const Eigen::SelfAdjointEigenSolver<Mat6> hs(s.lin.stiffness, Eigen::EigenvaluesOnly);
  s.hessian_eigenvalues = hs.eigenvalues();
  const double kscale = std::max(1e-300, s.hessian_eigenvalues.cwiseAbs().maxCoeff());
  s.hessian_index = 0;
  bool singular = false;
  for (int i = 0; i < 6; ++i) {
    if (s.hessian_eigenvalues[i] < 0) ++s.hessian_index;
    if (std::abs(s.hessian_eigenvalues[i]) < 1e-9 * kscale) singular = true;
  }
  s.hessian_class = singular                   ? HessianClass::kSingular
                    : s.hessian_index == 0     ? HessianClass::kPositiveDefinite
                    : s.hessian_index % 2 == 1 ? HessianClass::kOddIndex
                                               : HessianClass::kEvenIndex;

  s.composite_inertia = steady_composite_inertia(p, p.spin.rate, p.gravity);
  s.total_mass = p.upper_mass + 2 * p.pendulum_mass;
  s.seed_rules = seed_balance_rules(s.composite_inertia.x(), s.composite_inertia.y(), s.composite_inertia.z(),
                                    p.pendulum_mass, p.pendulum_length, p.hinge_radius, p.hinge_height,
                                    s.total_mass);
  s.composite_inertia_zero_g = steady_composite_inertia(p, p.spin.rate, 0.0);
  const double mp = p.pendulum_mass, l = p.pendulum_length, r = p.hinge_radius, cg = p.hinge_height;
  s.mode1_threshold = 2 * mp * l * cg * cg / r;
  s.mode1_margin = (s.composite_inertia_zero_g.z() - s.composite_inertia_zero_g.y()) - s.mode1_threshold;
  s.mode4_threshold = 2 * mp * l * (r + l);
  s.mode4_margin = (s.composite_inertia_zero_g.z() - s.composite_inertia_zero_g.x()) - s.mode4_threshold;
  return s;
}

std::string to_string(HessianClass c) {
  switch (c) {
    case HessianClass::kPositiveDefinite: return "positive_definite";
    case HessianClass::kOddIndex: return "odd_index";
    case HessianClass::kEvenIndex: return "even_index";
    case HessianClass::kSingular: return "singular";
  }
  return "unknown";
}

std::string to_string(Verdict v) {
  switch (v) {
    case Verdict::kAsymptoticallyStable: return "asymptotically_stable";
    case Verdict::kMarginallyStable: return "marginally_stable";
    case Verdict::kUnstable: return "unstable";
  }
  return "unknown";
}

}  // namespace fsdyn::rig
