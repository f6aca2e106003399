// The element added-mass matrix MM of docs/reference/swimming-beam.md section 5.2 ("paper mode"):
// for element velocities xi = (v_1, omega_1, ..., v_N, omega_N), v_k = d1_k . dr_k/dt, T_f = 1/2 xi^T MM xi,
//   MM_ab = -rho_f sum_i Psi_a(c_i) b^b_i L_i,
// with unit problems Phi1^k (b_i = n_i . d1_k on the panels of element k) and Chi^k
// (b_i = (c_i - r_k) x n_i), each flux-balanced per element (spec 6.4), and MM <- (MM + MM^T)/2.
// Its shape derivatives dMM/dpsi_j (spec 6.6 option 1) use the adjoint Y = Anm^{-T} Cpot^T diag(L) B:
//   dMM = -rho_f [ S^T dCpot^T L B + (dB - dAnm S)^T Y + Psi^T (dL B + L dB) ], symmetrised.
// Invariants: MM is symmetric. Thread safety: free functions on values.
#pragma once

#include <vector>

#include "solvers/swim/added_mass_derivative.h"
#include "solvers/swim/panel.h"

namespace fsdyn::swim {

struct ElementAddedMass {
  MatX mm;                 // 2N x 2N, symmetrised
  std::vector<MatX> dmm;   // dMM/dpsi_j, j = 0..N-2 (empty unless requested with form_matrices)
  AddedMassDerivative derivative;  // the same as an operator (empty unless dirs were given)
  double raw_asymmetry = 0;  // max|MM - MM^T| / max|MM| before symmetrisation (spec 5.5)
};

// MM of `body`; with `dirs` (one per joint, from outline_shape_directions) also dMM/dpsi_j, as the operator
// `derivative` and, with form_matrices, as dense matrices `dmm` (the integrator needs only the operator).
// flux_balance: subtract the per-element length-weighted mean of the data (spec 6.4); on by default.
ElementAddedMass element_added_mass(const PanelBody& body, double rho_f, const std::vector<ShapeDirection>& dirs,
                                    bool flux_balance = true, bool form_matrices = true);

// Boundary data B (P x 2N) of the 2N unit problems of `body` (before or after balancing), for tests.
MatX element_boundary_data(const PanelBody& body, bool flux_balance);

// Rigid-body added mass of a single closed body (all panels), 3 x 3 in (u_x, u_y, omega) with rotation about
// `centre`: M = -rho_f Psi^T diag(L) B with b = (n_x, n_y, (c - centre) x n). Used for the analytic checks of
// spec 11 T1-T4. Not symmetrised.
Eigen::Matrix3d rigid_added_mass(const PanelBody& body, double rho_f, const Vec2& centre);

}  // namespace fsdyn::swim
