// A SloshLiquid is the liquid of one spherical tank of the flexible rig computed by the sloshing solver: the
// coupled FSI mode of docs/reference/flexible-rig.md 5.1-5.4 (acceptance P4), behind flex::LiquidModel.
//
// Container frame: axes parallel to the spinning frame o (the tank's small rotation is neglected), origin at
// the tank centre, z up at rest. The frame turns with o's Omega and its origin has the tank centre's inertial
// acceleration a_T (TankKinematics::absolute_acceleration), so the solver's body acceleration
// (docs/reference/sloshing-cfd.md 1.2) is, with r = x measured from the tank centre (axis_point = 0),
//   $b = g_o - a_T - \dot\Omega \times x - \Omega \times (\Omega \times x) - 2 \Omega \times v.$
// Exchange (spec 5.2): advance(k, dt) steps the flow to the end of the structure's step with the motion
// interpolated linearly from the previous step's kinematics to k, sub-stepping at the flow's stable dt;
// the structure reads state() at the start of its next step (one-step lag). Mass-property mode returns
// mass, centre and inertia about the tank centre (spec 5.1). Traction mode (spec 5.3) applies the wall
// pressure + shear resultant F_w, M_w split for stability: the rigid-equivalent part goes in as mass
// properties (so the structure carries the liquid's inertia implicitly; a lagged full traction load on the
// 0.792 kg tank with 1.17 kg of liquid diverges: the added-mass instability), and the rest as a load:
//   $F = F_w - m (g - a_G),\quad a_G = a_T + \dot\Omega 	imes c + \Omega 	imes (\Omega 	imes c),$
//   $M = M_w - [c 	imes m (g - a_G) - I_G \dot\Omega - \Omega 	imes I_G \Omega]$  (about the tank centre),
// the liquid's momentum relative to the tank that mass-property coupling misses. F_w = m g before the
// first step (liquid at rest).
// Invariants: state() is finite until failure() is non-empty. Thread safety: one instance per run.
#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "solvers/flex/flex.h"
#include "solvers/flex/liquid.h"
#include "solvers/slosh/geometry/tank_shape.h"
#include "solvers/slosh/slosh_solver.h"

namespace fsdyn::couple {

// The container kinematics of the tank frame from the structure's tank kinematics (see the header comment).
slosh::MotionState container_motion(const flex::TankKinematics& k);

class SloshLiquid final : public flex::LiquidModel {
 public:
  // The liquid at rest with a flat surface normal to gravity_o (o components; must be along -z).
  // Requires: spec passes flex::validate's SloshLiquidSpec rules.
  SloshLiquid(const flex::SloshLiquidSpec& spec, const flex::Vec3& gravity_o);

  flex::LiquidState state() const override;
  void advance(const flex::TankKinematics& k, double dt) override;
  // liquid_centre_x/y/z [m] (all coupling modes), flow_substeps [-] of the last step, volume_error [-],
  // h_inboard / h_outboard [-]: free-surface height / R at the wall towards / away from the spin axis
  // (slosh wall_sensor.h, extrapolated to the wall; the photopots 1, 2 of spec 5.4 item 7).
  std::vector<std::pair<std::string, double>> outputs() const override;
  flex::LiquidState mass_properties() const override { return mass_properties_; }
  std::string failure() const override { return failure_; }

  const slosh::SloshSolver& solver() const { return *solver_; }
  // The full wall pressure + shear force [N] and moment [N m] (about the tank centre) of the current state.
  std::pair<flex::Vec3, flex::Vec3> wall_traction() const { return {wall_force_, wall_moment_}; }

 private:
  void update();

  flex::SloshLiquidSpec spec_;
  std::unique_ptr<slosh::SloshSolver> solver_;
  flex::LiquidState mass_properties_;  // of the current flow state
  flex::Vec3 wall_force_, wall_moment_;
  flex::TankKinematics last_;  // the kinematics of the last advance (the rigid-equivalent load)
  slosh::TankShape shape_;
  int64_t last_substeps_ = 0;
  double volume_error_ = 0;
  std::string failure_;
};

// The factory for flex::FlexParams::liquid_factory.
flex::LiquidFactory slosh_liquid_factory();

}  // namespace fsdyn::couple
