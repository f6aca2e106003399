// Piecewise-linear interface calculation (PLIC) geometry on the unit cell [0,1]^dim: the liquid in a cell
// is the half-space m . x <= alpha (m points out of the liquid). Formulas of Scardovelli & Zaleski,
// J. Comput. Phys. 164 (2000) 228-237, in the robust form used by Basilisk's geometry.h
// (docs/reference/sloshing-cfd.md 8.2 item 3). All functions are pure and thread-safe.
#pragma once

#include <array>

namespace fsdyn::slosh {

using Vec3 = std::array<double, 3>;

// Volume fraction of the unit cell (square in 2D: m[2] ignored) with m . x <= alpha.
double plic_volume(const Vec3& m, double alpha, int dim);

// The alpha with plic_volume(m, alpha, dim) == c, for c in [0, 1] and m != 0 (to ~1e-14).
double plic_alpha(const Vec3& m, double c, int dim);

// Fraction of the sub-box x_axis in [x0, x1] (other coordinates the whole cell) occupied by liquid,
// relative to the sub-box's own volume. REQUIRES 0 <= x0 < x1 <= 1.
double plic_sub_volume(const Vec3& m, double alpha, int dim, int axis, double x0, double x1);

}  // namespace fsdyn::slosh
