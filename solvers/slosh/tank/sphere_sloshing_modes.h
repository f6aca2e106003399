// Natural sloshing frequencies of a half-filled sphere (linear, inviscid, irrotational), the reference of
// test A11 (docs/reference/sloshing-cfd.md 6.3 and 7.2). Nondimensional eigenvalue lambda = omega^2 R / g.
//
// Method (Rayleigh-Ritz on harmonic functions, an independent formulation of the spec's tabulated value):
// the velocity potential of azimuthal order m is expanded as
//   $\phi = \sum_n a_n r^n P_n^m(\cos\theta) \cos m\varphi,\quad n = m, m+1, \dots$
// (harmonic and regular in the ball); the modes are the stationary points of
//   $\lambda = \int_V |\nabla\phi|^2 dV / \int_F \phi^2 dS$
// over the lower hemisphere V with free surface F (the equatorial disc), which builds in the natural
// conditions d phi/dn = 0 on the wall and phi_z = lambda phi on F. The volume integrals reduce to exact
// Gauss-Legendre quadrature in cos(theta) on [-1, 0]; the generalised eigenproblem K a = lambda M a is solved
// by Eigen. Ritz values converge from above as the basis grows.
//
// Invariants: m >= 1 (m = 0 has a zero mode, the constant, excluded by the volume constraint; not offered).
// Thread safety: pure functions.
#pragma once

#include <vector>

namespace fsdyn::slosh {

// The `count` lowest lambda = omega^2 R / g of azimuthal order m, with `basis_size` harmonic functions.
// Requires: m >= 1, count >= 1, basis_size >= 2 count.
std::vector<double> half_sphere_sloshing_eigenvalues(int m = 1, int count = 3, int basis_size = 48);

}  // namespace fsdyn::slosh
