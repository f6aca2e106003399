// A Chain is the planar discrete Kirchhoff beam on its constraint manifold: N rigid elements of length dl
// joined end to end, parametrised by Q = (X, Y, theta_1..theta_N) with (X, Y) the centre of element 1
// (the head element). Spec: docs/reference/swimming-beam.md section 4.6.
//   r_1 = (X, Y),  r_k = r_{k-1} + (dl/2) (d3(theta_{k-1}) + d3(theta_k)),
//   d3 = (cos theta, sin theta),  d1 = e_z x d3 = (-sin theta, cos theta).
// The Kirchhoff joint constraints of 4.2 hold identically for every Q.
// Invariants: n_elements >= 1, dl > 0.
// Thread safety: immutable value type; safe to share.
#pragma once

#include <Eigen/Dense>
#include <vector>

namespace fsdyn::swim {

using Vec2 = Eigen::Vector2d;
using VecX = Eigen::VectorXd;
using MatX = Eigen::MatrixXd;

inline Vec2 d3_of(double theta) { return {std::cos(theta), std::sin(theta)}; }
inline Vec2 d1_of(double theta) { return {-std::sin(theta), std::cos(theta)}; }
// z-component of the planar cross product a x b.
inline double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }
// e_z x a: rotation of a by +90 degrees.
inline Vec2 perp(const Vec2& a) { return {-a.y(), a.x()}; }

class Chain {
 public:
  Chain(int n_elements, double element_length) : n_(n_elements), dl_(element_length) {}

  int n_elements() const { return n_; }
  int n_coords() const { return n_ + 2; }
  double dl() const { return dl_; }
  // Index of theta_k (k = 0..N-1, zero based) in Q.
  static int theta_index(int k) { return 2 + k; }

  // Element centres r_k (4.6).
  std::vector<Vec2> centres(const VecX& q) const;
  // Jacobian dr_k/dQ (2 x (N+2)) of element k (zero based), 4.6: c_kj dl d1(theta_j).
  Eigen::Matrix<double, 2, Eigen::Dynamic> centre_jacobian(const VecX& q, int k) const;
  // Joint positions J_j between elements j and j+1 (j = 0..N-2), head tip and tail tip.
  Vec2 joint(const std::vector<Vec2>& r, const VecX& q, int j) const {
    return r[j] + 0.5 * dl_ * d3_of(q[theta_index(j)]);
  }
  Vec2 head_tip(const std::vector<Vec2>& r, const VecX& q) const { return r[0] - 0.5 * dl_ * d3_of(q[2]); }
  Vec2 tail_tip(const std::vector<Vec2>& r, const VecX& q) const {
    return r[n_ - 1] + 0.5 * dl_ * d3_of(q[theta_index(n_ - 1)]);
  }
  // Relative joint angles psi_j = theta_{j+1} - theta_j (j = 0..N-2).
  VecX joint_angles(const VecX& q) const;
  // Maximum joint-constraint residual |r_k - r_{k-1} - (dl/2)(d3_{k-1} + d3_k)| (4.2), for tests.
  double constraint_residual(const std::vector<Vec2>& r, const VecX& q) const;

 private:
  int n_;
  double dl_;
};

}  // namespace fsdyn::swim
