// A FlexIntegrator advances M(q) q'' + h(q, q', t) = Q with Newmark's relations (solvers/common/newmark.h)
// in one of three schemes (docs/reference/flexible-rig.md section 3):
//   kStaggeredDirect     the seed's sequential implicit-explicit scheme (App. F, spec 3.7): driven coordinates
//                        mapped out (3.1), elastic set implicit on the effective mass
//                        M_es = M_ee - M_er M_rr^-1 M_re with one solve of (M_es + g dt C_ee + b dt^2 K_ee)
//                        at the predictor (3.4), then one explicit predictor-corrector pass for the free rigid
//                        set (3.6). First order in the staggering; used for all seed results.
//   kStaggeredIterative  the same with the implicit phase iterated to convergence (predictor-multicorrector,
//                        3.5; matrices re-evaluated every iteration).
//   kMonolithic          implicit Newmark on all free coordinates at once, modified Newton with the
//                        iteration matrix M + g dt C_ee + b dt^2 K_ee (the reference option of 3.8).
// Order: 2 for (gamma, beta) = (1/2, 1/4) with the iterative and monolithic schemes, 1 otherwise. Stable:
// the implicit set unconditionally (linear theory, 2 beta >= gamma >= 1/2); the explicit rigid set needs
// omega_rigid dt well below 1 (spec 3.8; enforced by validation, not here).
// Invariants: q, qd, qdd have 3 + n entries; driven entries follow the driven motion exactly.
// Thread safety: one integrator per thread.
#pragma once

#include <array>
#include <functional>

#include <Eigen/Dense>

#include "solvers/common/newmark.h"
#include "solvers/flex/dynamics.h"

namespace fsdyn::flex {

enum class Scheme { kStaggeredDirect, kStaggeredIterative, kMonolithic };

struct IntegratorOptions {
  // Monolithic by default: it keeps a free spin's angular momentum to 7.8e-6 where the seed's staggered
  // direct scheme loses 8.8 % in 10 s at 5 ms (first order in dt; docs/flex.md "Schemes").
  Scheme scheme = Scheme::kMonolithic;
  NewmarkParameters newmark{0.25, 0.5};  // (beta, gamma): the seed's (0.25, 0.5) or (0.3025, 0.6)
  double dt = 0.005;                     // [s]
  int max_iterations = 10;               // implicit iterations per step (iterative, monolithic)
  double tolerance = 1e-8;               // |d qdd|_inf <= tol (1 + |qdd|_inf)
};

// Driven rigid coordinates: which of lambda1..3 are prescribed and their values at time t.
struct DrivenMotion {
  std::array<bool, 3> driven{false, false, true};
  std::function<void(double t, Eigen::Vector3d& q, Eigen::Vector3d& qd, Eigen::Vector3d& qdd)> at;
};

class FlexIntegrator {
 public:
  FlexIntegrator(const AssembledModel& am, IntegratorOptions opt, DrivenMotion driven);

  // Sets the state at t0 (driven entries are overwritten from the driven motion) and computes consistent
  // accelerations from the equations of motion.
  void initialize(double t0, const Eigen::VectorXd& q0, const Eigen::VectorXd& qd0, const Inputs& in);

  // Advances by dt with the loads `in` acting at t + dt. Returns false when the state became non-finite.
  bool step(const Inputs& in);

  double time() const { return t_; }
  const Eigen::VectorXd& q() const { return q_; }
  const Eigen::VectorXd& qd() const { return qd_; }
  const Eigen::VectorXd& qdd() const { return qdd_; }
  // Generalized forces needed on the driven coordinates at the current state: (M q'' + h)_D (spec 3.1);
  // entry 2 is the motor torque when lambda3 is driven; zero for free coordinates.
  const Eigen::Vector3d& driven_forces() const { return driven_force_; }
  // The last evaluation (at the current state).
  const Evaluation& evaluation() const { return ev_; }
  int last_iterations() const { return iterations_; }
  bool last_converged() const { return converged_; }
  const AssembledModel& model() const { return am_; }

 private:
  void set_driven(double t, Eigen::VectorXd& q, Eigen::VectorXd& qd, Eigen::VectorXd& qdd) const;
  void staggered_step(const Inputs& in, bool iterate);
  void monolithic_step(const Inputs& in);
  void finish(const Inputs& in);

  const AssembledModel& am_;
  IntegratorOptions opt_;
  DrivenMotion driven_;
  std::vector<int> free_rigid_, driven_idx_;
  int n_ = 0;
  double t_ = 0;
  Eigen::VectorXd q_, qd_, qdd_;
  Eigen::Vector3d driven_force_ = Eigen::Vector3d::Zero();
  Evaluation ev_;
  int iterations_ = 0;
  bool converged_ = true;
};

}  // namespace fsdyn::flex
