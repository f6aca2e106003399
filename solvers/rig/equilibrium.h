// The rig's relative equilibrium under steady spin (docs/reference/rigid-pendulum.md section 1.6): lambda1 =
// lambda2 = 0, phi1 = phi2 = 0, theta1 = -delta, theta2 = +delta, with the droop angle delta (from the
// downward vertical) solving
//     g tan(delta) = Omega^2 (r + l sin(delta)),   delta in [0, pi/2]   (delta = pi/2 when g = 0).
// Pure functions, thread-safe.
#pragma once

#include "solvers/rig/rig_model.h"
#include "solvers/rig/rig_params.h"

namespace fsdyn::rig {

// delta for hinge radius r, pendulum length l, spin rate omega, gravity g (all >= 0 except omega, whose sign
// does not matter). Solved by safeguarded Newton on f(d) = g sin d - Omega^2 (r + l sin d) cos d to ~1e-15.
double droop_angle(double r, double l, double omega, double g);

// Full coordinate vector of the relative equilibrium at spin angle psi.
Vec7 equilibrium_coordinates(const RigParams& p, double omega, double psi = 0);

// Upper-assembly CG height p that puts the composite mass centre at the joint with the pendulums at their
// relative equilibrium under gravity g_balance (spec 3.6: p = -2 m_p z_p / m_u, z_p = cg - l cos delta).
// The seed balances the rig in 1 g; zero-g runs reuse the same p.
double balanced_cg_height(const RigParams& p, double omega, double g_balance);

// Composite inertias about O in F4 at the relative equilibrium for gravity g (spec 3.6 formulas, valid for
// any p): I_x = I_xx + m_u p^2 + 2 m_p z_p^2, I_y = I_yy + m_u p^2 + 2 m_p (z_p^2 + x_p^2),
// I_z = I_zz + 2 m_p x_p^2, with x_p = r + l sin delta, z_p = cg - l cos delta.
Vec3 steady_composite_inertia(const RigParams& p, double omega, double g);

}  // namespace fsdyn::rig
