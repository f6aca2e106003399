#include "solvers/slosh/container_motion.h"

#include <cmath>

namespace fsdyn::slosh {

ContainerMotion::ContainerMotion(MotionSpec spec) : spec_(std::move(spec)) {
  if (spec_.rotation == MotionSpec::Rotation::kSpin) {
    const double n = std::sqrt(dot(spec_.spin_axis, spec_.spin_axis));
    if (n > 0)
      for (double& a : spec_.spin_axis) a /= n;
  }
}

std::array<double, 9> euler_matrix(const Vec3& phi) {
  const double c1 = std::cos(phi[0]), s1 = std::sin(phi[0]), c2 = std::cos(phi[1]), s2 = std::sin(phi[1]),
               c3 = std::cos(phi[2]), s3 = std::sin(phi[2]);
  // Spec 1.1: T = Rz(phi3) Ry(phi2) Rx(phi1).
  return {c2 * c3, s1 * s2 * c3 - c1 * s3, c1 * s2 * c3 + s1 * s3,
          c2 * s3, s1 * s2 * s3 + c1 * c3, c1 * s2 * s3 - s1 * c3,
          -s2,     s1 * c2,                c1 * c2};
}

Vec3 euler_body_rates(const Vec3& phi, const Vec3& dp) {
  const double c1 = std::cos(phi[0]), s1 = std::sin(phi[0]), c2 = std::cos(phi[1]), s2 = std::sin(phi[1]);
  // Spec 1.1, Z-Y-X body rates.
  return {dp[0] - dp[2] * s2, dp[1] * c1 + dp[2] * c2 * s1, -dp[1] * s1 + dp[2] * c2 * c1};
}

MotionState ContainerMotion::at(double t) const {
  MotionState s;
  s.axis_point = spec_.axis_point;
  for (int d = 0; d < 3; ++d) s.accel[d] = spec_.acceleration[d].at(t);
  s.gravity = spec_.gravity;
  switch (spec_.rotation) {
    case MotionSpec::Rotation::kNone: break;
    case MotionSpec::Rotation::kSpin: {
      const Vec3& e = spec_.spin_axis;
      const double w = spec_.spin_rate.at(t), dw = spec_.spin_rate.rate(t);
      for (int d = 0; d < 3; ++d) {
        s.omega[d] = w * e[d];
        s.omega_dot[d] = dw * e[d];
      }
      // The container has turned by theta about e; inertial gravity seen in container axes turns by -theta
      // (Rodrigues' formula).
      const double th = -spec_.spin_rate.integral(t), c = std::cos(th), sn = std::sin(th);
      const Vec3& g = spec_.gravity;
      const Vec3 exg = cross(e, g);
      const double eg = dot(e, g);
      for (int d = 0; d < 3; ++d) s.gravity[d] = g[d] * c + exg[d] * sn + e[d] * eg * (1 - c);
      break;
    }
    case MotionSpec::Rotation::kEuler: {
      Vec3 phi, dphi;
      for (int d = 0; d < 3; ++d) {
        phi[d] = spec_.euler[d].at(t);
        dphi[d] = spec_.euler[d].rate(t);
      }
      s.omega = euler_body_rates(phi, dphi);
      // dOmega/dt from the chain rule: dOmega = dOmega/dphi dphi + dOmega/d(dphi) ddphi, by a central
      // difference in phi along dphi (error O(eps^2)) plus the exact linear part in ddphi.
      Vec3 ddphi;
      for (int d = 0; d < 3; ++d) ddphi[d] = spec_.euler[d].second_rate(t);
      const double eps = 1e-6;
      Vec3 pp, pm;
      for (int d = 0; d < 3; ++d) {
        pp[d] = phi[d] + eps * dphi[d];
        pm[d] = phi[d] - eps * dphi[d];
      }
      const Vec3 wp = euler_body_rates(pp, dphi), wm = euler_body_rates(pm, dphi), wdd = euler_body_rates(phi, ddphi);
      for (int d = 0; d < 3; ++d) s.omega_dot[d] = (wp[d] - wm[d]) / (2 * eps) + wdd[d];
      const auto T = euler_matrix(phi);
      const Vec3& g = spec_.gravity;
      for (int d = 0; d < 3; ++d) s.gravity[d] = T[0 * 3 + d] * g[0] + T[1 * 3 + d] * g[1] + T[2 * 3 + d] * g[2];
      break;
    }
  }
  return s;
}

Vec3 body_acceleration(const MotionState& s, const Vec3& x, const Vec3& v) {
  Vec3 r;
  for (int d = 0; d < 3; ++d) r[d] = x[d] - s.axis_point[d];
  const Vec3 e = cross(s.omega_dot, r), wr = cross(s.omega, r), c = cross(s.omega, wr), co = cross(s.omega, v);
  Vec3 b;
  for (int d = 0; d < 3; ++d) b[d] = s.gravity[d] - s.accel[d] - e[d] - c[d] - 2 * co[d];
  return b;
}

double body_potential(const MotionState& s, const Vec3& x, const Vec3& x_ref) {
  Vec3 r;
  double lin = 0;
  for (int d = 0; d < 3; ++d) {
    r[d] = x[d] - s.axis_point[d];
    lin += (s.gravity[d] - s.accel[d]) * (x[d] - x_ref[d]);
  }
  const Vec3 wr = cross(s.omega, r);
  return -lin - 0.5 * dot(wr, wr);
}

}  // namespace fsdyn::slosh
