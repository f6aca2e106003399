#include "solvers/flex/dynamics.h"

#include <cmath>

#include "solvers/common/rotation.h"

namespace fsdyn::flex {

HookeKinematics HookeKinematics::at(const Eigen::Vector3d& l, const Eigen::Vector3d& ld) {
  const double s1 = std::sin(l(0)), c1 = std::cos(l(0)), s2 = std::sin(l(1)), c2 = std::cos(l(1));
  HookeKinematics k;
  // Columns: lambda1' (pin j'), lambda2' (pin i_o), lambda3' (spin e3), spec 1.4.
  k.n << 0, 1, -s1, c2, 0, c1 * s2, -s2, 0, c1 * c2;
  k.omega = k.n * ld;
  const Vec3 dcol1(0, -s2 * ld(1), -c2 * ld(1));
  const Vec3 dcol3(-c1 * ld(0), -s1 * s2 * ld(0) + c1 * c2 * ld(1), -s1 * c2 * ld(0) - c1 * s2 * ld(1));
  k.alpha0 = dcol1 * ld(0) + dcol3 * ld(2);
  k.b = k.n.col(2);
  k.t = rot_z(l(2)) * rot_y(l(0)) * rot_x(l(1));
  return k;
}

Eigen::MatrixXd geometric_stiffness(const AssembledModel& am, const Vec3& omega, const Vec3& b) {
  Eigen::MatrixXd kg = Eigen::MatrixXd::Zero(am.n, am.n);
  if (!am.geometric_stiffening) return kg;
  const Mat3 w = omega.squaredNorm() * Mat3::Identity() - omega * omega.transpose();
  for (int a = 0; a < 3; ++a) {
    for (int c = 0; c < 3; ++c)
      if (w(a, c) != 0) kg.noalias() += w(a, c) * am.kg_c[3 * a + c];
    if (b(a) != 0) kg.noalias() += b(a) * am.kg_g[a];
  }
  return kg;
}

namespace {

void resize(const AssembledModel& am, Evaluation& out) {
  const int nt = 3 + am.n;
  out.m.setZero(nt, nt);
  out.h.setZero(nt);
  out.c_ee.setZero(am.n, am.n);
  out.k_ee.setZero(am.n, am.n);
}

// Point route for one material point (spec 2.7): M += m L^T L, h += L^T m (a_b + g b), L = [-r~ N, S].
void add_point(const HookeKinematics& k, double g, double mass, const Vec3& r0, const Mat3X& s,
               const Eigen::VectorXd& d, const Eigen::VectorXd& dd, Evaluation& out) {
  const int n = static_cast<int>(d.size());
  const Vec3 r = r0 + s * d, v = s * dd;
  Eigen::Matrix<double, 3, Eigen::Dynamic> l(3, 3 + n);
  l.leftCols(3) = -skew(r) * k.n;
  l.rightCols(n) = s;
  out.m.noalias() += mass * l.transpose() * l;
  const Vec3 ab = k.alpha0.cross(r) + k.omega.cross(k.omega.cross(r)) + 2.0 * k.omega.cross(v);
  out.h.noalias() += l.transpose() * (mass * (ab + g * k.b));
  out.c_ee.noalias() += 2.0 * mass * s.transpose() * skew(k.omega) * s;
}

// Rotary inertia held fixed in o (spec 2.5): W = [N, Psi]; rigid rows N^T (I alpha0 + w x I(w + Psi eta')),
// elastic rows Psi^T I alpha0.
void add_rotor(const HookeKinematics& k, const Mat3& inertia, const Mat3X& psi, const Eigen::VectorXd& dd,
               Evaluation& out) {
  const int n = static_cast<int>(dd.size());
  Eigen::Matrix<double, 3, Eigen::Dynamic> w(3, 3 + n);
  w.leftCols(3) = k.n;
  w.rightCols(n) = psi;
  out.m.noalias() += w.transpose() * inertia * w;
  const Vec3 wc = k.omega + psi * dd;
  out.h.head(3) += k.n.transpose() * (inertia * k.alpha0 + k.omega.cross(inertia * wc));
  out.h.tail(n) += psi.transpose() * (inertia * k.alpha0);
}

// Structural terms, lower shaft, external loads and extra bodies: shared by both paths.
void add_common(const AssembledModel& am, const HookeKinematics& k, const Eigen::VectorXd& d,
                const Eigen::VectorXd& dd, const Inputs& in, Evaluation& out) {
  const int n = am.n;
  out.m(2, 2) += am.lower_shaft_inertia;
  out.k_ee = am.k;
  if (am.geometric_stiffening) out.k_ee += geometric_stiffness(am, k.omega, k.b);
  out.h.tail(n).noalias() += out.k_ee * d;
  if (am.stiffness_damping > 0) {
    out.h.tail(n).noalias() += am.stiffness_damping * (am.k * dd);
    out.c_ee += am.stiffness_damping * am.k;
  }
  out.h.head(3) -= in.rigid_force;
  for (const BodyLoad& ld : in.loads) {
    const FrameMotion& f = am.bodies[ld.body].frame;
    const Mat3X sp = f.translation - skew(ld.offset) * f.rotation;
    const Vec3 r = f.point + ld.offset + sp * d;
    out.h.head(3) -= k.n.transpose() * (r.cross(ld.force) + ld.moment);
    out.h.tail(n) -= sp.transpose() * ld.force + f.rotation.transpose() * ld.moment;
  }
  for (const ExtraBody& e : in.extra) {
    add_point(k, am.gravity, e.mass, e.r0, e.s, d, dd, out);
    add_rotor(k, e.inertia, e.psi, dd, out);
  }
}

}  // namespace

void evaluate_pointwise(const AssembledModel& am, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                        const Inputs& in, Evaluation& out) {
  resize(am, out);
  const auto k = HookeKinematics::at(q.head<3>(), qd.head<3>());
  const Eigen::VectorXd d = q.tail(am.n), dd = qd.tail(am.n);
  for (const auto& p : am.points) add_point(k, am.gravity, p.mass, p.r0, p.s, d, dd, out);
  for (const auto& r : am.rotors) add_rotor(k, r.inertia, r.psi, dd, out);
  add_common(am, k, d, dd, in, out);
}

void evaluate(const AssembledModel& am, const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Inputs& in,
              Evaluation& out) {
  resize(am, out);
  const int n = am.n;
  const auto k = HookeKinematics::at(q.head<3>(), qd.head<3>());
  const Eigen::VectorXd d = q.tail(n), dd = qd.tail(n);
  const Vec3& w = k.omega;
  // pd[3a+b] = P^{ab} d.
  std::array<Eigen::VectorXd, 9> pd;
  for (int i = 0; i < 9; ++i) pd[i].noalias() = am.pab[i] * d;
  // sum m r r^T = r0r0 + C1 + C1^T + Q, C1(:, b) = F_b d, Q_ab = d^T P^{ab} d.
  Mat3 c1, qq, x;
  for (int b = 0; b < 3; ++b) c1.col(b) = am.f_cols[b] * d;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) qq(a, b) = d.dot(pd[3 * a + b]);
  const Mat3 rr = am.r0r0 + c1 + c1.transpose() + qq;
  const Mat3 j = rr.trace() * Mat3::Identity() - rr + am.rotor_inertia;
  // B = B0 + sum m (S d)~ S, row a = sum_bc eps_abc d^T P^{bc}.
  Mat3X bm = am.b0;
  bm.row(0) += (pd[7] - pd[5]).transpose();
  bm.row(1) += (pd[2] - pd[6]).transpose();
  bm.row(2) += (pd[3] - pd[1]).transpose();
  // X = sum m r v^T, v = S eta': X_ab = (F_b eta')_a + d^T P^{ab} eta'.
  for (int b = 0; b < 3; ++b) x.col(b) = am.f_cols[b] * dd;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) x(a, b) += pd[3 * b + a].dot(dd);

  out.m.topLeftCorner<3, 3>() = k.n.transpose() * j * k.n;
  out.m.topRightCorner(3, n) = k.n.transpose() * bm;
  out.m.bottomLeftCorner(n, 3) = out.m.topRightCorner(3, n).transpose();
  out.m.bottomRightCorner(n, n) = am.m_ee;

  const Vec3 c = am.c0 + am.s1 * d;
  const Vec3 hr = j * k.alpha0 + w.cross(j * w) + 2.0 * (w * x.trace() - x.transpose() * w) +
                  w.cross(am.rotor_psi * dd) + am.gravity * c.cross(k.b);
  out.h.head(3) = k.n.transpose() * hr;

  // Elastic rows: sum_ab A_ab (f_ab + P^{ab} d) with A = alpha0~ + w~ w~, Coriolis 2 sum w~_ab P^{ab} eta'.
  const Mat3 wt = skew(w);
  const Mat3 a = skew(k.alpha0) + wt * wt;
  Eigen::VectorXd he = am.rotor_psi.transpose() * k.alpha0 + am.gravity * (am.s1.transpose() * k.b);
  for (int ia = 0; ia < 3; ++ia)
    for (int ib = 0; ib < 3; ++ib) {
      const int i = 3 * ia + ib;
      if (a(ia, ib) != 0) he += a(ia, ib) * (am.fab[i] + pd[i]);
      if (wt(ia, ib) != 0) out.c_ee.noalias() += (2.0 * wt(ia, ib)) * am.pab[i];
    }
  he.noalias() += out.c_ee * dd;
  out.h.tail(n) = he;
  add_common(am, k, d, dd, in, out);
}

Energies energies(const AssembledModel& am, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                  const Inputs& in) {
  Evaluation ev;
  Inputs no_loads;
  no_loads.extra = in.extra;
  evaluate(am, q, qd, no_loads, ev);
  const auto k = HookeKinematics::at(q.head<3>(), qd.head<3>());
  const Eigen::VectorXd d = q.tail(am.n);
  Energies e;
  const Eigen::VectorXd p = ev.m * qd;
  e.kinetic = 0.5 * qd.dot(p);
  e.spin_momentum = p(2);
  e.gravity = am.gravity * k.b.dot(am.c0 + am.s1 * d);
  for (const auto& x : in.extra) e.gravity += am.gravity * x.mass * k.b.dot(x.r0 + x.s * d);
  e.elastic = 0.5 * d.dot(am.k * d);
  return e;
}

}  // namespace fsdyn::flex
