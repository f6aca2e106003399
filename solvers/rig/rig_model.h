// RigModel evaluates the equations of motion of the seed's rig (docs/reference/rigid-pendulum.md section 2):
// mass matrix M(q), bias b(q, qdot) = Mdot qdot - dT/dq + dV/dq (spec 2.5, Eq. 26-27), energies and the
// composite mass properties, for the full coordinate vector q = (psi, lambda1, lambda2, theta1, phi1, theta2,
// phi2). The equations of motion are M qddot + b = F with F = -c qdot.
//
// Formulation: Newton-Euler projection (spec 2.5 option iii, Kane's form). With the body angular velocity
// omega = J_w qdot in F4 (spec 2.1) and the point velocities v_i = J_i qdot in F4 (spec 2.2),
//   M = J_w^T I_O J_w + A_zz e_psi e_psi^T + sum_i m_i J_i^T J_i,
//   b = J_w^T (I_O alpha0 + omega x I_O omega) + sum_i m_i J_i^T a0_i + dV/dq,
// where alpha0 and a0_i are the angular and point accelerations at qddot = 0 and I_O the upper assembly's
// inertia about the joint O. The gradient of V = g sum m k4 . s comes from the same Jacobians. Independent
// check: tests/rig/particle_oracle.h (d'Alembert on world-frame particles with dual numbers) and the SymPy
// golden state of the spec's Annex 2 (test K6).
//
// Thread-safe: const methods only, no mutable state.
#pragma once

#include <Eigen/Core>

#include "solvers/common/rotation.h"
#include "solvers/rig/rig_params.h"

namespace fsdyn::rig {

using Vec7 = Eigen::Matrix<double, kNumCoords, 1>;
using Mat7 = Eigen::Matrix<double, kNumCoords, kNumCoords>;

struct Dynamics {
  Mat7 mass;     // M(q), symmetric positive definite away from cos(lambda1) = 0 and cos(phi_i) = 0
  Vec7 bias;     // b(q, qdot)
  Vec7 grad_v;   // dV/dq
};

// Energies and momenta of one state (spec 5.5).
struct Energies {
  double kinetic = 0;    // T = 1/2 qdot^T M qdot (includes the shaft)
  double potential = 0;  // V
  double p_psi = 0;      // dT/dpsidot (angular momentum of the whole rig about z1)
  double jacobi = 0;     // h = T - Omega p_psi + V = T2 - T0 + V (conserved for constant Omega, c = 0)
};

// Mass properties of the whole rig (upper assembly + pendulums; no shaft) at a configuration.
struct CompositeProperties {
  double mass = 0;
  Vec3 center_world;     // composite mass centre in F1 (origin O)
  Vec3 center_body;      // the same in F4
  Mat3 inertia_o_body;   // inertia dyadic about O in F4 components
};

class RigModel {
 public:
  explicit RigModel(const RigParams& p);

  // M, b and dV/dq at (q, qdot).
  void evaluate(const Vec7& q, const Vec7& qd, Dynamics* out) const;

  // Generalised accelerations of the free coordinates (driven shaft: psi_dd given, returns qdd with
  // qdd[kPsi] = psi_dd; free spin: psi_dd ignored, all seven solved) and the motor torque needed to hold a
  // driven spin profile (0 in free spin).
  void accelerations(const Vec7& q, const Vec7& qd, double psi_dd, bool free_spin, Vec7* qdd,
                     double* motor_torque) const;

  Energies energies(const Vec7& q, const Vec7& qd) const;
  double potential(const Vec7& q) const;
  CompositeProperties composite(const Vec7& q) const;

  // Position of pendulum i (0 or 1) in F4 and in F1.
  Vec3 pendulum_position_body(const Vec7& q, int i) const;
  Vec3 pendulum_position_world(const Vec7& q, int i) const;
  // Upper-assembly CG in F1 (spec Eq. 6).
  Vec3 upper_cg_world(const Vec7& q) const;

  const RigParams& params() const { return p_; }

 private:
  RigParams p_;
  double ix_o_, iy_o_;  // I_xx + m_u p^2, I_yy + m_u p^2
};

// Half-cone angle between z4 and z2, beta = arccos(cos lambda1 cos lambda2) (seed Eq. 28), computed as
// atan2 of the sine for accuracy near 0.
double half_cone_angle(double lambda1, double lambda2);

// The unit rod vector n(theta, phi) = Ry(theta) Rx(phi) (0, 0, -1) of a pendulum in F4 (spec 1.5).
Vec3 rod_direction(double theta, double phi);

}  // namespace fsdyn::rig
