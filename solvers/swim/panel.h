// A PanelSystem is the Hess-Smith constant-source panel discretisation of the exterior Neumann problem
// around a PanelBody (spec section 6.3-6.5): for boundary data B (one column per unit problem, the normal
// velocity on every panel) it solves Anm S = B for the source strengths and gives the potential at the
// control points, Psi = Cpot S. With the unit normal n into the fluid, the fluid kinetic energy of motions
// xi is T_f = 1/2 xi^T M xi with M = -rho_f Psi^T diag(L) B (spec 3.7, 6.5).
// Influence of a unit source on panel j (A -> B, unit tangent tau, length L) at z, in complex form:
//   G(z) = (1/2pi) { Re[conj(tau) (z - A) R] + L (ln|z - B| - 1) },   R = Log((z - A)/(z - B)),
//   n_i . V(z) = (1/2pi) Re[n_i conj(tau) R],
// which equals the spec's formulas (u ln r1 - (u - L) ln r2 - L + w beta, with beta = Im R). Self terms from
// the fluid side: n.V = 1/2, G = (L/2pi)(ln(L/2) - 1).
// Shape derivatives: derivative() gives dAnm, dCpot and dL along node velocities, from the complex forms
// above differentiated in closed form (spec 6.6 option 1).
// Invariants: every panel has positive length. Thread safety: const methods are safe to call concurrently.
#pragma once

#include <complex>
#include <vector>

#include "solvers/swim/outline.h"

namespace fsdyn::swim {

class PanelSystem {
 public:
  // Requires: every panel of `body` has positive length. keep_pair_cache enables derivative().
  PanelSystem(const PanelBody& body, bool keep_pair_cache);

  int size() const { return static_cast<int>(length_.size()); }
  const VecX& length() const { return length_; }
  const std::vector<Vec2>& normal() const { return normal_; }
  const std::vector<Vec2>& control() const { return control_; }
  const MatX& anm() const { return anm_; }
  const MatX& cpot() const { return cpot_; }

  // Source strengths S = Anm^{-1} B.
  MatX solve(const MatX& b) const { return lu_.solve(b); }
  // Solves Anm^T Y = rhs (the adjoint problem used for cheap shape derivatives).
  MatX solve_transposed(const MatX& rhs) const { return lu_.transpose().solve(rhs); }

  struct Derivative {
    MatX danm, dcpot;
    VecX dlength;
    std::vector<Vec2> dnormal, dcontrol;
  };
  // Derivatives along node velocities dnodes. panel_motion (optional, one entry per panel) labels panels
  // that move together rigidly with the same label >= 0 (-1: deforms); influence coefficients between two
  // panels of one rigid group are invariant, so their derivative is exactly zero and is skipped.
  // With `pivot`, the labels mean more: 0 = at rest, 1 = rotating rigidly with unit rate about *pivot
  // (dnodes = e_z x (node - pivot)), -1 = deforming; the pairs of one panel at rest and one rotating then
  // come from closed forms affine in the pivot, precomputed once per geometry (about 10 flops a pair instead
  // of the general complex derivative). Requires: constructed with keep_pair_cache; pivot only with labels.
  Derivative derivative(const std::vector<Vec2>& dnodes, const std::vector<int>& panel_motion = {},
                        const Vec2* pivot = nullptr) const;

 private:
  using C = std::complex<double>;
  std::vector<Panel> panels_;
  std::vector<C> a_, b_, tau_;  // panel end points and unit tangents as complex numbers
  VecX length_;
  std::vector<Vec2> normal_, control_;
  MatX anm_, cpot_;
  Eigen::PartialPivLU<MatX> lu_;
  bool cached_ = false;
  std::vector<C> log_ratio_;        // R_ij, row-major i * P + j
  std::vector<C> inv_za_, inv_zb_;  // 1/(c_i - A_j), 1/(c_i - B_j)
  std::vector<double> log_abs_zb_;  // ln|c_i - B_j|
  // Rotation of source j about a pivot J with target i at rest: dAnm_ij, dCpot_ij = (1/2pi) (Re X - Re[Q J]).
  std::vector<C> rot_anm_x_, rot_anm_q_, rot_cpot_x_, rot_cpot_q_;
};

}  // namespace fsdyn::swim
