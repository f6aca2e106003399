// The shape derivatives dMM/dpsi_j of the element added mass (docs/reference/swimming-beam.md section 6.6,
// option 1) kept as an operator instead of N - 1 dense 2N x 2N matrices. The integrator only ever needs
// dMM_j eta for the current increment eta (spec 7.4-7.5: eta^T dMM_j eta in D1 and (dMM_j eta)^T E in the
// Jacobian), so apply() returns the 2N x (N - 1) matrix [dMM_0 eta, ..., dMM_{N-2} eta] from matrix-vector
// products with the stored influence-coefficient derivatives:
//   dMM_j = -rho_f sym[ S^T W_j + dB_j^T Y + Psi^T (dL_j B + L dB_j) ],  W_j = dCpot_j^T L B - dAnm_j^T Y,
//   dMM_j eta = -(rho_f / 2) [ S^T (W_j eta) + W_j^T (S eta) + dB_j^T (Y eta) + Y^T (dB_j eta)
//                             + Psi^T (G_j eta) + G_j^T (Psi eta) ],  G_j = dL_j B + L dB_j,
// with W_j eta = dCpot_j^T (L B eta) - dAnm_j^T (Y eta) and W_j^T (S eta) = (L B)^T (dCpot_j S eta)
// - Y^T (dAnm_j S eta). Forming dMM_j costs O(P^2 N) per joint and step; one apply() costs O(P^2) per
// joint, and Newton needs one or two per iteration (the issue-17 speed-up; docs/swim.md "Speed").
// dB_j and G_j are non-zero only on the panel rows [f_j, a_j) of the elements touching joint j (see
// element_added_mass), and are stored for those rows only. With a = f + rows, dAnm_j and dCpot_j vanish on
// [0, f) x [0, f) and [a, P) x [a, P), so the products use the three non-zero row blocks only.
// Invariants: every direction's matrices match the panel count P and 2N columns.
// Thread safety: immutable after construction; const methods are safe to call concurrently.
#pragma once

#include <vector>

#include "solvers/swim/chain.h"

namespace fsdyn::swim {

class AddedMassDerivative {
 public:
  // One joint direction: the influence derivatives (P x P, exactly zero on the blocks of panels that move
  // together) and the data derivatives on the rows [first, first + db.rows()).
  struct Direction {
    MatX danm, dcpot;
    int first = 0;  // f: panels [0, f) are at rest, [f + db.rows(), P) rotate rigidly
    MatX db;  // dB_j on those rows, 2N columns
    MatX g;   // dL_j B + L dB_j on those rows
  };

  AddedMassDerivative() = default;
  // s = Anm^{-1} B, y = Anm^{-T} Cpot^T L B, psi = Cpot S, lb = L B (all P x 2N).
  AddedMassDerivative(double rho_f, MatX s, MatX y, MatX psi, MatX lb)
      : rho_f_(rho_f), s_(std::move(s)), y_(std::move(y)), psi_(std::move(psi)), lb_(std::move(lb)) {}

  void add(Direction d) { dirs_.push_back(std::move(d)); }
  int joints() const { return static_cast<int>(dirs_.size()); }
  bool empty() const { return dirs_.empty(); }

  // [dMM_0 eta, ..., dMM_{J-1} eta], 2N x J. Requires: eta has 2N entries.
  MatX apply(const VecX& eta) const;
  // The dense, symmetric dMM_j (2N x 2N), column by column from apply(); for tests and diagnostics.
  std::vector<MatX> form() const;
  // Forms the dense dMM_j by matrix-matrix products (O(P^2 N) per joint) and makes apply() use them: worth
  // it when a step needs many applications (Newton near its rounding floor, see docs/swim.md "Speed").
  void densify();
  bool dense() const { return !dense_.empty(); }

 private:
  double rho_f_ = 0;
  MatX s_, y_, psi_, lb_;
  std::vector<Direction> dirs_;
  std::vector<MatX> dense_;  // dMM_j once densify() ran
};

}  // namespace fsdyn::swim
