#include "solvers/swim/chain.h"

#include <algorithm>

namespace fsdyn::swim {

std::vector<Vec2> Chain::centres(const VecX& q) const {
  std::vector<Vec2> r(n_);
  r[0] = Vec2(q[0], q[1]);
  for (int k = 1; k < n_; ++k)
    r[k] = r[k - 1] + 0.5 * dl_ * (d3_of(q[theta_index(k - 1)]) + d3_of(q[theta_index(k)]));
  return r;
}

Eigen::Matrix<double, 2, Eigen::Dynamic> Chain::centre_jacobian(const VecX& q, int k) const {
  Eigen::Matrix<double, 2, Eigen::Dynamic> jr = Eigen::Matrix<double, 2, Eigen::Dynamic>::Zero(2, n_ + 2);
  jr(0, 0) = 1;
  jr(1, 1) = 1;
  if (k == 0) return jr;
  // c_kj = 1/2 for the first and the own element, 1 in between (spec 4.6).
  for (int j = 0; j <= k; ++j) {
    const double c = (j == 0 || j == k) ? 0.5 : 1.0;
    jr.col(theta_index(j)) = c * dl_ * d1_of(q[theta_index(j)]);
  }
  return jr;
}

VecX Chain::joint_angles(const VecX& q) const {
  VecX psi(std::max(n_ - 1, 0));
  for (int j = 0; j + 1 < n_; ++j) psi[j] = q[theta_index(j + 1)] - q[theta_index(j)];
  return psi;
}

double Chain::constraint_residual(const std::vector<Vec2>& r, const VecX& q) const {
  double worst = 0;
  for (int k = 1; k < n_; ++k) {
    const Vec2 g = r[k] - r[k - 1] - 0.5 * dl_ * (d3_of(q[theta_index(k - 1)]) + d3_of(q[theta_index(k)]));
    worst = std::max(worst, g.cwiseAbs().maxCoeff());
  }
  return worst;
}

}  // namespace fsdyn::swim
