#include "solvers/slosh/tank/sphere_sloshing_modes.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <numbers>

#include <Eigen/Dense>

#include "solvers/common/gauss_legendre.h"

namespace fsdyn::slosh {
namespace {

// Associated Legendre P_n^m(mu) for n = m .. m + count - 1 (Condon-Shortley phase omitted: signs cancel in
// the Ritz matrices) and (1 - mu^2) dP_n^m/dmu = n mu P_n^m - (n + m) P_{n-1}^m.
void legendre_column(int m, int count, double mu, std::vector<double>& p, std::vector<double>& dp_s2) {
  p.assign(count, 0);
  dp_s2.assign(count, 0);
  const double s = std::sqrt(std::max(0.0, 1 - mu * mu));
  double pmm = 1;
  for (int k = 1; k <= m; ++k) pmm *= (2 * k - 1) * s;
  double prev = 0, cur = pmm;  // P_{m-1}^m = 0, P_m^m
  for (int idx = 0; idx < count; ++idx) {
    const int n = m + idx;
    p[idx] = cur;
    dp_s2[idx] = n * mu * cur - (n + m) * prev;
    const double next = ((2 * n + 1) * mu * cur - (n + m) * prev) / (n - m + 1);
    prev = cur;
    cur = next;
  }
}

}  // namespace

std::vector<double> half_sphere_sloshing_eigenvalues(int m, int count, int basis_size) {
  assert(m >= 1 && count >= 1 && basis_size >= 2 * count);
  const int nb = basis_size;
  std::vector<double> gx, gw;
  const GaussLegendreRule rule = gauss_legendre(2 * (m + nb) + 16);  // solvers/common/gauss_legendre.h
  gx = rule.nodes;
  gw = rule.weights;
  Eigen::MatrixXd k = Eigen::MatrixXd::Zero(nb, nb), mass = Eigen::MatrixXd::Zero(nb, nb);
  std::vector<double> p, dps2, p0, d0;
  for (std::size_t q = 0; q < gx.size(); ++q) {
    const double mu = 0.5 * (gx[q] - 1), w = 0.5 * gw[q];  // map to [-1, 0]
    const double s2 = 1 - mu * mu;
    legendre_column(m, nb, mu, p, dps2);
    for (int i = 0; i < nb; ++i)
      for (int j = 0; j < nb; ++j) {
        const int ni = m + i, nj = m + j;
        // [n_i n_j P_i P_j + (1 - mu^2) P_i' P_j' + m^2 P_i P_j / (1 - mu^2)] / (n_i + n_j + 1)
        const double integrand = ni * nj * p[i] * p[j] + dps2[i] * dps2[j] / s2 + m * m * p[i] * p[j] / s2;
        k(i, j) += w * integrand / (ni + nj + 1);
      }
  }
  legendre_column(m, nb, 0.0, p0, d0);
  for (int i = 0; i < nb; ++i)
    for (int j = 0; j < nb; ++j) mass(i, j) = p0[i] * p0[j] / (2 * m + i + j + 2);
  // The common factor pi of both forms cancels. Scale the basis to unit K diagonal for conditioning.
  Eigen::VectorXd scale = k.diagonal().cwiseSqrt().cwiseInverse();
  k = scale.asDiagonal() * k * scale.asDiagonal();
  mass = scale.asDiagonal() * mass * scale.asDiagonal();
  // The basis r^n P_n^m becomes nearly dependent as n grows: restrict to the well-conditioned part of K
  // (eigenvalues above 1e-12 of the largest), then K = V D V^T reduces K a = lambda M a to the standard
  // symmetric problem D^-1/2 V^T M V D^-1/2 b = (1 / lambda) b.
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> kes(k);
  const Eigen::VectorXd d = kes.eigenvalues();
  const double cutoff = 1e-12 * d.maxCoeff();
  std::vector<int> keep;
  for (int i = 0; i < nb; ++i)
    if (d(i) > cutoff) keep.push_back(i);
  Eigen::MatrixXd t(nb, keep.size());
  for (std::size_t c = 0; c < keep.size(); ++c) t.col(c) = kes.eigenvectors().col(keep[c]) / std::sqrt(d(keep[c]));
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(t.transpose() * mass * t);
  const Eigen::VectorXd inv = solver.eigenvalues();  // ascending 1 / lambda
  std::vector<double> out;
  for (int i = int(inv.size()) - 1; i >= 0 && int(out.size()) < count; --i)
    if (inv(i) > 0) out.push_back(1.0 / inv(i));
  return out;
}

}  // namespace fsdyn::slosh
