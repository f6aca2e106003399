// First antisymmetric slosh mode of liquid in a spherical tank at rest under gravity, for any fill fraction:
// the equivalent pendulum's frequency parameter omega_1^2 a / g and slosh-mass fraction (the table the spec's
// section 2.7 asks for, computed rather than read from Sumner's curves).
//
// Method: Rayleigh-Ritz on the linear sloshing eigenproblem of an ideal liquid (e.g. Ibrahim, "Liquid
// Sloshing Dynamics", 2005, ch. 2): find phi with int_V grad phi . grad psi dV = lambda int_S phi psi dS for
// all psi, lambda = omega^2 / g, S the flat free surface; the wall condition d phi / dn = 0 is natural. Trial
// functions phi = rho^(2b+1) P_a(z) cos(theta) (the m = 1 azimuthal family, regular on the axis), integrals by
// Gauss-Legendre quadrature on the liquid cap (a square-root substitution removes the bottom's endpoint
// singularity). Slosh mass of the mode (lateral excitation): m_1 = rho_liquid lambda (int_S x phi dS)^2 /
// int_S phi^2 dS, which reproduces the upright cylinder's classic 2 tanh(xi h / R) / (xi (xi^2 - 1) h / R).
//
// Checked against tests/validation/data/README.md (half-full sphere: 1.5602 and 0.580, Budiansky 1960,
// McIver 1989) and the shallow limit omega^2 a / g -> 1, mass fraction -> 1 (liquid at the bottom of a bowl
// of radius a moves like a pendulum of length a). Pure function; thread-safe.
#pragma once

namespace fsdyn::rig {

struct SphereSloshMode {
  double frequency_parameter = 0;  // omega_1^2 a / g
  double mass_fraction = 0;        // m_1 / m_liquid
  double surface_height = 0;       // free surface above the centre, in units of a
};

// REQUIRES: 0 < fill_fraction < 1. Converged to < 1e-5 up to fill 0.8 and 3e-4 at 0.95 (basis degree 20 vs 14).
SphereSloshMode sphere_slosh_mode(double fill_fraction);

}  // namespace fsdyn::rig
