// Equivalent-pendulum parameters of the liquid in a spherical tank (docs/reference/rigid-pendulum.md 2.7): the
// first antisymmetric slosh mode of the tank at rest under gravity replaced by a pendulum of length
// l = g / omega_1^2 hinged at the tank centre (SATELL's simplification) carrying the slosh mass
// m_p = mu(f) m_liquid; the rest, m_ns = m_liquid - m_p, is a non-slosh point mass at the tank centre.
//
// The mode (omega_1^2 a / g and mu for any fill fraction) is computed by solvers/rig/sphere_slosh.h
// (Rayleigh-Ritz); the half-full values 1.5602 and 0.580 of tests/validation/data/README.md (Budiansky 1960,
// McIver 1989) are its check. Fill fractions outside [0.02, 0.95] are refused (accuracy, and the analogy
// loses meaning for a nearly empty or full tank).
#pragma once

#include "solvers/common/field_violations.h"
#include "solvers/rig/rig_params.h"

namespace fsdyn::rig {

struct SphericalTank {
  double radius = 0;          // a
  double fill_fraction = 0;   // liquid volume / tank volume
  double liquid_density = 0;  // rho
};

struct PendulumAnalogy {
  double pendulum_mass = 0;    // m_p
  double pendulum_length = 0;  // l
  double non_slosh_mass = 0;   // m_ns, at the tank centre
  double liquid_mass = 0;
};

inline constexpr double kMinFillFraction = 0.02, kMaxFillFraction = 0.95;

// Paths relative to the tank message ("radius", "fill_fraction", "liquid_density").
void validate(const SphericalTank& tank, FieldViolations& out);

// REQUIRES: validate(tank) found nothing.
PendulumAnalogy pendulum_analogy(const SphericalTank& tank);

// Puts the analogy into p: sets m_p, l and tank_radius, and adds the two non-slosh masses at the hinges
// (+-r, 0, cg) to the upper assembly (mass, CG height p and inertias about the new CG by the parallel-axis
// theorem), so that p's upper-assembly fields describe the dry structure before the call.
void apply_pendulum_analogy(const SphericalTank& tank, RigParams* p);

}  // namespace fsdyn::rig
