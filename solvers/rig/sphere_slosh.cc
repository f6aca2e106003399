#include "solvers/rig/sphere_slosh.h"

#include <cmath>
#include <numbers>
#include <vector>

#include <Eigen/Dense>

#include "solvers/common/gauss_legendre.h"

namespace fsdyn::rig {

namespace {

// Gauss-Legendre nodes and weights mapped to [0, 1]: x = (1 - z) / 2, w = w_z / 2 (solvers/common/gauss_legendre.h;
// Newton to 1e-15, the tolerance this model was measured with).
void gauss_legendre(int n, std::vector<double>* x, std::vector<double>* w) {
  const GaussLegendreRule rule = fsdyn::gauss_legendre(n, 1e-15);
  x->resize(n);
  w->resize(n);
  for (int i = 0; i < n; ++i) {
    (*x)[i] = 0.5 * (1 - rule.nodes[i]);
    (*w)[i] = rule.weights[i] / 2;
  }
}

// Legendre P_a(z) and P_a'(z) for a = 0..n-1.
void legendre(int n, double z, double* p, double* dp) {
  p[0] = 1;
  dp[0] = 0;
  if (n > 1) {
    p[1] = z;
    dp[1] = 1;
  }
  for (int k = 2; k < n; ++k) {
    p[k] = ((2 * k - 1) * z * p[k - 1] - (k - 1) * p[k - 2]) / k;
    dp[k] = dp[k - 2] + (2 * k - 1) * p[k - 1];
  }
}

// Free-surface height h (sphere radius 1) of a fill fraction: cap volume pi H^2 (3 - H) / 3 with H = 1 + h.
double surface_height(double f) {
  double lo = -1, hi = 1;
  for (int i = 0; i < 200; ++i) {
    const double h = 0.5 * (lo + hi), H = 1 + h;
    (H * H * (3 - H) / 4 < f ? lo : hi) = h;
  }
  return 0.5 * (lo + hi);
}

}  // namespace

SphereSloshMode sphere_slosh_mode(double fill_fraction) {
  const double h = surface_height(fill_fraction);
  constexpr int kDeg = 14;  // a + 2b <= kDeg
  struct Fn { int a, b; };
  std::vector<Fn> basis;
  for (int b = 0; 2 * b <= kDeg; ++b)
    for (int a = 0; a + 2 * b <= kDeg; ++a) basis.push_back({a, b});
  const int nb = static_cast<int>(basis.size());
  Eigen::MatrixXd k = Eigen::MatrixXd::Zero(nb, nb), m = Eigen::MatrixXd::Zero(nb, nb);
  Eigen::VectorXd xm = Eigen::VectorXd::Zero(nb);

  std::vector<double> gx, gw;
  gauss_legendre(48, &gx, &gw);
  std::vector<double> p(kDeg + 1), dp(kDeg + 1);
  Eigen::VectorXd fr(nb), fz(nb), fo(nb);
  // Volume: 1 + z = (1 + h) s^2, rho = rho_max(z) t; d z = 2 (1 + h) s ds, d rho = rho_max dt.
  for (std::size_t i = 0; i < gx.size(); ++i) {
    const double s = gx[i], z = -1 + (1 + h) * s * s, dz = 2 * (1 + h) * s * gw[i];
    const double rmax = std::sqrt(std::max(0.0, 1 - z * z));
    legendre(kDeg + 1, z, p.data(), dp.data());
    for (std::size_t j = 0; j < gx.size(); ++j) {
      const double rho = rmax * gx[j], wv = dz * rmax * gw[j] * rho;  // includes the rho of rho d rho dz
      for (int q = 0; q < nb; ++q) {
        const double r2b = std::pow(rho, 2 * basis[q].b);
        fr[q] = (2 * basis[q].b + 1) * r2b * p[basis[q].a];  // df/drho
        fz[q] = r2b * rho * dp[basis[q].a];                  // df/dz
        fo[q] = r2b * p[basis[q].a];                          // f / rho
      }
      k.noalias() += wv * (fr * fr.transpose() + fz * fz.transpose() + fo * fo.transpose());
    }
  }
  // Free surface z = h, rho in [0, rho_s].
  const double rs = std::sqrt(std::max(0.0, 1 - h * h));
  legendre(kDeg + 1, h, p.data(), dp.data());
  for (std::size_t j = 0; j < gx.size(); ++j) {
    const double rho = rs * gx[j], wv = rs * gw[j] * rho;
    Eigen::VectorXd f(nb);
    for (int q = 0; q < nb; ++q) f[q] = std::pow(rho, 2 * basis[q].b + 1) * p[basis[q].a];
    m.noalias() += wv * f * f.transpose();
    xm += wv * rho * f;  // int x phi dS / pi  (x = rho cos theta)
  }
  // The common factor pi of both forms cancels in lambda; keep it for the mass formula below.
  // Whiten K (drop near-dependent directions of the monomial-in-rho basis), then M' v = mu v, lambda = 1/mu.
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> ke(k);
  const double dmax = ke.eigenvalues().maxCoeff();
  std::vector<int> keep;
  for (int i = 0; i < nb; ++i)
    if (ke.eigenvalues()[i] > 1e-13 * dmax) keep.push_back(i);
  Eigen::MatrixXd t(nb, keep.size());
  for (std::size_t c = 0; c < keep.size(); ++c)
    t.col(c) = ke.eigenvectors().col(keep[c]) / std::sqrt(ke.eigenvalues()[keep[c]]);
  const Eigen::MatrixXd mw = t.transpose() * m * t;
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> me(mw);
  const int top = static_cast<int>(keep.size()) - 1;
  const double mu = me.eigenvalues()[top];
  const Eigen::VectorXd a = t * me.eigenvectors().col(top);
  SphereSloshMode out;
  out.surface_height = h;
  out.frequency_parameter = 1.0 / mu;
  // m_1 / m_liquid = lambda (int_S x phi)^2 / int_S phi^2 / V, with the pi factors: (pi xm.a)^2 / (pi a'Ma).
  const double num = std::pow(std::numbers::pi * xm.dot(a), 2), den = std::numbers::pi * a.dot(m * a);
  const double volume = fill_fraction * 4.0 / 3.0 * std::numbers::pi;
  out.mass_fraction = out.frequency_parameter * num / den / volume;
  return out;
}

}  // namespace fsdyn::rig
