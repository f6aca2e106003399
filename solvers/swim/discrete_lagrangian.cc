#include "solvers/swim/discrete_lagrangian.h"

namespace fsdyn::swim {

FrozenMetric freeze_kinematics(const BeamModel& model, const VecX& a) {
  const Chain& ch = model.chain;
  const int n = ch.n_elements();
  FrozenMetric f;
  f.a = a;
  f.r = ch.centres(a);
  f.d1.resize(n);
  f.d3.resize(n);
  f.jr.resize(n);
  for (int k = 0; k < n; ++k) {
    f.d1[k] = d1_of(a[Chain::theta_index(k)]);
    f.d3[k] = d3_of(a[Chain::theta_index(k)]);
    f.jr[k] = ch.centre_jacobian(a, k);
  }
  f.mm = MatX::Zero(2 * n, 2 * n);
  return f;
}

double DiscreteLagrangian::kappa(double d) const {
  return model_.variant == LagrangianVariant::kPaper ? 2 - 2 * std::cos(d) : d * d;
}
double DiscreteLagrangian::kappa_prime(double d) const {
  return model_.variant == LagrangianVariant::kPaper ? 2 * std::sin(d) : 2 * d;
}
double DiscreteLagrangian::kappa_second(double d) const {
  return model_.variant == LagrangianVariant::kPaper ? 2 * std::cos(d) : 2.0;
}
double DiscreteLagrangian::e(double d) const {
  return model_.variant == LagrangianVariant::kPaper ? std::sin(d) : d;
}
double DiscreteLagrangian::e_prime(double d) const {
  return model_.variant == LagrangianVariant::kPaper ? std::cos(d) : 1.0;
}
double DiscreteLagrangian::e_second(double d) const {
  return model_.variant == LagrangianVariant::kPaper ? -std::sin(d) : 0.0;
}

DiscreteLagrangian::Increments DiscreteLagrangian::increments(const FrozenMetric& fa, const VecX& b,
                                                              std::vector<Vec2>* rb) const {
  const int n = model_.chain.n_elements();
  Increments inc;
  const auto r = model_.chain.centres(b);
  inc.dr.resize(n);
  inc.dth.resize(n);
  inc.eta.resize(2 * n);
  for (int k = 0; k < n; ++k) {
    inc.dr[k] = r[k] - fa.r[k];
    inc.dth[k] = b[Chain::theta_index(k)] - fa.a[Chain::theta_index(k)];
    inc.eta[2 * k] = inc.dr[k].dot(fa.d1[k]);
    inc.eta[2 * k + 1] = e(inc.dth[k]);
  }
  if (rb) *rb = r;
  return inc;
}

double DiscreteLagrangian::value(const FrozenMetric& fa, const VecX& b) const {
  const StepEnergy en = energy(fa, b);
  // Kinetic parts of E are T = (1/(2dt^2)) [...], so (1/(2dt)) [...] = dt T.
  return dt_ * (en.beam + en.fluid) - dt_ * en.stored;
}

StepEnergy DiscreteLagrangian::energy(const FrozenMetric& fa, const VecX& b) const {
  const Increments inc = increments(fa, b);
  StepEnergy en;
  const int n = model_.chain.n_elements();
  for (int k = 0; k < n; ++k)
    en.beam += model_.mass[k] * inc.dr[k].squaredNorm() + model_.inertia[k] * kappa(inc.dth[k]);
  en.beam /= 2 * dt_ * dt_;
  en.fluid = inc.eta.dot(fa.mm * inc.eta) / (2 * dt_ * dt_);
  en.stored = model_.stored.value(fa.a, b);
  return en;
}

VecX DiscreteLagrangian::d2(const FrozenMetric& fa, const VecX& b) const {
  const int n = model_.chain.n_elements();
  const Increments inc = increments(fa, b);
  const VecX g = fa.mm * inc.eta;
  VecX out = VecX::Zero(n + 2);
  for (int k = 0; k < n; ++k) {
    const auto jrb = model_.chain.centre_jacobian(b, k);
    out += jrb.transpose() * (model_.mass[k] * inc.dr[k] + g[2 * k] * fa.d1[k]);
    out[Chain::theta_index(k)] += 0.5 * model_.inertia[k] * kappa_prime(inc.dth[k]) +
                                  g[2 * k + 1] * e_prime(inc.dth[k]);
  }
  out /= dt_;
  out -= dt_ * model_.stored.grad_b(fa.a, b);
  return out;
}

VecX DiscreteLagrangian::d1(const FrozenMetric& fa, const VecX& b, MatX* dmm_eta) const {
  const int n = model_.chain.n_elements();
  const Increments inc = increments(fa, b);
  const VecX g = fa.mm * inc.eta;
  VecX out = VecX::Zero(n + 2);
  for (int k = 0; k < n; ++k) {
    const int t = Chain::theta_index(k);
    out -= fa.jr[k].transpose() * (model_.mass[k] * inc.dr[k] + g[2 * k] * fa.d1[k]);
    // d(d1_k)/dtheta_k = -d3_k inside eta_{2k}.
    out[t] -= g[2 * k] * inc.dr[k].dot(fa.d3[k]);
    out[t] -= 0.5 * model_.inertia[k] * kappa_prime(inc.dth[k]) + g[2 * k + 1] * e_prime(inc.dth[k]);
  }
  out /= dt_;
  // Shape dependence of MM(psi(a)): psi_j = theta_{j+1} - theta_j, so d/da = sum_j (.) s_j.
  if (!fa.dmm.empty()) {
    MatX u = fa.dmm.apply(inc.eta);  // column j: dMM_j eta
    for (int j = 0; j < fa.dmm.joints(); ++j) {
      const double q = inc.eta.dot(u.col(j)) / (2 * dt_);
      out[Chain::theta_index(j + 1)] += q;
      out[Chain::theta_index(j)] -= q;
    }
    if (dmm_eta) *dmm_eta = std::move(u);
  }
  out -= dt_ * model_.stored.grad_a(fa.a, b);
  return out;
}

MatX DiscreteLagrangian::d1_jacobian(const FrozenMetric& fa, const VecX& b, const MatX* dmm_eta) const {
  const int n = model_.chain.n_elements();
  const int nq = n + 2;
  const Increments inc = increments(fa, b);
  const VecX g = fa.mm * inc.eta;
  // E = d eta / d b.
  MatX e_mat = MatX::Zero(2 * n, nq);
  std::vector<Eigen::Matrix<double, 2, Eigen::Dynamic>> jrb(n);
  for (int k = 0; k < n; ++k) {
    jrb[k] = model_.chain.centre_jacobian(b, k);
    e_mat.row(2 * k) = fa.d1[k].transpose() * jrb[k];
    e_mat(2 * k + 1, Chain::theta_index(k)) = e_prime(inc.dth[k]);
  }
  const MatX me = fa.mm * e_mat;
  MatX kj = MatX::Zero(nq, nq);
  for (int k = 0; k < n; ++k) {
    const int t = Chain::theta_index(k);
    // -(1/dt) [ m_k Jr_k(a)^T Dr_k + g_{2k} (Jr_k(a)^T d1_k + (Dr_k . d3_k) e_t) ]
    VecX a_r = fa.jr[k].transpose() * fa.d1[k];
    a_r[t] += inc.dr[k].dot(fa.d3[k]);
    kj -= model_.mass[k] * fa.jr[k].transpose() * jrb[k];
    kj -= a_r * me.row(2 * k);
    kj.row(t) -= g[2 * k] * (fa.d3[k].transpose() * jrb[k]);
    // -(1/dt) [ (J_k/2) kappa'(Dth) + g_{2k+1} e'(Dth) ] e_t
    kj(t, t) -= 0.5 * model_.inertia[k] * kappa_second(inc.dth[k]) + g[2 * k + 1] * e_second(inc.dth[k]);
    kj.row(t) -= e_prime(inc.dth[k]) * me.row(2 * k + 1);
  }
  if (!fa.dmm.empty()) {
    const MatX rows = (dmm_eta ? *dmm_eta : fa.dmm.apply(inc.eta)).transpose() * e_mat;  // (dMM_j eta)^T E
    for (int j = 0; j < fa.dmm.joints(); ++j) {
      kj.row(Chain::theta_index(j + 1)) += rows.row(j);
      kj.row(Chain::theta_index(j)) -= rows.row(j);
    }
  }
  kj /= dt_;
  kj -= dt_ * model_.stored.hess_ab(fa.a, b);
  return kj;
}

}  // namespace fsdyn::swim
