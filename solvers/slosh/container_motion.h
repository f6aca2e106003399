// ContainerMotion gives the kinematics of the container frame that the flow is computed in
// (docs/reference/sloshing-cfd.md 1.1, 1.2 and 8.2 item 1): angular velocity Omega(t) and its rate, the
// acceleration a_c(t) of the reference point, the gravity vector g_c(t), all in container components, and
// the point of the rotation axis. The inertial body acceleration at container position x, relative velocity
// v, is (spec 1.2, "what a fixed-grid code evaluates")
//
//     b = g_c - a_c - dOmega/dt x r - Omega x (Omega x r) - 2 Omega x v,   r = x - axis_point.
//
// Three rotation models: none (pure translation, e.g. the broken dam and the oscillating tank), a spin about
// a fixed axis through axis_point with a prescribed rate profile (analytic ramp, sinusoid or smoothed table),
// and Z-Y-X Euler-angle histories phi_1..3(t) of spec 1.1 (T = Rz(phi3) Ry(phi2) Rx(phi1), g_c = T^T g_0).
// Immutable after construction; thread-safe.
#pragma once

#include <array>

#include "solvers/common/physical_constants.h"
#include "solvers/slosh/plic.h"
#include "solvers/slosh/scalar_profile.h"

namespace fsdyn::slosh {

struct MotionState {
  Vec3 omega{0, 0, 0};       // rad/s
  Vec3 omega_dot{0, 0, 0};   // rad/s^2
  Vec3 accel{0, 0, 0};       // a_c, m/s^2, acceleration of axis_point (of the container for translation)
  Vec3 gravity{0, 0, 0};     // g_c, m/s^2
  Vec3 axis_point{0, 0, 0};  // m, container frame
};

struct MotionSpec {
  enum class Rotation { kNone, kSpin, kEuler };
  Vec3 gravity{0, -kStandardGravity, 0};  // g_0 in inertial axes (equal to container axes at t = 0)
  // Translational acceleration of the container (kNone) or of the axis point, container components.
  std::array<ScalarProfile, 3> acceleration{};
  Rotation rotation = Rotation::kNone;
  Vec3 axis_point{0, 0, 0};    // a point of the spin axis / the origin O of the Euler rotations
  Vec3 spin_axis{0, 0, 1};     // kSpin: unit direction
  ScalarProfile spin_rate{};   // kSpin: Omega(t), rad/s
  std::array<ScalarProfile, 3> euler{};  // kEuler: phi_1, phi_2, phi_3 (rad)
};

class ContainerMotion {
 public:
  explicit ContainerMotion(MotionSpec spec);
  MotionState at(double t) const;
  const MotionSpec& spec() const { return spec_; }

 private:
  MotionSpec spec_;
};

// Vector helpers used by the solver and its tests.
inline Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
inline double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

// b = g_c - a_c - dOmega x r - Omega x (Omega x r) - 2 Omega x v (spec 1.2).
Vec3 body_acceleration(const MotionState& s, const Vec3& x, const Vec3& v);

// Potential of the gradient part of b (gravity, a_c and centrifugal; spec 8.2 item 5):
// Phi = -(g_c - a_c) . (x - x_ref) - |Omega x r|^2 / 2, so that g_c - a_c - Omega x (Omega x r) = -grad Phi.
double body_potential(const MotionState& s, const Vec3& x, const Vec3& x_ref);

// The Euler-angle rotation T (spec 1.1), row-major, and the body rates Omega of spec 1.1 from phi, dphi.
std::array<double, 9> euler_matrix(const Vec3& phi);
Vec3 euler_body_rates(const Vec3& phi, const Vec3& dphi);

}  // namespace fsdyn::slosh
