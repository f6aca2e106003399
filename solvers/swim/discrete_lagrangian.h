// The reduced discrete Lagrangian of the swimming beam (spec section 7.3) with the added-mass metric frozen
// at the left node a = Q_n (spec 7.1, read as M_f(q_n)):
//   L_d(a, b) = 1/(2dt) sum_k [ m_k |Dr_k|^2 + J_k kappa(Dth_k) ] + 1/(2dt) eta^T MM(psi(a)) eta - dt W_mid(a, b),
//   eta_{2k} = Dr_k . d1_k(a),  eta_{2k+1} = e(Dth_k)        (zero-based),
// paper form kappa = 2 - 2 cos, e = sin; angle variant kappa = D^2, e = D. Its slot derivatives D1, D2
// (spec 7.4) and the Newton Jacobian dD1/db (7.5) are exact given MM(a) and dMM/dpsi_j(a).
// The forced discrete Euler-Lagrange equations D2 L_d(Q_{n-1}, Q_n) + F+ + D1 L_d(Q_n, Q_{n+1}) + F- = 0
// conserve the linear and angular momentum maps exactly (discrete Noether; L_d is invariant under rigid
// motions of (a, b) together). Order: 1 in dt (metric at q_n, spec 9.3).
// Invariants: masses have N entries, FrozenMetric matches the model's chain.
// Thread safety: const methods only; safe to share.
#pragma once

#include <vector>

#include "solvers/swim/added_mass_derivative.h"
#include "solvers/swim/chain.h"
#include "solvers/swim/stored_energy.h"

namespace fsdyn::swim {

// The beam: chain, lumped element masses m_k = (rho A) dl, rotary inertias J_k, stored energy.
struct BeamModel {
  Chain chain{1, 1.0};
  std::vector<double> mass;     // m_k, kg
  std::vector<double> inertia;  // J_k, kg m^2
  MidpointStoredEnergy stored{{}, 1.0, LagrangianVariant::kPaper};
  LagrangianVariant variant = LagrangianVariant::kPaper;
};

// Everything evaluated once per step at the left node a.
struct FrozenMetric {
  VecX a;
  std::vector<Vec2> r, d1, d3;
  std::vector<Eigen::Matrix<double, 2, Eigen::Dynamic>> jr;
  MatX mm;                // 2N x 2N added mass at psi(a) (zero without fluid)
  AddedMassDerivative dmm;  // dMM/dpsi_j at psi(a) as an operator; empty means zero
};

FrozenMetric freeze_kinematics(const BeamModel& model, const VecX& a);

struct StepEnergy {
  double beam = 0, fluid = 0, stored = 0;  // J (per unit depth for the fluid)
};

class DiscreteLagrangian {
 public:
  DiscreteLagrangian(const BeamModel& model, double dt) : model_(model), dt_(dt) {}

  double value(const FrozenMetric& fa, const VecX& b) const;
  // dmm_eta (optional): receives [dMM_j eta(a, b)]_j, the costly part of D1 that d1_jacobian at the same b
  // can take instead of recomputing it (Newton evaluates both at each iterate).
  VecX d1(const FrozenMetric& fa, const VecX& b, MatX* dmm_eta = nullptr) const;
  VecX d2(const FrozenMetric& fa, const VecX& b) const;
  // dD1(a, b)/db, (N+2) x (N+2), not symmetric.
  // dmm_eta: the value d1(fa, b, &dmm_eta) returned for this same b, or nullptr to compute it.
  MatX d1_jacobian(const FrozenMetric& fa, const VecX& b, const MatX* dmm_eta = nullptr) const;
  // Discrete energy E_{n+1/2} of spec 7.9 split into beam kinetic, fluid kinetic and stored.
  StepEnergy energy(const FrozenMetric& fa, const VecX& b) const;
  double dt() const { return dt_; }

 private:
  struct Increments {
    std::vector<Vec2> dr;
    VecX dth, eta;
  };
  Increments increments(const FrozenMetric& fa, const VecX& b, std::vector<Vec2>* rb = nullptr) const;
  double kappa(double d) const;
  double kappa_prime(double d) const;
  double kappa_second(double d) const;
  double e(double d) const;
  double e_prime(double d) const;
  double e_second(double d) const;

  const BeamModel& model_;
  double dt_;
};

}  // namespace fsdyn::swim
