#include "solvers/flex/modal.h"

#include <algorithm>
#include <numbers>

namespace fsdyn::flex {

ModalResult modal_analysis(const AssembledModel& am, double omega, std::array<bool, 3> driven, const Inputs& in) {
  const int n = am.n, nt = 3 + n;
  ModalResult r;
  for (int i = 0; i < 3; ++i)
    if (!driven[i]) r.free.push_back(i);
  for (int i = 0; i < n; ++i) r.free.push_back(3 + i);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(nt), qd = q;
  qd(2) = omega;
  // Static equilibrium: h_e is affine in eta at fixed rigid state; solve with its exact Jacobian by differences.
  Evaluation ev;
  auto he = [&](const Eigen::VectorXd& eta) {
    Eigen::VectorXd x = q;
    x.tail(n) = eta;
    evaluate(am, x, qd, in, ev);
    return Eigen::VectorXd(ev.h.tail(n));
  };
  const Eigen::VectorXd h0 = he(Eigen::VectorXd::Zero(n));
  Eigen::MatrixXd j(n, n);
  for (int c = 0; c < n; ++c) {
    Eigen::VectorXd e = Eigen::VectorXd::Zero(n);
    e(c) = 1e-6;
    j.col(c) = (he(e) - he(-e)) / 2e-6;
  }
  q.tail(n) = -j.partialPivLu().solve(h0);
  r.equilibrium = q;
  // Linearise F(q, qd, qdd) = M qdd + h on the free coordinates (qdd = 0 at the steady state).
  const int nf = static_cast<int>(r.free.size());
  r.m.resize(nf, nf);
  r.c.resize(nf, nf);
  r.k.resize(nf, nf);
  evaluate(am, q, qd, in, ev);
  for (int a = 0; a < nf; ++a)
    for (int b = 0; b < nf; ++b) r.m(a, b) = ev.m(r.free[a], r.free[b]);
  auto residual = [&](const Eigen::VectorXd& x, const Eigen::VectorXd& v) {
    evaluate(am, x, v, in, ev);
    Eigen::VectorXd out(nf);
    for (int a = 0; a < nf; ++a) out(a) = ev.h(r.free[a]);
    return out;
  };
  for (int b = 0; b < nf; ++b) {
    const int i = r.free[b];
    // h is at most quadratic in (eta, eta') at fixed rigid state, so central differences are exact there and a
    // large step avoids round-off; the rigid angles enter through sin/cos and get a small step.
    const double hq = i < 3 ? 1e-6 : 1e-4, hv = i < 3 ? 1e-5 : 1e-3;
    Eigen::VectorXd xp = q, xm = q, vp = qd, vm = qd;
    xp(i) += hq;
    xm(i) -= hq;
    r.k.col(b) = (residual(xp, qd) - residual(xm, qd)) / (2 * hq);
    vp(i) += hv;
    vm(i) -= hv;
    r.c.col(b) = (residual(q, vp) - residual(q, vm)) / (2 * hv);
  }
  // Without gyroscopic coupling and with symmetric stiffness the modes are those of the symmetric pencil
  // (K, M), solved accurately; otherwise the first-order form z' = A z, z = (x, x').
  const double kn = r.k.norm() + 1e-300;
  if (r.c.norm() <= 1e-12 * kn * 1e-3 && (r.k - r.k.transpose()).norm() <= 1e-9 * kn) {
    const Eigen::MatrixXd ks = 0.5 * (r.k + r.k.transpose()), ms = 0.5 * (r.m + r.m.transpose());
    Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(ks, ms);
    for (int i = 0; i < nf; ++i) {
      const double lam = es.eigenvalues()(i);
      Mode md;
      md.frequency_hz = lam > 0 ? std::sqrt(lam) / (2 * std::numbers::pi) : 0.0;
      md.growth_rate = lam < 0 ? std::sqrt(-lam) : 0.0;
      md.shape = es.eigenvectors().col(i).cwiseAbs();
      if (md.shape.maxCoeff() > 0) md.shape /= md.shape.maxCoeff();
      r.modes.push_back(md);
    }
    return r;
  }
  // First-order form z' = A z, z = (x, x').
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(2 * nf, 2 * nf);
  const Eigen::PartialPivLU<Eigen::MatrixXd> lu(r.m);
  a.topRightCorner(nf, nf).setIdentity();
  a.bottomLeftCorner(nf, nf) = -lu.solve(r.k);
  a.bottomRightCorner(nf, nf) = -lu.solve(r.c);
  Eigen::EigenSolver<Eigen::MatrixXd> es(a);
  struct Raw {
    std::complex<double> s;
    Eigen::VectorXcd v;
  };
  std::vector<Raw> raw;
  for (int i = 0; i < 2 * nf; ++i) {
    const auto s = es.eigenvalues()(i);
    if (s.imag() < -1e-9 * std::abs(s)) continue;  // keep one of each conjugate pair
    if (std::abs(s.imag()) <= 1e-9 * std::abs(s) && s.real() < 0) continue;  // the decaying twin of a divergence
    raw.push_back({s, es.eigenvectors().col(i).head(nf)});
  }
  std::sort(raw.begin(), raw.end(), [](const Raw& x, const Raw& y) { return std::abs(x.s.imag()) < std::abs(y.s.imag()); });
  for (const auto& x : raw) {
    Mode md;
    md.frequency_hz = std::abs(x.s.imag()) / (2 * std::numbers::pi);
    md.growth_rate = x.s.real();
    md.shape = x.v.cwiseAbs();
    if (md.shape.maxCoeff() > 0) md.shape /= md.shape.maxCoeff();
    r.modes.push_back(md);
  }
  return r;
}

}  // namespace fsdyn::flex
