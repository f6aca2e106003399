// The flexible spinning rig solver's public API (docs/reference/flexible-rig.md; issue 4): a FlexParams case
// (model, tanks and liquid, spin profile, loads, integrator, outputs) is validated into FieldViolations and
// run into a SolverContext, either as a time integration or as a modal analysis about a steady spin.
// Channels of a time run: t-rows of lambda1..3 [rad] and rates, motor_torque [N m], energies [J],
// spin_momentum [N m s], <tank>.radial/.tangential/.vertical [m] tank-centre displacements, <beam>.tip_v/.tip_w
// [m] own-axes tip deflections, liquid outputs. A modal run records one row per mode (t = mode index).
// Invariants: none. Thread safety: run() uses only its arguments; concurrent runs are independent.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "solvers/common/solver_context.h"
#include "solvers/flex/flex_model.h"
#include "solvers/flex/integrator.h"
#include "solvers/flex/liquid.h"
#include "solvers/flex/spin_profile.h"

namespace fsdyn::flex {

// kSlosh: the liquid computed by the sloshing solver (coupled FSI, spec 5.1-5.4), built by
// FlexParams::liquid_factory (solvers/couple/slosh_liquid.h) so that fsdyn_flex does not depend on it.
enum class LiquidKind { kNone, kFrozen, kPendulum, kSlosh };

// The sloshing liquid of a spherical tank (kSlosh), plain data for the factory. Spec 5.1-5.4.
struct SloshLiquidSpec {
  enum class Coupling {
    kMassProperties,  // the seed's: mass, centre and inertia as a rigid extra body (spec 5.1, 5.2)
    kTraction,        // wall pressure and shear force and moment as a load (spec 5.3, recommended)
  };
  double tank_radius = 0.0762;   // [m] inner radius of the sphere, (0, 10]
  double fill_fraction = 0.5;    // [-] liquid volume / tank volume, (0, 1)
  double density = 1260;         // [kg/m^3] liquid (glycerine, spec 5.4), (0, 1e5]
  double viscosity = 0.819;      // [Pa s] liquid dynamic viscosity, (0, 1e3]: 1260 x 6.5e-4 m^2/s (spec 5.4)
  int cells_per_radius = 8;      // [-] cubic cells of R / cells_per_radius, [4, 64]
  Coupling coupling = Coupling::kMassProperties;
  double cfl = 0.4;              // [-] advective Courant number of the flow solver, (0, 0.5]
};

struct TankSpec;
// Builds the liquid model of a kSlosh tank; gravity_o is the gravity vector in o components at t = 0.
// Returns null with `error` set when it cannot.
using LiquidFactory =
    std::function<std::unique_ptr<LiquidModel>(const TankSpec& tank, const Vec3& gravity_o, std::string& error)>;

struct TankSpec {
  std::string body;                      // a rigid body of the model: the tank, centre = its reference centre
  LiquidKind liquid = LiquidKind::kNone;
  double liquid_mass = 0;                // [kg] frozen part (all of it for kFrozen)
  Vec3 liquid_centre = Vec3::Zero();     // [m] relative to the tank centre
  Mat3 liquid_inertia = Mat3::Zero();    // [kg m^2] about the tank centre
  PendulumParameters pendulum;           // kPendulum only
  SloshLiquidSpec slosh;                 // kSlosh only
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
  // Injection point of the coupled liquid (kSlosh tanks): e.g. couple::slosh_liquid_factory(). Required
  // when a tank is kSlosh; not persisted.
  LiquidFactory liquid_factory;
};

// Largest omega dt the explicit rigid phase is allowed (4x below the central-difference limit 2, spec 3.8).
inline constexpr double kMaxExplicitOmegaDt = 0.5;

void validate(const FlexParams& p, FieldViolations& out);

// Requires: validate(p) reported nothing.
SolverOutcome run(const FlexParams& p, SolverContext& ctx);

}  // namespace fsdyn::flex
