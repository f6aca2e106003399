// The pendulum-model rigs that the rig with CFD tanks (docs/rig_cfd.md) is checked against, and the way back
// from the seed's SATELL inputs (docs/reference/rigid-pendulum.md 3) to a dry structure for the CFD tanks.
//  - pendulum_rig: the dry structure plus, per tank, the equivalent pendulum of the half-full (any fill)
//    sphere and its non-slosh mass at the tank centre (docs/reference/rigid-pendulum.md 2.7;
//    solvers/rig/pendulum_analogy.h: lambda1 = omega_1^2 a / g = 1.5602, m_p = 0.580 m_liquid at half fill).
//  - frozen_rig: the dry structure plus the liquid held rigid with given mass properties, as the upper
//    assembly of a rig::RigParams whose pendulums are negligible (m_p = 1e-9 of the assembly): the frozen limit.
//  - dry_rig_from_seed: removes the two non-slosh masses of the analogy from a seed upper assembly (which,
//    per docs/reference/rigid-pendulum.md 3.4, includes them), so that the CFD liquid replaces both the
//    pendulums and the non-slosh masses.
// Pure functions.
#pragma once

#include "solvers/couple/rig_cfd.h"
#include "solvers/rig/pendulum_analogy.h"
#include "solvers/rig/rig_params.h"

namespace fsdyn::couple {

// The analogy's tank of a CFD rig. REQUIRES: a sphere tank.
rig::SphericalTank analogy_tank(const RigCfdParams& p);

rig::RigParams pendulum_rig(const RigCfdParams& p);

// `liquid`: both tanks' rigid liquid about O (F4). Its centre must lie on z4 and its inertia about O be
// diagonal (the symmetric tanks of the seed rig) within `tolerance` (relative): returns false otherwise.
bool frozen_rig(const RigCfdParams& p, const RigidMass& liquid, rig::RigParams* out, double tolerance = 1e-6);

// The CFD rig of a seed rig: wet.upper_* include the two non-slosh masses at the hinges; the pendulums are
// replaced by `tank`'s liquid (a sphere). Spin, gravity, joint damping, initial lambda copied.
RigCfdParams dry_rig_from_seed(const rig::RigParams& wet, const TankLiquidSpec& tank);

}  // namespace fsdyn::couple
