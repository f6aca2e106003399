#include "solvers/common/gauss_legendre.h"

#include <cmath>
#include <numbers>

namespace fsdyn {

GaussLegendreRule gauss_legendre(int n, double newton_tolerance) {
  GaussLegendreRule rule;
  rule.nodes.resize(n);
  rule.weights.resize(n);
  for (int i = 0; i < n; ++i) {
    double z = std::cos(std::numbers::pi * (i + 0.75) / (n + 0.5)), dp = 1;
    for (int it = 0; it < 100; ++it) {
      double p0 = 1, p1 = z;
      for (int k = 2; k <= n; ++k) {
        const double p2 = ((2 * k - 1) * z * p1 - (k - 1) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      dp = n * (z * p1 - p0) / (z * z - 1);
      const double dz = p1 / dp;
      z -= dz;
      if (std::abs(dz) < newton_tolerance) break;
    }
    rule.nodes[i] = z;
    rule.weights[i] = 2 / ((1 - z * z) * dp * dp);
  }
  return rule;
}

}  // namespace fsdyn
