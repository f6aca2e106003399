// Gauss-Legendre quadrature on [-1, 1]: the n nodes (roots of the Legendre polynomial P_n) and weights
// w_i = 2 / ((1 - x_i^2) P_n'(x_i)^2), by Newton's method on the three-term recurrence from Tricomi's initial
// guess cos(pi (i + 3/4) / (n + 1/2)) (Abramowitz and Stegun 25.4.29). Exact for polynomials of degree
// 2n - 1. Used by the rig's sphere-slosh pendulum (solvers/rig/sphere_slosh.cc) and the sloshing modes of a
// sphere (solvers/slosh/tank/sphere_sloshing_modes.cc). Thread safety: a pure function.
#pragma once

#include <vector>

namespace fsdyn {

struct GaussLegendreRule {
  std::vector<double> nodes;    // descending in (-1, 1)
  std::vector<double> weights;  // positive, summing to 2
};

// n >= 1 points; Newton stops once a correction is below newton_tolerance (at most 100 iterations).
GaussLegendreRule gauss_legendre(int n, double newton_tolerance = 1e-16);

}  // namespace fsdyn
