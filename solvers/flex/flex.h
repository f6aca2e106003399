// The flexible spinning rig solver's public API (specs/seed-flexible-rig.md; issue 4): a FlexParams case
// (model, tanks and liquid, spin profile, loads, integrator, outputs) is validated into FieldViolations and
// run into a SolverContext, either as a time integration or as a modal analysis about a steady spin.
// Channels of a time run: t-rows of lambda1..3 [rad] and rates, motor_torque [N m], energies [J],
// spin_momentum [N m s], <tank>.radial/.tangential/.vertical [m] tank-centre displacements, <beam>.tip_v/.tip_w
// [m] own-axes tip deflections, liquid outputs. A modal run records one row per mode (t = mode index).
// Invariants: none. Thread safety: run() uses only its arguments; concurrent runs are independent.
#pragma once

#include <string>
#include <vector>

#include "solvers/common/solver_context.h"
#include "solvers/flex/flex_model.h"
#include "solvers/flex/integrator.h"
#include "solvers/flex/liquid.h"
#include "solvers/flex/spin_profile.h"

namespace fsdyn::flex {

enum class LiquidKind { kNone, kFrozen, kPendulum };

struct TankSpec {
  std::string body;                      // a rigid body of the model: the tank, centre = its reference centre
  LiquidKind liquid = LiquidKind::kNone;
  double liquid_mass = 0;                // [kg] frozen part (all of it for kFrozen)
  Vec3 liquid_centre = Vec3::Zero();     // [m] relative to the tank centre
  Mat3 liquid_inertia = Mat3::Zero();    // [kg m^2] about the tank centre
  PendulumParameters pendulum;           // kPendulum only
};

struct ImpulseSpec {
  std::string body;                  // rigid body receiving it
  Vec3 impulse = Vec3::Zero();       // [N s] inertial components (e3 up)
  Vec3 offset = Vec3::Zero();        // [m] application point relative to the body centre (o axes)
  double time = 0;                   // [s] start
  double duration = 0;               // [s] rectangular pulse length; 0 = one time step (spec 7 item 10)
};

struct ModalOptions {
  double spin_rate = 0;   // [rad/s] steady spin about which to linearise
  int modes = 12;         // [-] number of lowest modes reported
};

struct FlexParams {
  enum class Analysis { kTime, kModal };
  Analysis analysis = Analysis::kTime;
  FlexModel model;
  std::vector<TankSpec> tanks;
  SpinProfile spin;
  bool collar = false;          // lambda1 = lambda2 = 0 driven (spec 1.1, 2.3 tests)
  bool free_spin = false;       // lambda3 free (no motor) instead of following the profile
  double initial_lambda1 = 0, initial_lambda2 = 0;          // [rad]
  double initial_lambda1_rate = 0, initial_lambda2_rate = 0;  // [rad/s]
  std::vector<ImpulseSpec> impulses;
  IntegratorOptions integrator;
  double end_time = 3.0;        // [s]
  double output_interval = 0;   // [s] 0 = every step
  ModalOptions modal;
};

// Largest omega dt the explicit rigid phase is allowed (4x below the central-difference limit 2, spec 3.8).
inline constexpr double kMaxExplicitOmegaDt = 0.5;

void validate(const FlexParams& p, FieldViolations& out);

// Requires: validate(p) reported nothing.
SolverOutcome run(const FlexParams& p, SolverContext& ctx);

}  // namespace fsdyn::flex
