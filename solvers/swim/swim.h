// The swimming Kirchhoff beam solver (issue 7; docs/reference/swimming-beam.md): a neutrally buoyant
// planar elastic beam of N rigid elements in an ideal fluid, the fluid entering through the shape-dependent
// added-mass matrix of a Hess-Smith panel method, integrated by the reduced variational integrator of
// spec 7.3-7.8 (Newton on the forced discrete Euler-Lagrange equations) and driven by internal joint torques.
// Swimmer advances one step at a time (for tests and benchmarks); run_swim() runs a whole case into a
// SolverContext (channels, summary, progress, stop, divergence).
// Conserves: total linear and angular momentum maps of beam + fluid to the Newton tolerance per step.
// Order: 1 in dt (added mass frozen at q_n, spec 7.1); 2 in dl (spec 4.1).
// Invariants: a Swimmer is built from valid SwimParams. Thread safety: a Swimmer belongs to one thread;
// run_swim() may run concurrently on different params/contexts.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "solvers/common/solver_context.h"
#include "solvers/swim/discrete_lagrangian.h"
#include "solvers/swim/outline.h"
#include "solvers/swim/swim_params.h"

namespace fsdyn::swim {

class Swimmer {
 public:
  // Requires: p valid (validate() empty).
  explicit Swimmer(const SwimParams& p);

  // Advances one step. Returns false when Newton did not reach the tolerance within the cap (or produced a
  // non-finite state); the state is then left at the last accepted step.
  bool step();

  int64_t step_index() const { return n_; }
  double time() const { return n_ * p_.time_step; }
  const VecX& q() const { return q_; }
  const VecX& q_previous() const { return q_prev_; }
  const BeamModel& model() const { return model_; }
  const SwimParams& params() const { return p_; }
  // Discrete momentum p_n (spec 7.9): linear (p_X, p_Y) and angular about the origin.
  Vec2 linear_momentum() const { return {mom_[0], mom_[1]}; }
  double angular_momentum() const;
  // Energies of the last step (E_{n-1/2}, spec 7.9), or the continuous initial energy at n = 0.
  const StepEnergy& energy() const { return energy_; }
  double work() const { return work_; }            // cumulative torque work, J
  int newton_iterations() const { return iters_; }  // of the last step
  double newton_residual() const { return residual_; }
  // Centre of mass and its velocity over the last step (initial velocity at n = 0).
  Vec2 centre_of_mass() const;
  Vec2 centre_of_mass_velocity() const { return com_velocity_; }
  // Fluid linear impulse P_f = sum_k (MM xi)_{2k} d1_k of the last step (spec 7.9).
  Vec2 fluid_impulse() const { return fluid_impulse_; }
  // Added mass at the current configuration (for diagnostics and the Munk law).
  MatX added_mass_now() const;
  // Joint torque tau_j at time t (spec 7.6, with mask and switch-off).
  double joint_torque(int j, double t) const;
  // Generalized torque F(t) on Q (spec 7.6).
  VecX generalized_force(double t) const;
  // Frozen metric at configuration a (panel solve and, if with_derivative, dMM/dpsi).
  FrozenMetric metric(const VecX& a, bool with_derivative) const;

 private:
  SwimParams p_;
  BeamModel model_;
  HalfWidth half_width_;
  int m_ = 2;  // panels per face per element
  VecX q_, q_prev_, mom_;  // Q_n, Q_{n-1}, momentum p_n
  int64_t n_ = 0;
  StepEnergy energy_;
  double work_ = 0;
  int iters_ = 0;
  double residual_ = 0;
  Vec2 com_velocity_ = Vec2::Zero();
  Vec2 fluid_impulse_ = Vec2::Zero();
  VecX qdot0_;
  FrozenMetric last_metric_;  // the last step's metric, kept only for allocation reuse (see step())
};

// Runs p into ctx: declares the channels, records every output_every steps (and the last step), sets the
// summary, reports progress, honours stop_requested() every step. A Newton failure records the last
// accepted state and returns diverged(step, time). Requires: p valid.
SolverOutcome run_swim(const SwimParams& p, SolverContext& ctx);

// Names of the channels run_swim declares for N elements, in order.
std::vector<ChannelInfo> swim_channels(int n_elements);

}  // namespace fsdyn::swim
