// ParticleOracle: a second, independent formulation of the rig's equations of motion for the cross-check of
// docs/reference/rigid-pendulum.md section 6.6 (the CAMS role). It shares no code with solvers/rig/rig_model.cc:
//  - every body is a set of particles in the inertial frame F1: the upper assembly is replaced by seven point
//    masses with its mass, CG and inertia dyadic (masses mu_k/2 at CG +- d e_k with mu_k d^2 = J_kk, where
//    J = tr(I)/2 1 - I is the second-moment tensor, and the remaining mass at the CG; exact for rigid motion),
//    the pendulums are their point masses;
//  - world positions come from the rotation chain R14 = Rz(psi) Ry(lambda1) Rx(lambda2) of spec 1.3 and the
//    local vectors of spec 1.5, with no angular-velocity formula;
//  - the equations are d'Alembert's: sum_p m_p J_p^T (J_p qdd + rdd0_p) + dV/dq = F, with J_p = dr_p/dq and
//    rdd0_p = sum_jk d^2 r_p / dq_j dq_k qdot_j qdot_k obtained exactly by forward-mode dual numbers (nested
//    once for the second directional derivative).
#pragma once

#include <array>
#include <cmath>
#include <vector>

#include <Eigen/Dense>

#include "solvers/rig/rig_params.h"

namespace fsdyn::rig::test {

// Forward-mode dual number a + b eps, eps^2 = 0; T may itself be a Dual (nested: second derivatives).
template <class T>
struct Dual {
  T a{}, b{};
  Dual() = default;
  Dual(double v) : a(v), b(0) {}  // NOLINT: constants promote implicitly
  Dual(T v, T d) : a(v), b(d) {}
};
template <class T> Dual<T> operator+(Dual<T> x, Dual<T> y) { return {x.a + y.a, x.b + y.b}; }
template <class T> Dual<T> operator-(Dual<T> x, Dual<T> y) { return {x.a - y.a, x.b - y.b}; }
template <class T> Dual<T> operator-(Dual<T> x) { return {-x.a, -x.b}; }
template <class T> Dual<T> operator*(Dual<T> x, Dual<T> y) { return {x.a * y.a, x.a * y.b + x.b * y.a}; }
template <class T> Dual<T> sin(Dual<T> x) { using std::sin, std::cos; return {sin(x.a), cos(x.a) * x.b}; }
template <class T> Dual<T> cos(Dual<T> x) { using std::sin, std::cos; return {cos(x.a), -sin(x.a) * x.b}; }

class ParticleOracle {
 public:
  explicit ParticleOracle(const RigParams& p) : p_(p) {
    // Upper assembly as particles (body coordinates relative to O, in F4).
    const double ixx = p.i_xx, iyy = p.i_yy, izz = p.i_zz, d = 1.0;
    const double jkk[3] = {0.5 * (iyy + izz - ixx), 0.5 * (izz + ixx - iyy), 0.5 * (ixx + iyy - izz)};
    double rest = p.upper_mass;
    for (int k = 0; k < 3; ++k) {
      const double mu = jkk[k] / (d * d);
      for (double sgn : {1.0, -1.0}) {
        std::array<double, 3> s = {0, 0, p.cg_height};
        s[k] += sgn * d;
        body_.push_back({0.5 * mu, s});
      }
      rest -= mu;
    }
    body_.push_back({rest, {0, 0, p.cg_height}});
  }

  // World positions of all particles (upper-assembly particles first, then pendulum 1, pendulum 2).
  template <class T>
  std::vector<std::array<T, 3>> positions(const std::array<T, 7>& q) const {
    using std::sin, std::cos;
    const T cp = cos(q[0]), sp = sin(q[0]), c1 = cos(q[1]), s1 = sin(q[1]), c2 = cos(q[2]), s2 = sin(q[2]);
    // R14 = Rz(psi) Ry(l1) Rx(l2), written as the product of the three elementary matrices.
    auto mul = [](const std::array<std::array<T, 3>, 3>& a, const std::array<std::array<T, 3>, 3>& b) {
      std::array<std::array<T, 3>, 3> c{};
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
          T s(0.0);
          for (int k = 0; k < 3; ++k) s = s + a[i][k] * b[k][j];
          c[i][j] = s;
        }
      return c;
    };
    const T z(0.0), o(1.0);
    const std::array<std::array<T, 3>, 3> rz = {{{cp, -sp, z}, {sp, cp, z}, {z, z, o}}};
    const std::array<std::array<T, 3>, 3> ry = {{{c1, z, s1}, {z, o, z}, {-s1, z, c1}}};
    const std::array<std::array<T, 3>, 3> rx = {{{o, z, z}, {z, c2, -s2}, {z, s2, c2}}};
    const auto r = mul(mul(rz, ry), rx);
    auto apply = [&](const std::array<T, 3>& s) {
      std::array<T, 3> w{};
      for (int i = 0; i < 3; ++i) w[i] = r[i][0] * s[0] + r[i][1] * s[1] + r[i][2] * s[2];
      return w;
    };
    std::vector<std::array<T, 3>> out;
    for (const auto& b : body_) out.push_back(apply({T(b.s[0]), T(b.s[1]), T(b.s[2])}));
    for (int i = 0; i < 2; ++i) {
      const T th = q[3 + 2 * i], ph = q[4 + 2 * i];
      // Pendulum mass at hinge + Ry(theta) Rx(phi) (0, 0, -l).
      const T l(p_.pendulum_length);
      const T ny = sin(ph), nz0 = -cos(ph);  // Rx(phi) (0,0,-1) = (0, sin phi, -cos phi)
      const T nx = sin(th) * nz0, nz = cos(th) * nz0;  // Ry(theta) applied
      const double hx = i == 0 ? p_.hinge_radius : -p_.hinge_radius;
      out.push_back(apply({T(hx) + l * nx, l * ny, T(p_.hinge_height) + l * nz}));
    }
    return out;
  }

  std::vector<double> masses() const {
    std::vector<double> m;
    for (const auto& b : body_) m.push_back(b.m);
    m.push_back(p_.pendulum_mass);
    m.push_back(p_.pendulum_mass);
    return m;
  }

  // M (7x7) and b (7) at (q, qd).
  void evaluate(const std::array<double, 7>& q, const std::array<double, 7>& qd, Eigen::Matrix<double, 7, 7>* mm,
                Eigen::Matrix<double, 7, 1>* bb) const {
    using D = Dual<double>;
    using DD = Dual<D>;
    const std::vector<double> m = masses();
    const std::size_t np = m.size();
    std::vector<Eigen::Matrix<double, 3, 7>> jac(np);
    for (int k = 0; k < 7; ++k) {
      std::array<D, 7> x;
      for (int i = 0; i < 7; ++i) x[i] = D(q[i], i == k ? 1.0 : 0.0);
      const auto r = positions(x);
      for (std::size_t a = 0; a < np; ++a)
        for (int c = 0; c < 3; ++c) jac[a](c, k) = r[a][c].b;
    }
    // Second directional derivative along qd: r(q + e1 qd + e2 qd), coefficient of e1 e2.
    std::array<DD, 7> x2;
    for (int i = 0; i < 7; ++i) x2[i] = DD(D(q[i], qd[i]), D(qd[i], 0.0));
    const auto r2 = positions(x2);
    mm->setZero();
    bb->setZero();
    for (std::size_t a = 0; a < np; ++a) {
      Eigen::Vector3d acc(r2[a][0].b.b, r2[a][1].b.b, r2[a][2].b.b);
      *mm += m[a] * jac[a].transpose() * jac[a];
      *bb += m[a] * jac[a].transpose() * acc;
      *bb += m[a] * p_.gravity * jac[a].row(2).transpose();  // dV/dq, V = g sum m z
    }
    (*mm)(0, 0) += p_.shaft_inertia;
  }

 private:
  struct Particle { double m; std::array<double, 3> s; };
  RigParams p_;
  std::vector<Particle> body_;
};

}  // namespace fsdyn::rig::test
