// SwimParams is the complete input of one swimming-beam run (docs/reference/swimming-beam.md,
// sections 4-8), in SI units, with the paper's common values (8.1) and case i) as defaults.
// validate() names every violation by the field path of fsdyn.v1.SwimSpec (proto/fsdyn/v1/swim.proto).
// Invariants: none (a plain aggregate; validate before use). Thread safety: plain value.
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "solvers/common/field_violations.h"
#include "solvers/swim/stored_energy.h"

namespace fsdyn::swim {

// Bending stiffness EI(s), sampled at the joints s_j = j dl (spec 10.8).
struct StiffnessProfile {
  enum class Kind { kUniform, kTwoPiece, kLinear, kPerJoint };
  Kind kind = Kind::kUniform;
  double ei = 5.0;          // [N m^2] uniform value
  double ei_head = 5.0;     // [N m^2] two-piece: s_j < split * l; linear: value at s = 0
  double ei_tail = 5.0;     // [N m^2] two-piece: s_j > split * l; linear: value at s = l
  double split = 0.5;       // [1] two-piece split point as a fraction of l, in (0, 1)
  std::vector<double> per_joint;  // [N m^2] per-joint values, N - 1 entries
};

// Joint torques tau_j(t) = A cos(f t - k s_j / l) (spec 7.6), internal couples at the joints.
struct TorqueLaw {
  double amplitude = 1.0;                    // A [N m]
  double frequency = 6.283185307179586;      // f [rad/s]
  double wave_number = 6.283185307179586;    // k [rad] (per body length)
  std::vector<bool> joint_mask;              // loaded joints (N - 1 entries); empty: all joints
  double switch_off_time = std::numeric_limits<double>::infinity();  // [s] A = 0 once t_{n+1/2} > this
};

struct SwimParams {
  // Beam (spec 4, 8.1).
  double length = 1.0;               // l [m]
  int elements = 9;                  // N, [2, 200]
  double mass_per_length = 0.31;     // (rho A) [kg/m]
  double rotary_inertia_per_length = 7.8e-5;  // (rho I1) [kg m] (10.3)
  bool consistent_rotary_inertia = false;     // add (rho A) dl^3 / 12 to J_k (4.5 option)
  StiffnessProfile stiffness;
  // Fluid and outline (spec 5, 6).
  double fluid_density = 10.0;       // rho_f [kg/m^3]; 0 switches the fluid off
  double half_thickness = 0.1;       // h0 [m] of the ellipse-taper outline (6.1)
  int panels_per_element = 4;        // 2m panels per element, even, [2, 64]
  std::vector<double> outline_s;     // user outline: stations s / l in [0, 1], increasing (optional)
  std::vector<double> outline_half_width;  // user outline: half-width [m] at those stations
  bool flux_balance = true;          // spec 6.4
  // Loads and start (spec 7.6, 7.7).
  TorqueLaw torque;
  double v0_x = 0.0;                 // [m/s] initial velocity of every element
  double v0_y = 0.0;                 // [m/s] at s = 0
  double v0_y_slope = 0.0;           // [1/s] v_y(s) = v0_y + slope * s (least-squares projected, 7.7)
  // Time integration (spec 7).
  LagrangianVariant variant = LagrangianVariant::kPaper;
  double time_step = 0.01;           // dt [s]
  double end_time = 120.0;           // [s]
  double newton_tolerance = 1e-12;   // max|R| [N m s], spec 7.5
  int newton_max_iterations = 25;
  int output_every = 10;             // record every n-th step (>= 1)
  double instability_threshold = 0.01;  // [1] tip deviation / l for the onset time (10.12)
};

// Appends every violation of p to out, with paths of fsdyn.v1.SwimSpec.
void validate(const SwimParams& p, FieldViolations& out);

// EI_j at the N - 1 joints. Requires: p valid.
std::vector<double> joint_stiffness(const SwimParams& p);
// Whether joint j is loaded. Requires: p valid.
bool joint_loaded(const SwimParams& p, int j);

}  // namespace fsdyn::swim
