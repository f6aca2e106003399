// Elementary rotations, skew matrices and small vector helpers shared by the rigid and flexible multibody
// solvers. Conventions: right-handed frames; R maps components in the rotated (child) frame to the parent
// frame, x_parent = R x_child (the [A_ij] convention of docs/reference/rigid-pendulum.md section 1.3).
// Header-only and allocation-free; every function is pure and thread-safe.
#pragma once

#include <cmath>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace fsdyn {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

// Rotation by angle a (rad) about the x, y or z axis of the parent frame.
inline Mat3 rot_x(double a) {
  const double c = std::cos(a), s = std::sin(a);
  Mat3 r;
  r << 1, 0, 0, 0, c, -s, 0, s, c;
  return r;
}
inline Mat3 rot_y(double a) {
  const double c = std::cos(a), s = std::sin(a);
  Mat3 r;
  r << c, 0, s, 0, 1, 0, -s, 0, c;
  return r;
}
inline Mat3 rot_z(double a) {
  const double c = std::cos(a), s = std::sin(a);
  Mat3 r;
  r << c, -s, 0, s, c, 0, 0, 0, 1;
  return r;
}

// Body-fixed z-y-x sequence R = Rz(a) Ry(b) Rx(c) (yaw a, then pitch b about the new y, then roll c about the
// new x). This is the rig's R14 = Rz(psi) Ry(lambda1) Rx(lambda2), spec section 1.3.
inline Mat3 rot_zyx(double a, double b, double c) { return rot_z(a) * rot_y(b) * rot_x(c); }

// Skew-symmetric matrix with skew(w) v = w x v.
inline Mat3 skew(const Vec3& w) {
  Mat3 s;
  s << 0, -w.z(), w.y(), w.z(), 0, -w.x(), -w.y(), w.x(), 0;
  return s;
}

// Inverse of skew for a matrix that is skew-symmetric up to round-off: the axial vector of (S - S^T)/2.
inline Vec3 unskew(const Mat3& s) {
  return Vec3(0.5 * (s(2, 1) - s(1, 2)), 0.5 * (s(0, 2) - s(2, 0)), 0.5 * (s(1, 0) - s(0, 1)));
}

// Angle between two unit vectors, accurate also for nearly parallel vectors (atan2 of |a x b| and a.b).
inline double angle_between(const Vec3& a, const Vec3& b) { return std::atan2(a.cross(b).norm(), a.dot(b)); }

// Largest deviation of R^T R from the identity (orthonormality check).
inline double orthonormality_error(const Mat3& r) { return (r.transpose() * r - Mat3::Identity()).cwiseAbs().maxCoeff(); }

}  // namespace fsdyn
