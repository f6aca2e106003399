// plane_volume / line_area against brute-force sampling of the unit cube and square, plus the exact
// symmetry f(n, a) + f(-n, -a) = 1. Reference: midpoint sampling on a 200^3 (cube) / 2000^2 (square)
// lattice, whose error is bounded by the boundary cells: < 3 / 200 of the volume, observed ~1e-4.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "solvers/slosh/geometry/plane_cut.h"

namespace fsdyn::slosh {
namespace {

double sampled_volume(double nx, double ny, double nz, double alpha, int n) {
  long inside = 0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) {
        const double x = (i + 0.5) / n - 0.5, y = (j + 0.5) / n - 0.5, z = (k + 0.5) / n - 0.5;
        inside += nx * x + ny * y + nz * z <= alpha;
      }
  return double(inside) / (double(n) * n * n);
}

TEST(PlaneCut, VolumeMatchesSamplingForRandomPlanes) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int trial = 0; trial < 40; ++trial) {
    const double nx = u(rng), ny = u(rng), nz = u(rng);
    const double alpha = 0.5 * u(rng) * (std::abs(nx) + std::abs(ny) + std::abs(nz));
    EXPECT_NEAR(plane_volume(nx, ny, nz, alpha), sampled_volume(nx, ny, nz, alpha, 120), 2e-3)
        << nx << " " << ny << " " << nz << " " << alpha;
  }
}

TEST(PlaneCut, DegenerateNormalsReduceToLowerDimension) {
  // Plane parallel to two axes: the fraction is linear in alpha.
  EXPECT_NEAR(plane_volume(0, 0, 1, 0.2), 0.7, 1e-14);
  EXPECT_NEAR(plane_volume(0, 2, 0, -0.5), 0.25, 1e-14);
  // Parallel to one axis: the line cut of the square; diagonal through the centre halves it.
  EXPECT_NEAR(plane_volume(1, 1, 0, 0), 0.5, 1e-14);
  EXPECT_NEAR(plane_volume(1e-14, 1, 1, 0), 0.5, 1e-12);
  // Corner tetrahedron: n = (1,1,1), alpha = -1.5 + 0.3 cuts off 0.3^3 / 6.
  EXPECT_NEAR(plane_volume(1, 1, 1, -1.2), 0.3 * 0.3 * 0.3 / 6, 1e-14);
  EXPECT_EQ(plane_volume(0, 0, 0, 0.1), 1.0);
  EXPECT_EQ(plane_volume(0, 0, 0, -0.1), 0.0);
}

TEST(PlaneCut, ComplementSymmetryAndMonotonicity) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int trial = 0; trial < 200; ++trial) {
    const double nx = u(rng), ny = u(rng), nz = u(rng), a = u(rng);
    EXPECT_NEAR(plane_volume(nx, ny, nz, a) + plane_volume(-nx, -ny, -nz, -a), 1.0, 1e-12);
    EXPECT_LE(plane_volume(nx, ny, nz, a), plane_volume(nx, ny, nz, a + 0.01) + 1e-15);
    EXPECT_NEAR(line_area(nx, ny, a) + line_area(-nx, -ny, -a), 1.0, 1e-12);
  }
}

TEST(PlaneCut, LineAreaMatchesSampling) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int trial = 0; trial < 40; ++trial) {
    const double nx = u(rng), ny = u(rng), alpha = 0.5 * u(rng) * (std::abs(nx) + std::abs(ny));
    long inside = 0;
    const int n = 2000;
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) inside += nx * ((i + 0.5) / n - 0.5) + ny * ((j + 0.5) / n - 0.5) <= alpha;
    EXPECT_NEAR(line_area(nx, ny, alpha), double(inside) / (double(n) * n), 1e-3);
  }
}

}  // namespace
}  // namespace fsdyn::slosh
