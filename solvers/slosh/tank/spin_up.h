// The seed's tank motions as plain parameters (docs/reference/sloshing-cfd.md 1.1, 1.8, 5.2-5.4, 7.4) and their
// translation into the flow solver's ContainerMotion (container_motion.h):
//   capped     solid-body rotation at the final rate under a lid, lid removed at t = 0 (H1, H2, H5, I1);
//              Omega(t) = Omega_f for t >= 0, initial relative velocity 0;
//   impulsive  at rest, the wall jumps to Omega_f at t = 0+ (H4); Omega(t) = Omega_f, initial relative
//              velocity -Omega x r (initial_state.h);
//   ramp       half-cosine ramp Omega = Omega_f (1 - cos(pi (t - t0) / T_r)) / 2 on [t0, t0 + T_r]
//              (spec 7.4 "Ramp for R-I2/I3"); H3's gradual spin-up Omega = 30 (sin theta + 1) rpm,
//              theta = pi (tau / 5 - 1/2), is exactly this ramp with t0 = 0, T_r = 5 / Omega_f;
//   table      rpm(t) samples (a tachometer record), low-pass filtered by a Gaussian of width
//              `smoothing_time` and interpolated by a monotone cubic (spec 8.2 item 1).
// The spin axis is vertical (+z, gravity -z) through the point at arm d on the -x side of the container
// centre: axis_point = (-d, 0, 0), so the container centre moves on a circle of radius d (orbital spin-up);
// d = 0 spins the tank about its own axis. Optional nutation adds Euler-angle histories (spec 1.1, Z-Y-X):
// phi_3(t) = the spin angle int Omega dt about the vertical, phi_2 and phi_1 sinusoidal nodding/rocking.
//
// Invariants: none beyond validate(). Thread safety: plain values and pure functions.
#pragma once

#include <string>
#include <vector>

#include "solvers/common/field_violations.h"
#include "solvers/common/physical_constants.h"
#include "solvers/slosh/container_motion.h"

namespace fsdyn::slosh {

struct SpinUpSpec {
  enum class Kind { kCapped, kImpulsive, kRamp, kTable };
  Kind kind = Kind::kCapped;
  double final_rpm = 60;          // [rpm] Omega_f, [0, 6000] (0: no rotation); kTable: unused (the table gives rpm(t))
  double arm = 0;                 // [m] spin axis to container centre, 0 or >= the tank's radius
  double ramp_start = 0;          // [s] kRamp: t0 >= 0
  double ramp_duration = 1.5;     // [s] kRamp: T_r > 0 (spec 7.4 default 1.5 s)
  std::vector<double> table_time; // [s] kTable: strictly increasing, >= 2 samples
  std::vector<double> table_rpm;  // [rpm] kTable: finite, >= 0, same size as table_time
  double smoothing_time = 0;      // [s] kTable: Gaussian low-pass width, >= 0 (0: no filtering)
  // Nutation (optional): sinusoidal Euler angles phi_1 (roll about x), phi_2 (pitch about y).
  double roll_amplitude_deg = 0, roll_frequency_hz = 0, roll_phase_deg = 0;    // [deg], [Hz] >= 0, [deg]
  double pitch_amplitude_deg = 0, pitch_frequency_hz = 0, pitch_phase_deg = 0;
  double gravity = kStandardGravity;  // [m/s^2] >= 0, along -z
};

// Appends every violation (paths relative to the SpinUpMotion message; tank_radius 0 skips the arm rule).
void validate_spin_up(const SpinUpSpec& spec, double tank_radius, FieldViolations& out);

// Omega(t) in rad/s. Requires: a valid spec.
ScalarProfile spin_rate_profile(const SpinUpSpec& spec);
// The final (steady) rate in rad/s: Omega_f, or the table's last smoothed value.
double final_spin_rate(const SpinUpSpec& spec);
bool has_nutation(const SpinUpSpec& spec);
// The ContainerMotion spec: kSpin about +z through (-d, 0, 0); with nutation, kEuler with
// phi_3 = int Omega dt sampled on [0, end_time] (monotone cubic table, 4000 samples) and sinusoidal
// phi_1, phi_2. Requires: a valid spec, end_time > 0.
MotionSpec spin_up_motion(const SpinUpSpec& spec, double end_time);

// The table after the Gaussian low-pass (exposed for tests): rpm at the table times.
std::vector<double> smoothed_rpm(const SpinUpSpec& spec);

}  // namespace fsdyn::slosh
