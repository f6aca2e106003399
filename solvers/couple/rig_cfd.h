// The SATELL rig (docs/reference/rigid-pendulum.md 1.1-1.4: driven lower shaft, Hooke joint, upper
// assembly) carrying two tanks whose liquid is computed by the sloshing solver, one flow domain per tank in
// the tank's frame (solvers/couple/rig_cfd_tank.h), coupled each step through the liquid's wall moment
// about the joint O (docs/rig_cfd.md, issue 18 part 1).
//
// Coupling scheme (docs/rig_cfd.md "Scheme"): each tank's load is split into the rigid-equivalent liquid
// (its current mass, centre and inertia, carried in the rig's mass matrix, so the rig feels the liquid's
// inertia implicitly) and the remainder R_O that the sloshing adds; R_O is the only exchanged quantity. One
// coupling step t -> t + dt:
//   1. guess R_O(t + dt) (linear extrapolation of the last two steps);
//   2. integrate the rig (RK4, `rig_substeps` sub-steps) with the mass properties and R_O interpolated
//      linearly in time between t and t + dt;
//   3. advance both flows from their saved state at t with the tank kinematics of the rig's end state;
//   4. the new R_O from the flow; residual = |R_new - R_guess| / (m_liquid g_eff a); if above the tolerance,
//      relax (Aitken, Kuettler & Wall, Comput. Mech. 43 (2008) 61) and repeat from 2.
// Scheme::kLagged does one pass with R_O(t + dt) = R_O(t), the explicit exchange (for comparison only).
// Before t = 0 the rig is held at lambda = 0 and its initial spin rate for settle_time (the collar of
// docs/reference/rigid-pendulum.md 3.5) while the liquid settles from its plane initial surface; at t = 0 it is
// released at the initial lambda and rates (the seed's convention: the pendulums start at the lambda = 0
// relative equilibrium, docs/reference/rigid-pendulum.md 7 item 16).
//
// Thread safety: one instance per run.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "solvers/common/field_violations.h"
#include "solvers/common/solver_context.h"
#include "solvers/couple/rig_cfd_body.h"
#include "solvers/couple/rig_cfd_tank.h"
#include "solvers/rig/rig_params.h"

namespace fsdyn::couple {

struct RigCfdParams {
  // Dry upper assembly: the structure without any liquid (docs/reference/rigid-pendulum.md 1.1), its CG at
  // height cg_height on z4, principal inertias about that CG along x4, y4, z4.
  double upper_mass = 0, i_xx = 0, i_yy = 0, i_zz = 0, cg_height = 0;
  double shaft_inertia = 0;  // A_zz of the lower shaft
  // Tank centres at (+-tank_arm, 0, tank_height) in F4 (the pendulum hinges of the seed).
  double tank_arm = 0, tank_height = 0;
  TankLiquidSpec tank;
  rig::SpinProfile spin;
  double c_psi = 0, c_lambda1 = 0, c_lambda2 = 0;  // viscous joint damping, N m s/rad
  double gravity = 9.80665;                         // along -z1
  // Joint angles and rates at the release (t = 0).
  double lambda1 = 0, lambda2 = 0, lambda1_rate = 0, lambda2_rate = 0;
  double settle_time = 1;  // s

  enum class Scheme { kImplicit, kLagged };
  Scheme scheme = Scheme::kImplicit;
  double coupling_step = 0.01;  // s
  int rig_substeps = 4;
  double tolerance = 1e-4;  // relative residual of the exchanged moment
  int max_iterations = 30;
  bool aitken = true;       // false: fixed relaxation `relaxation`
  double relaxation = 1;
  // The liquid held rigid with the mass properties of its initial state (no flow): the frozen limit.
  bool freeze_liquid = false;

  double end_time = 10;     // s
  double sample_rate = 50;  // Hz
};

// Every rule p breaks, paths named by the proto fields of RigCfdSpec (docs/rig_cfd.md "Validation").
void validate(const RigCfdParams& p, FieldViolations& out);

// The rig's state, F4 and q = (psi, lambda1, lambda2).
struct RigCfdState {
  double t = 0;
  Vec3 q = Vec3::Zero(), qd = Vec3::Zero(), qdd = Vec3::Zero();
  double motor_torque = 0;
};

struct CouplingReport {
  int iterations = 0;
  std::vector<double> residuals;  // per pass
  bool converged = false;
};

// Energy bookkeeping of the liquid since t = 0 (docs/rig_cfd.md "Energy").
struct LiquidLedger {
  double energy0 = 0;         // kinetic + potential of both tanks at t = 0, J
  double energy = 0;          // now
  double work_on_rig = 0;     // int omega . M_w,O dt, the work the liquid did on the rig, J
  double dissipated = 0;      // int viscous dissipation dt, J
  // work_on_rig + (energy - energy0) + dissipated: 0 for an exact energy balance.
  double imbalance() const { return work_on_rig + (energy - energy0) + dissipated; }
};

class RigCfdSolver {
 public:
  // REQUIRES: validate(p) found nothing.
  explicit RigCfdSolver(const RigCfdParams& p);

  // The held phase (settle_time, the rig at lambda = 0 and the initial spin rate), then the release at the
  // initial lambda and rates (t = 0). observer(t_flow) is called after each coupling step of the held phase.
  // False on a flow failure (failure()).
  bool settle(const std::function<void(double)>& observer = {});
  // One coupling step; false on a flow failure.
  bool step();

  const RigCfdState& state() const { return s_; }
  const CouplingReport& last_report() const { return report_; }
  const LiquidLedger& ledger() const { return ledger_; }
  const std::vector<TankLiquid>& tanks() const { return tanks_; }
  // The exchanged remainder moments (per tank, about O, F4) at the current time.
  const std::array<Vec3, 2>& remainders() const { return r_n_; }
  // Dry structure + rigid-equivalent liquid of the current state.
  RigidMass composite() const;
  const RigidMass& dry() const { return dry_; }
  std::string failure() const { return failure_; }
  double cpu_liquid_seconds() const { return cpu_liquid_; }
  double cpu_rig_seconds() const { return cpu_rig_; }
  const RigCfdParams& params() const { return p_; }

 private:
  using State6 = Eigen::Matrix<double, 6, 1>;
  // Rig accelerations at time t_n + w dt within the step (mass properties and remainders blended by w).
  Vec3 accelerations(double t, const Vec3& q, const Vec3& qd, double w, const std::array<RigidMass, 2>& mp_end,
                     const std::array<Vec3, 2>& r_end, double* motor_torque) const;
  RigCfdState integrate(const std::array<RigidMass, 2>& mp_end, const std::array<Vec3, 2>& r_end) const;
  void apply_spin(double t, Vec3& q, Vec3& qd) const;
  double liquid_energy(const JointKinematics& k, double* dissipation_rate) const;
  Vec3 gravity4(const JointKinematics& k) const { return -p_.gravity * k.up; }

  RigCfdParams p_;
  RigidMass dry_;
  std::vector<TankLiquid> tanks_;
  RigCfdState s_;
  std::array<RigidMass, 2> mp_n_;       // liquid mass properties at t_n
  std::array<Vec3, 2> r_n_, r_prev_;    // remainders at t_n and t_(n-1)
  int64_t steps_ = 0;
  double flow_offset_ = 0;  // flow time at the release (t = 0 of the rig)
  double moment_scale_ = 1;
  double power_n_ = 0, dissipation_n_ = 0;  // at t_n
  CouplingReport report_;
  LiquidLedger ledger_;
  std::string failure_;
  double cpu_liquid_ = 0, cpu_rig_ = 0;
  double last_omega_ = 1;  // Aitken factor of the previous pass
};

// Runs the held phase and then the coupled rig to end_time into ctx (channels: docs/rig_cfd.md "Outputs").
SolverOutcome run_rig_cfd(const RigCfdParams& p, SolverContext& ctx);

}  // namespace fsdyn::couple
