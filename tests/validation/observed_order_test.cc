// Unit test of observed_order() (observed_order.h). References: errors made from an exact power law
// C h^p (the fit must return p to rounding, 1e-12), a power law with a known multiplicative perturbation
// (the least-squares slope of the perturbed logs, computed by hand below), and the two-point log ratio.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "tests/validation/observed_order.h"

namespace fsdyn::validation {
namespace {

TEST(ObservedOrder, ExactPowerLawGivesItsExponent) {
  for (double p : {1.0, 2.0, 1.37, 4.0}) {
    std::vector<double> h{1.0 / 16, 1.0 / 32, 1.0 / 64}, e;
    for (double x : h) e.push_back(3.5 * std::pow(x, p));
    EXPECT_NEAR(observed_order(h, e), p, 1e-12) << "p = " << p;
    for (double q : pairwise_orders(h, e)) EXPECT_NEAR(q, p, 1e-12);
  }
}

TEST(ObservedOrder, TwoPointsGiveTheLogRatio) {
  EXPECT_NEAR(observed_order({0.1, 0.05}, {4e-3, 1.1e-3}), std::log(4e-3 / 1.1e-3) / std::log(2.0), 1e-12);
}

TEST(ObservedOrder, LeastSquaresAveragesAPerturbedMiddlePoint) {
  // e = h^2 with the middle error times 2^0.3: logs (x_i, 2 x_i + 0.3 ln2 [i = 1]) at x = ln h, equally
  // spaced by ln 2. The slope of a symmetric 3-point fit does not see the middle point: exactly 2.
  const std::vector<double> h{0.25, 0.125, 0.0625};
  const std::vector<double> e{h[0] * h[0], h[1] * h[1] * std::pow(2.0, 0.3), h[2] * h[2]};
  EXPECT_NEAR(observed_order(h, e), 2.0, 1e-12);
  const auto p = pairwise_orders(h, e);
  EXPECT_NEAR(p[0], 1.7, 1e-12);
  EXPECT_NEAR(p[1], 2.3, 1e-12);
}

TEST(ObservedOrder, BadInputNamesTheArgumentAndTheRule) {
  auto message = [](const std::vector<double>& h, const std::vector<double>& e) {
    try {
      observed_order(h, e);
    } catch (const std::invalid_argument& x) {
      return std::string(x.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message({0.1}, {0.1}).find("at least 2"), std::string::npos);
  EXPECT_NE(message({0.1, 0.05}, {0.1}).find("same length"), std::string::npos);
  EXPECT_NE(message({0.1, -0.05}, {0.1, 0.01}).find("h[1] must be finite and > 0"), std::string::npos);
  EXPECT_NE(message({0.1, 0.05}, {0.0, 0.01}).find("error[0] must be finite and > 0"), std::string::npos);
  EXPECT_NE(message({0.1, 0.1}, {0.2, 0.01}).find("2 different resolutions"), std::string::npos);
}

}  // namespace
}  // namespace fsdyn::validation
