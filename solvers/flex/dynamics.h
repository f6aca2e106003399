// The equations of motion of an AssembledModel in the coordinates q = (lambda1, lambda2, lambda3, eta):
//   M(q) q'' + h(q, q', t) = Q,   Q = (0, 0, tau_m, 0...)      (docs/reference/flexible-rig.md 2.4, 2.7, 2.8)
// derived from the Lagrangian T - V with T = 1/2 sum m |w x r + S eta'|^2 + 1/2 sum (w + Psi eta')^T I
// (w + Psi eta') + 1/2 I_ls lambda3'^2, w = N(lambda) lambda', V = 1/2 eta^T K eta + g b^T sum m r
// (gravity -g e3, b = T^T e3). Rigid rows are N^T (H_O' + w x H_O - M_O), elastic rows sum S^T m a + ...
// (the Newton-Euler form of spec 2.4, identical to Lagrange's because T depends on lambda only through w).
// h holds everything but M q'': Coriolis, centrifugal, gravity, K eta, C_v eta', the optional geometric
// stiffness, external loads (with a minus sign) and the loads of liquid bodies.
// Invariants: vectors have 3 + n entries. Thread safety: pure functions of their arguments.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "solvers/flex/assembly.h"

namespace fsdyn::flex {

// Hooke-joint kinematics (spec 1.4): w = N(lambda) lambda', alpha0 = N'(lambda, lambda') lambda',
// b = T^T e3 (the vertical in o), T = R3(lambda3) R2(lambda1) R1(lambda2) (o -> I).
struct HookeKinematics {
  Mat3 n;
  Vec3 omega, alpha0, b;
  Mat3 t;
  static HookeKinematics at(const Eigen::Vector3d& lambda, const Eigen::Vector3d& rate);
};

// A load on a rigid body: force through the point `offset` from its mass centre and a moment, o components.
struct BodyLoad {
  int body = -1;
  Vec3 offset = Vec3::Zero();
  Vec3 force = Vec3::Zero();   // [N]
  Vec3 moment = Vec3::Zero();  // [N m]
};

// A body whose mass properties change during the run (a liquid seen by the structure, spec 5.1): a point
// mass at r = r0 + S eta plus an inertia I about that point, rotating with Psi eta.
struct ExtraBody {
  double mass = 0;
  Vec3 r0 = Vec3::Zero();
  Mat3X s;
  Mat3 inertia = Mat3::Zero();
  Mat3X psi;
};

struct Inputs {
  Eigen::Vector3d rigid_force = Eigen::Vector3d::Zero();  // generalized forces on lambda (tau_m on lambda3) [N m]
  std::vector<BodyLoad> loads;
  std::vector<ExtraBody> extra;
};

struct Evaluation {
  Eigen::MatrixXd m;    // (3+n)^2, symmetric
  Eigen::VectorXd h;    // 3+n
  Eigen::MatrixXd c_ee; // n x n: d h_e / d eta' (gyroscopic + viscous), for the implicit matrix
  Eigen::MatrixXd k_ee; // n x n: K (+ K_G when stiffening)
};

// Fast path: uses the constant sums of AssembledModel (O(n^2) per call).
void evaluate(const AssembledModel& am, const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Inputs& in,
              Evaluation& out);

// Reference path: loops over every material point (the point route of spec 2.7); same result as evaluate().
void evaluate_pointwise(const AssembledModel& am, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                        const Inputs& in, Evaluation& out);

// Geometric stiffness K_G(w, b) (zero matrix unless the model has stiffening).
Eigen::MatrixXd geometric_stiffness(const AssembledModel& am, const Vec3& omega, const Vec3& b);

struct Energies {
  double kinetic = 0;     // [J] incl. the lower shaft and extra bodies
  double gravity = 0;     // [J] g b^T sum m r (zero at the joint height)
  double elastic = 0;     // [J] 1/2 eta^T K eta
  double spin_momentum = 0;  // [N m s] angular momentum about e3 (lower shaft + upper assembly), dT/dlambda3'
};
Energies energies(const AssembledModel& am, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                  const Inputs& in);

}  // namespace fsdyn::flex
