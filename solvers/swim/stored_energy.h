// The stored (bending) energy of the planar discrete Kirchhoff beam, evaluated at the time midpoint of a
// step (spec section 7.3; 4.3-4.4 for a single configuration):
//   W_mid(a, b) = sum_j EI_j S_j^2 / (2 dl),
//   S_j = c_j c_{j+1} sin(thbar_{j+1} - thbar_j),  c_k = cos(Dth_k / 2),  thbar_k = (theta_k(a) + theta_k(b))/2
// ("paper" form: the midpoint of unit directors is c_k times a unit director), or S_j = sin(thbar_{j+1} -
// thbar_j) ("angle" variant). With a = b this is W = sum_j EI_j sin^2(psi_j) / (2 dl) (4.4).
// Invariants: ei has N - 1 entries. Thread safety: immutable after construction.
#pragma once

#include <vector>

#include "solvers/swim/chain.h"

namespace fsdyn::swim {

enum class LagrangianVariant {
  kPaper,  // spec 7.3 default: 2 - 2 cos Dth, sin Dth, S_j with the c factors
  kAngle,  // spec 7.3 "angle variant": Dth^2, Dth, S_j without the c factors
};

class MidpointStoredEnergy {
 public:
  MidpointStoredEnergy(std::vector<double> ei, double dl, LagrangianVariant variant)
      : ei_(std::move(ei)), dl_(dl), variant_(variant) {}

  // W_mid(a, b); a, b are full Q vectors (angles at Chain::theta_index).
  double value(const VecX& a, const VecX& b) const;
  // Gradients with respect to a and to b (size N + 2; zero in X, Y).
  VecX grad_a(const VecX& a, const VecX& b) const;
  VecX grad_b(const VecX& a, const VecX& b) const;
  // Mixed second derivative d^2 W_mid / (da db), (N+2) x (N+2), tridiagonal in the angles.
  MatX hess_ab(const VecX& a, const VecX& b) const;
  // Hessian d^2 W_mid / db^2 (for the director-free Jacobian checks).
  MatX hess_bb(const VecX& a, const VecX& b) const;

  const std::vector<double>& ei() const { return ei_; }

 private:
  // S_j and its gradient/Hessian in x = (a_j, a_{j+1}, b_j, b_{j+1}).
  void joint_terms(const VecX& a, const VecX& b, int j, double& s, Eigen::Vector4d& g, Eigen::Matrix4d& h) const;
  std::vector<double> ei_;
  double dl_;
  LagrangianVariant variant_;
};

}  // namespace fsdyn::swim
