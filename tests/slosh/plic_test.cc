// PLIC geometry (solvers/slosh/plic.h) against an independent formulation: midpoint-rule counting of the
// half-space m . x <= alpha on a fine lattice of the unit cell (error ~1/N of the lattice).
#include <gtest/gtest.h>

#include <random>

#include "solvers/slosh/plic.h"

namespace fsdyn::slosh {
namespace {

double lattice_volume(const Vec3& m, double alpha, int dim, int n) {
  long inside = 0, total = 0;
  for (int k = 0; k < (dim == 3 ? n : 1); ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const double x = (i + 0.5) / n, y = (j + 0.5) / n, z = dim == 3 ? (k + 0.5) / n : 0.0;
        inside += m[0] * x + m[1] * y + (dim == 3 ? m[2] * z : 0.0) <= alpha;
        ++total;
      }
  return double(inside) / double(total);
}

TEST(Plic, VolumeMatchesLatticeCount2D) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int t = 0; t < 50; ++t) {
    const Vec3 m{u(rng), u(rng), 0};
    const double alpha = 0.5 * (m[0] + m[1]) + 0.8 * u(rng) * 0.5;
    EXPECT_NEAR(plic_volume(m, alpha, 2), lattice_volume(m, alpha, 2, 2000), 2e-3);
  }
}

TEST(Plic, VolumeMatchesLatticeCount3D) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int t = 0; t < 30; ++t) {
    const Vec3 m{u(rng), u(rng), u(rng)};
    const double alpha = 0.5 * (m[0] + m[1] + m[2]) + 0.4 * u(rng);
    EXPECT_NEAR(plic_volume(m, alpha, 3), lattice_volume(m, alpha, 3, 160), 1.5e-2);
  }
}

TEST(Plic, AlphaInvertsVolume) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1, 1), c01(0, 1);
  for (int dim = 2; dim <= 3; ++dim)
    for (int t = 0; t < 200; ++t) {
      Vec3 m{u(rng), u(rng), dim == 3 ? u(rng) : 0.0};
      if (t % 10 == 0) m = {0, 1, 0};  // grid-aligned: degenerate branches
      const double c = c01(rng);
      EXPECT_NEAR(plic_volume(m, plic_alpha(m, c, dim), dim), c, 1e-12);
    }
}

TEST(Plic, SubVolumeOfHalfCellAlignedInterface) {
  // Interface y = 0.3 (liquid below): any x-strip holds fraction 0.3; a y-strip [0, 0.5] holds 0.6.
  const Vec3 m{0, 1, 0};
  EXPECT_NEAR(plic_sub_volume(m, 0.3, 2, 0, 0.8, 1.0), 0.3, 1e-14);
  EXPECT_NEAR(plic_sub_volume(m, 0.3, 2, 1, 0.0, 0.5), 0.6, 1e-14);
  EXPECT_NEAR(plic_sub_volume(m, 0.3, 2, 1, 0.5, 1.0), 0.0, 1e-14);
}

}  // namespace
}  // namespace fsdyn::slosh
