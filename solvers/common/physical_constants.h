// Physical constants and reference fluid properties, one named value per meaning, in SI. Every default of a
// solver parameter struct that is a physical value takes it from here (docs/design.md "Defaults and
// constants"); a case that needs another value (a seed case's rounded 9.81 m/s^2) sets its spec field.
#pragma once

namespace fsdyn {

// Standard gravity g_n (CGPM 1901; ISO 80000-3), m/s^2. The default of every solver's gravity.
inline constexpr double kStandardGravity = 9.80665;

// The rounded gravity that the seed papers' cases use, m/s^2 (docs/reference/flexible-rig.md,
// docs/reference/sloshing-cfd.md). Only their case files and the seed builders set it, by name.
inline constexpr double kSeedGravity = 9.81;

// Standard gravity in US customary units, ft/s^2 (g_n / 0.3048 = 32.1740...), as the seed rig's tables use it
// (docs/reference/rigid-pendulum.md section 0).
inline constexpr double kStandardGravityUs = 32.174;

// Water near 20 degC: density kg/m^3 and dynamic viscosity Pa s (the default liquid of the sloshing solver).
inline constexpr double kWaterDensity = 998;
inline constexpr double kWaterViscosity = 1.0e-3;

// Air near 20 degC at 1 atm: density kg/m^3 and dynamic viscosity Pa s (the default gas).
inline constexpr double kAirDensity = 1.2;
inline constexpr double kAirViscosity = 1.8e-5;

}  // namespace fsdyn
