// gauss_legendre (solvers/common/gauss_legendre.h): n points integrate x^k exactly for k <= 2n - 1 (analytic
// moments 2 / (k + 1) for even k, 0 for odd; tolerance 1e-14), and the 2-point rule is +-1/sqrt(3), weights 1.
#include <gtest/gtest.h>

#include <cmath>

#include "solvers/common/gauss_legendre.h"

namespace fsdyn {
namespace {

TEST(GaussLegendre, IntegratesPolynomialsOfDegree2nMinus1Exactly) {
  for (int n : {1, 2, 5, 16, 48}) {
    const GaussLegendreRule r = gauss_legendre(n);
    ASSERT_EQ(r.nodes.size(), std::size_t(n));
    for (int k = 0; k <= 2 * n - 1; ++k) {
      double sum = 0;
      for (int i = 0; i < n; ++i) sum += r.weights[i] * std::pow(r.nodes[i], k);
      EXPECT_NEAR(sum, k % 2 ? 0.0 : 2.0 / (k + 1), 1e-14) << "n " << n << " k " << k;
    }
  }
}

TEST(GaussLegendre, TwoPointRule) {
  const GaussLegendreRule r = gauss_legendre(2);
  EXPECT_NEAR(r.nodes[0], 1 / std::sqrt(3.0), 1e-15);
  EXPECT_NEAR(r.nodes[1], -1 / std::sqrt(3.0), 1e-15);
  EXPECT_NEAR(r.weights[0], 1, 1e-15);
  EXPECT_NEAR(r.weights[1], 1, 1e-15);
}

}  // namespace
}  // namespace fsdyn
