// RigParams is the plain input of the rigid spinning-rig solver: the seed's SATELL model of a driven lower
// shaft, a Hooke joint, an upper assembly and two two-degree-of-freedom pendulums standing in for the liquid
// (docs/reference/rigid-pendulum.md sections 1-3). All quantities are in one consistent unit system: SI inside
// the service (kg, m, s, kg m^2, N m s/rad); the model itself is unit-agnostic, so the seed's US customary
// values (slug, ft, slug ft^2, ft lbf s/rad) run unchanged when passed raw (test K8).
//
// Coordinates (spec 1.4): q = (psi, lambda1, lambda2, theta1, phi1, theta2, phi2).
#pragma once

#include <array>
#include <limits>

#include "solvers/common/field_violations.h"

namespace fsdyn::rig {

inline constexpr int kNumCoords = 7;  // psi, lambda1, lambda2, theta1, phi1, theta2, phi2
enum Coord { kPsi = 0, kLambda1, kLambda2, kTheta1, kPhi1, kTheta2, kPhi2 };

// Spin of the lower shaft: Omega(t) = rate + (ramp_to - rate) * ramp(t / ramp_time)
//                                     + modulation_amplitude * sin(modulation_frequency * t),
// with the smooth spin-up ramp(s) = s - sin(2 pi s) / (2 pi) for s in [0, 1], 1 after (the profile of Kane,
// Ryan & Banerjee 1987, zero spin acceleration at both ends). ramp_time = 0 means no ramp.
// In free-spin mode the shaft is not driven: Omega(0) = rate and psi obeys its own equation.
struct SpinProfile {
  double rate = 0;                  // rad/s, Omega at t = 0
  double ramp_to = 0;               // rad/s, final rate of the ramp (used when ramp_time > 0)
  double ramp_time = 0;             // s
  double modulation_amplitude = 0;  // rad/s
  double modulation_frequency = 0;  // rad/s
  bool free_spin = false;           // psi free (no motor), spec P7
};

// Linear viscous damping F_r = -c_r qdot_r per coordinate (spec 2.6), torque per unit rate.
struct Damping {
  std::array<double, kNumCoords> c{};  // indexed by Coord
};

enum class CollarAction { kRecord, kStop };

struct RigParams {
  // Upper assembly (rig structure + non-slosh liquid, no pendulum masses), spec 1.1 and 3.3.
  double upper_mass = 0;   // m_u
  double i_xx = 0, i_yy = 0, i_zz = 0;  // principal inertias about its own CG along x4, y4, z4
  double cg_height = 0;    // p: CG above the joint along z4
  double shaft_inertia = 0;  // A_zz of the lower shaft (enters only the motor torque and free spin)
  // Pendulums (one per tank, spec 1.5): hinge at (+-r, 0, cg) in F4.
  double hinge_radius = 0;   // r
  double hinge_height = 0;   // cg (negative: below the joint)
  double pendulum_mass = 0;  // m_p
  double pendulum_length = 0;  // l
  double tank_radius = 0;    // a, optional (0 = unknown): when set, l < a is required
  Damping damping;
  SpinProfile spin;
  double gravity = 0;  // g >= 0 along -z1
  // Use the seed's printed Eq. 18 potential, which lacks the m_p g l c1 s2 (s phi1 + s phi2) term (spec 2.4,
  // ambiguity 1). Only for reproducing the seed; the default is the potential from positions.
  bool seed_printed_potential = false;

  // Initial state. lambda absolute; pendulum angles are offsets from the relative equilibrium
  // (theta1 = -delta + d_theta1, theta2 = +delta + d_theta2, phi = d_phi) unless absolute_pendulum_angles.
  double lambda1 = 0, lambda2 = 0, d_theta1 = 0, d_phi1 = 0, d_theta2 = 0, d_phi2 = 0;
  bool absolute_pendulum_angles = false;
  std::array<double, kNumCoords> rates{};  // initial coordinate rates; rates[kPsi] is ignored (spin.rate)

  // Integration and output.
  double rtol = 1e-10, atol = 1e-12;
  double max_step = 0;     // s, 0 = unlimited
  double sample_rate = 100;  // Hz
  double end_time = 10;    // s
  double collar_limit = 0.2;  // rad, |lambda1| or |lambda2| at this value is collar contact
  CollarAction collar_action = CollarAction::kRecord;
};

// Every rule violated by p, paths named by the RigSpec proto field names (docs/rig.md "Validation").
void validate(const RigParams& p, FieldViolations& out);

// Spin rate, acceleration and angle of the driven shaft at time t (SpinProfile comment).
double spin_rate(const SpinProfile& s, double t);
double spin_acceleration(const SpinProfile& s, double t);
double spin_angle(const SpinProfile& s, double t);

}  // namespace fsdyn::rig
