// Exact area and volume of a square or cube cut by a straight line or a plane: the leaf operation of the
// cut-cell integration (cut_cell_builder.h) and of PLIC-style fractions.
//
// line_area(nx, ny, alpha) is the fraction of the centred unit square [-1/2, 1/2]^2 where
//   $n_x \xi + n_y \eta \le \alpha$;
// plane_volume(nx, ny, nz, alpha) is the fraction of the centred unit cube [-1/2, 1/2]^3 where
//   $n \cdot \xi \le \alpha$.
// Formulas: Scardovelli & Zaleski, J. Comput. Phys. 164 (2000) 228-237, eqs. (2.2)-(2.4) (the cube as a sum
// of signed corner tetrahedra, reduced by symmetry to alpha <= 1/2), in the centred form used by Basilisk's
// geometry.h. n need not be normalised; n = 0 gives 1 for alpha >= 0 and 0 otherwise.
//
// Invariants: results are in [0, 1], monotone non-decreasing in alpha, and f(n, alpha) + f(-n, -alpha) = 1.
// Thread safety: pure functions.
#pragma once

namespace fsdyn::slosh {

double line_area(double nx, double ny, double alpha);
double plane_volume(double nx, double ny, double nz, double alpha);

}  // namespace fsdyn::slosh
