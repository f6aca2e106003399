// The liquid of one tank of the rig with CFD tanks (docs/rig_cfd.md): a sloshing-solver domain
// (solvers/slosh/slosh_solver.h) in the tank's frame, whose axes are the upper assembly's F4 and whose origin
// is the tank centre h (F4 components, from the joint O). The tank frame turns with the assembly's omega and
// its origin has the inertial acceleration a_h = omega_dot x h + omega x (omega x h) (O is fixed), so the
// flow's body acceleration (docs/reference/sloshing-cfd.md 1.2) is that of ContainerMotion with
// axis_point = 0 and accel = a_h.
//
// Load split (the added-mass-aware exchange of docs/rig_cfd.md, after solvers/couple/slosh_liquid.h): the
// liquid's wall moment about O is written as the moment a RIGID body with the liquid's current mass, centre
// and inertia would exert, which the rig carries implicitly in its mass matrix (rigid_mass()), plus the
// remainder
//   $R_O = M_{w,O} - [s \times m (g_4 - a_G) - I_G \dot\omega - \omega \times I_G \omega],\quad
//    a_G = \dot\omega \times s + \omega \times (\omega \times s),\ s = h + c,$
// evaluated with the kinematics the flow was advanced with; only R_O is exchanged (and sub-iterated).
// M_{w,O} = h x F_w + M_w, F_w and M_w (about the tank centre) the pressure + shear resultant of the solver.
//
// save() / restore() keep a copy of the whole solver (its state is plain arrays), so a coupling step can be
// repeated from the same flow state.
// Thread safety: one instance per run.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "solvers/couple/rig_cfd_body.h"
#include "solvers/slosh/geometry/tank_shape.h"
#include "solvers/slosh/slosh_params.h"
#include "solvers/slosh/slosh_solver.h"

namespace fsdyn::couple {

struct TankLiquidSpec {
  slosh::TankShape shape = slosh::TankShape::sphere(0.0762);
  double fill_fraction = 0.5;           // [-] liquid volume / tank volume, (0, 1)
  slosh::Fluid liquid{1000, 1e-3};      // density kg/m^3, dynamic viscosity Pa s
  slosh::Fluid gas{1.2, 1.8e-5};
  int cells_per_radius = 8;             // [-]
  double cfl = 0.4;                     // [-]
  double small_cell_fraction = 0.01;    // [-] cut cells with a smaller open fraction are closed
};

// Container kinematics of a tank at centre h of a body with angular velocity omega and angular acceleration
// omega_dot (F4), under gravity g_4 (F4).
slosh::MotionState tank_motion(const Vec3& h, const Vec3& omega, const Vec3& omega_dot, const Vec3& gravity4);

// Energies of the fluids in a tank (inertial frame): kinetic 1/2 int rho |v_rel + omega x (h + x)|^2, potential
// -int rho g_4 . (h + x), and the viscous dissipation rate (slosh wall_sensor.h dissipation_rate).
struct LiquidEnergy {
  double kinetic = 0, potential = 0, dissipation_rate = 0;
};

class TankLiquid {
 public:
  // The liquid at relative rest with a plane free surface normal to the effective gravity of `initial` at
  // the tank centre, enclosing spec.fill_fraction of the tank's open volume.
  TankLiquid(const TankLiquidSpec& spec, const Vec3& centre, const slosh::MotionState& initial);

  // Advances the flow to t_end with the container kinematics interpolated linearly from those of the last
  // call to `end`. False on a solver failure (failure()).
  bool advance(double t_end, const slosh::MotionState& end);
  void save() { saved_ = *solver_; }
  // REQUIRES: save() was called.
  void restore() { *solver_ = *saved_; }

  // The rigid-equivalent liquid about O, F4 (mass properties of the current flow state).
  RigidMass rigid_mass() const;
  // The full wall moment about O (pressure + shear) and the remainder R_O for the kinematics `k_used`
  // (angular velocity and acceleration of the assembly, gravity in F4) the flow was advanced with.
  Vec3 wall_moment() const;
  Vec3 remainder_moment(const Vec3& omega, const Vec3& omega_dot, const Vec3& gravity4) const;
  LiquidEnergy energy(const Vec3& omega, const Vec3& gravity4) const;

  const Vec3& centre() const { return centre_; }
  const slosh::SloshSolver& solver() const { return *solver_; }
  double liquid_mass() const { return mass_; }
  std::string failure() const { return failure_; }
  // Sub-steps of the flow solver in the last advance().
  int64_t last_substeps() const { return last_substeps_; }

 private:
  void update();

  TankLiquidSpec spec_;
  Vec3 centre_;
  std::unique_ptr<slosh::SloshSolver> solver_;
  std::optional<slosh::SloshSolver> saved_;
  // Of the current state: mass, centre (tank frame), inertia about the liquid's centre, wall resultants.
  double mass_ = 0;
  Vec3 c_ = Vec3::Zero();
  Mat3 i_g_ = Mat3::Zero();
  Vec3 force_ = Vec3::Zero(), moment_ = Vec3::Zero();
  int64_t last_substeps_ = 0;
  std::string failure_;
};

}  // namespace fsdyn::couple
