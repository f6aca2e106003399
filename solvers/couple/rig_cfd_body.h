// The upper assembly of the SATELL rig (docs/reference/rigid-pendulum.md 1.1-1.3) as one rigid body pinned at
// the Hooke-joint centre O, in the three coordinates q = (psi, lambda1, lambda2), for the rig with CFD tanks
// (docs/rig_cfd.md). Unlike solvers/rig/rig_model.h (diagonal inertia, CG on z4, point pendulums) the body
// here carries a full inertia dyadic about O and an arbitrary first moment: the dry structure plus the
// rigid-equivalent liquid of each tank, whose centre and products of inertia move with the flow.
//
// Equations (Newton-Euler about the fixed point O, projected on q with the angular-velocity Jacobian J_w of
// docs/reference/rigid-pendulum.md 2.1, omega = J_w qdot, F4 components):
//   $J_w^T [I_O (J_w \ddot q + \alpha_0) + \omega \times I_O \omega - m s \times g_4] + A_{zz} \ddot\psi e_\psi = Q,$
// with alpha0 = Jdot_w qdot, g_4 = -g k4 the gravity vector in F4 (k4 = third row of R14), and Q the
// generalised forces (damping, motor, the liquid's remaining wall moment M about O: Q = J_w^T M).
// Thread-safe: pure functions and value types.
#pragma once

#include <Eigen/Core>

#include "solvers/common/rotation.h"

namespace fsdyn::couple {

// Mass properties of a rigid body about O, F4 components.
struct RigidMass {
  double mass = 0;
  Vec3 first_moment = Vec3::Zero();  // m s, s the mass centre from O
  Mat3 inertia_o = Mat3::Zero();     // inertia dyadic about O

  // A body of mass m with mass centre s (from O) and inertia i_g about its own mass centre.
  static RigidMass from_centre(double m, const Vec3& s, const Mat3& i_g);
  RigidMass& operator+=(const RigidMass& o);
  // (1 - w) a + w b, the mass properties between two states of the flow.
  static RigidMass blend(const RigidMass& a, const RigidMass& b, double w);
};

// Kinematics of the upper assembly at (q, qdot) (docs/reference/rigid-pendulum.md 2.1), F4 components.
struct JointKinematics {
  Mat3 jw;       // columns: d omega / d (psidot, lambda1dot, lambda2dot)
  Vec3 omega;    // angular velocity
  Vec3 alpha0;   // angular acceleration at qddot = 0
  Vec3 up;       // k4, the world vertical z1
  Vec3 angular_acceleration(const Vec3& qdd) const { return jw * qdd + alpha0; }
};
JointKinematics joint_kinematics(const Vec3& q, const Vec3& qd);

// M qddot + b = Q for a body with mass properties `body` (shaft inertia A_zz on psi only).
struct BodyEquations {
  Mat3 mass;
  Vec3 bias;
};
BodyEquations body_equations(const RigidMass& body, const JointKinematics& k, double gravity, double shaft_inertia);

// Generalised accelerations with the generalised force q_force: driven spin (psi_dd given; the lambda rows
// solved) or free spin (all three). motor_torque (may be null) gets the torque that holds a driven profile.
Vec3 body_accelerations(const BodyEquations& e, const Vec3& q_force, double psi_dd, bool free_spin,
                        double* motor_torque);

// Kinetic energy 1/2 omega . I_O omega + 1/2 A_zz psidot^2 and potential energy g k4 . (m s).
double body_kinetic_energy(const RigidMass& body, const JointKinematics& k, double psi_rate, double shaft_inertia);
double body_potential_energy(const RigidMass& body, const JointKinematics& k, double gravity);

}  // namespace fsdyn::couple
