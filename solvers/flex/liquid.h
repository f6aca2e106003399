// A LiquidModel is what the structure sees of the liquid in one tank (docs/reference/flexible-rig.md 5.1-5.3):
// tank kinematics go out after every step; the liquid answers, at the start of the next step (one-step lag,
// spec 5.2), with its mass properties (mass, mass centre, inertia: the seed's mass-property coupling) and/or a
// wall force and moment (the recommended production coupling, spec 5.3). A sloshing adapter implements the
// same interface. Two implementations live here: FrozenLiquid (rigid mass, spec 5.5 (a)) and PendulumLiquid
// (a spherical pendulum analogue in the tank plus a frozen remainder, spec 5.5 (c)).
// All vectors are o-frame components; "tank centre" is the tank body's reference centre.
// Invariants: state() is valid after construction. Thread safety: one instance per run.
#pragma once

#include <memory>
#include <string>

#include "solvers/flex/flex_model.h"

namespace fsdyn::flex {

struct TankKinematics {
  double time = 0;                           // [s]
  Vec3 position = Vec3::Zero();              // [m] tank centre r = r0 + S eta
  Vec3 velocity = Vec3::Zero();              // [m/s] relative to o
  Vec3 acceleration = Vec3::Zero();          // [m/s^2] relative to o
  Vec3 absolute_acceleration = Vec3::Zero(); // [m/s^2] inertial acceleration, o components
  Vec3 rotation = Vec3::Zero();              // [rad] small rotation of the tank relative to o
  Vec3 omega = Vec3::Zero();                 // [rad/s] angular velocity of o
  Vec3 omega_dot = Vec3::Zero();             // [rad/s^2]
  Vec3 gravity = Vec3::Zero();               // [m/s^2] gravity vector, o components
  double spin_angle = 0, spin_rate = 0, spin_accel = 0;  // lambda3 and derivatives
};

struct LiquidState {
  double mass = 0;                    // [kg] moving with the tank as a rigid body
  Vec3 centre = Vec3::Zero();         // [m] its mass centre relative to the tank centre
  Mat3 inertia = Mat3::Zero();        // [kg m^2] about the tank centre
  Vec3 wall_force = Vec3::Zero();     // [N] further load on the tank walls
  Vec3 wall_moment = Vec3::Zero();    // [N m] about the tank centre
};

class LiquidModel {
 public:
  virtual ~LiquidModel() = default;
  virtual LiquidState state() const = 0;
  // Advances the liquid over dt with the tank motion at the end of the step.
  virtual void advance(const TankKinematics& k, double dt) = 0;
  // Extra scalar outputs (name suffix, value), e.g. the pendulum angle.
  virtual std::vector<std::pair<std::string, double>> outputs() const { return {}; }
  // Mass, centre and inertia of all the liquid in the tank, whatever the coupling mode (a traction-coupled
  // model reports mass 0 in state() and its weight in wall_force). Used for the static preload.
  virtual LiquidState mass_properties() const { return state(); }
  // Empty while the model is healthy; otherwise why it failed (the run then ends SOLVER_DIVERGED).
  virtual std::string failure() const { return {}; }
};

class FrozenLiquid final : public LiquidModel {
 public:
  explicit FrozenLiquid(LiquidState s) : s_(s) {}
  LiquidState state() const override { return s_; }
  void advance(const TankKinematics&, double) override {}

 private:
  LiquidState s_;
};

// Spherical pendulum: bob of mass m at distance l from a pivot fixed in the tank, massless rod, viscous
// damping c = 2 zeta sqrt(g/l) on the relative velocity. Bob equation in o (relative position rho):
//   rho'' = P_t [g_o - a_P - w' x rho - w x (w x rho) - 2 w x rho' - c rho'] - |rho'|^2 rho / l^2,
// P_t the projection normal to rho; the rod force on the tank is -m (a_bob - g_o) (spec 5.5 (c)).
struct PendulumParameters {
  double mass = 0.517;          // [kg] App. A analogue [X]
  double length = 0.04953;      // [m] 0.1625 ft
  Vec3 pivot = Vec3::Zero();    // [m] pivot relative to the tank centre
  double damping_ratio = 0.0;   // [-]
};

class PendulumLiquid final : public LiquidModel {
 public:
  // `fixed` is the frozen remainder of the liquid (may be empty). The bob starts hanging along -b.
  PendulumLiquid(PendulumParameters p, LiquidState fixed, const Vec3& gravity_o);
  LiquidState state() const override;
  void advance(const TankKinematics& k, double dt) override;
  std::vector<std::pair<std::string, double>> outputs() const override;

 private:
  Vec3 rhs(const TankKinematics& k, const Vec3& rho, const Vec3& rhod) const;
  PendulumParameters p_;
  LiquidState fixed_;
  Vec3 rho_, rhod_;
  Vec3 rod_force_on_tank_ = Vec3::Zero();
  Vec3 down_;
};

}  // namespace fsdyn::flex
