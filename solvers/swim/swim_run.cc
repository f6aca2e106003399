#include <chrono>
#include <cmath>
#include <limits>

#include "solvers/swim/added_mass.h"
#include "solvers/swim/swim.h"

namespace fsdyn::swim {

namespace {

BeamModel make_model(const SwimParams& p) {
  const int n = p.elements;
  const double dl = p.length / n;
  BeamModel m;
  m.chain = Chain(n, dl);
  m.mass.assign(n, p.mass_per_length * dl);
  double j = p.rotary_inertia_per_length * dl;
  if (p.consistent_rotary_inertia) j += p.mass_per_length * dl * dl * dl / 12.0;  // spec 4.5 option
  m.inertia.assign(n, j);
  m.variant = p.variant;
  m.stored = MidpointStoredEnergy(joint_stiffness(p), dl, p.variant);
  return m;
}

// Mass-weighted least-squares Qdot for the element velocity field v0(s_k) (spec 7.7).
VecX initial_rate(const BeamModel& m, const SwimParams& p, const VecX& q) {
  const int n = m.chain.n_elements();
  MatX a = MatX::Zero(n + 2, n + 2);
  VecX rhs = VecX::Zero(n + 2);
  for (int k = 0; k < n; ++k) {
    const auto jr = m.chain.centre_jacobian(q, k);
    const double sk = (k + 0.5) * m.chain.dl();
    const Vec2 v(p.v0_x, p.v0_y + p.v0_y_slope * sk);
    a += m.mass[k] * jr.transpose() * jr;
    rhs += m.mass[k] * jr.transpose() * v;
  }
  return a.ldlt().solve(rhs);
}

}  // namespace

Swimmer::Swimmer(const SwimParams& p) : p_(p), model_(make_model(p)), m_(p.panels_per_element / 2) {
  if (!p.outline_s.empty())
    half_width_ = tabulated_half_width(p.outline_s, p.outline_half_width, p.length);
  else
    half_width_ = ellipse_taper(p.half_thickness, p.length);
  const int n = p.elements;
  // Straight along +x, head tip at the origin: Q_0 = (dl/2, 0, 0, ..., 0) (spec 7.7).
  q_ = VecX::Zero(n + 2);
  q_[0] = 0.5 * model_.chain.dl();
  q_prev_ = q_;
  qdot0_ = initial_rate(model_, p_, q_);
  // Continuous Legendre transform at t_0 (spec 7.7): p_0 = sum_k [m Jr^T rdot + (MM xi)_v Jr^T d1]
  // + sum_k [J thetadot + (MM xi)_omega] e_th.
  const FrozenMetric f = metric(q_, false);
  VecX xi(2 * n);
  std::vector<Vec2> rdot(n);
  for (int k = 0; k < n; ++k) {
    rdot[k] = f.jr[k] * qdot0_;
    xi[2 * k] = rdot[k].dot(f.d1[k]);
    xi[2 * k + 1] = qdot0_[Chain::theta_index(k)];
  }
  const VecX g = f.mm * xi;
  mom_ = VecX::Zero(n + 2);
  energy_ = {};
  for (int k = 0; k < n; ++k) {
    mom_ += f.jr[k].transpose() * (model_.mass[k] * rdot[k] + g[2 * k] * f.d1[k]);
    mom_[Chain::theta_index(k)] += model_.inertia[k] * xi[2 * k + 1] + g[2 * k + 1];
    energy_.beam += 0.5 * (model_.mass[k] * rdot[k].squaredNorm() + model_.inertia[k] * xi[2 * k + 1] * xi[2 * k + 1]);
  }
  energy_.fluid = 0.5 * xi.dot(g);
  energy_.stored = model_.stored.value(q_, q_);
  com_velocity_ = Vec2::Zero();
  double mt = 0;
  for (int k = 0; k < n; ++k) {
    com_velocity_ += model_.mass[k] * rdot[k];
    mt += model_.mass[k];
  }
  com_velocity_ /= mt;
  for (int k = 0; k < n; ++k) fluid_impulse_ += g[2 * k] * f.d1[k];
}

FrozenMetric Swimmer::metric(const VecX& a, bool with_derivative) const {
  FrozenMetric f = freeze_kinematics(model_, a);
  if (p_.fluid_density == 0.0) return f;
  const PanelBody body = build_outline(model_.chain, a, half_width_, m_);
  std::vector<ShapeDirection> dirs;
  if (with_derivative) dirs = outline_shape_directions(model_.chain, a, half_width_, m_);
  ElementAddedMass am = element_added_mass(body, p_.fluid_density, dirs, p_.flux_balance, false);
  f.mm = std::move(am.mm);
  f.dmm = std::move(am.derivative);
  return f;
}

MatX Swimmer::added_mass_now() const { return metric(q_, false).mm; }

double Swimmer::joint_torque(int j, double t) const {
  if (!joint_loaded(p_, j) || t > p_.torque.switch_off_time) return 0.0;
  const double sj = (j + 1) * model_.chain.dl();
  return p_.torque.amplitude * std::cos(p_.torque.frequency * t - p_.torque.wave_number * sj / p_.length);
}

VecX Swimmer::generalized_force(double t) const {
  // +tau_j on element j+1, -tau_j on element j: F = sum_j tau_j (e_th(j+1) - e_th(j)) (spec 7.6).
  VecX f = VecX::Zero(p_.elements + 2);
  for (int j = 0; j + 1 < p_.elements; ++j) {
    const double tau = joint_torque(j, t);
    f[Chain::theta_index(j + 1)] += tau;
    f[Chain::theta_index(j)] -= tau;
  }
  return f;
}

namespace {
constexpr int kIteratesBeforeDenseDmm = 4;
}  // namespace

bool Swimmer::step() {
  const double dt = p_.time_step;
  FrozenMetric fa = metric(q_, true);
  const DiscreteLagrangian ld(model_, dt);
  const double t_mid = (static_cast<double>(n_) + 0.5) * dt;
  const VecX f_half = 0.5 * dt * generalized_force(t_mid);  // F-_n = F+_n (midpoint rule, 7.6)
  VecX b = n_ == 0 ? VecX(q_ + dt * qdot0_) : VecX(2 * q_ - q_prev_);
  iters_ = 0;
  residual_ = std::numeric_limits<double>::infinity();
  double previous = std::numeric_limits<double>::infinity();
  MatX dmm_eta;  // dMM_j eta at the current iterate, shared by D1 and its Jacobian
  for (;;) {
    const VecX r = mom_ + ld.d1(fa, b, &dmm_eta) + f_half;
    residual_ = r.cwiseAbs().maxCoeff();
    if (!std::isfinite(residual_)) return false;
    // Stagnation: Newton converges quadratically, so a residual that no longer halves has reached the
    // rounding floor of R (for N = 27 after large rotations it is about 2e-12, above the default tol).
    // Accepted only when that floor is within 100 x tol; newton_residual reports it.
    const bool stagnated = iters_ > 0 && residual_ > 0.5 * previous && residual_ <= 100 * p_.newton_tolerance;
    if (residual_ <= p_.newton_tolerance || stagnated) break;
    if (iters_ >= p_.newton_max_iterations) return false;
    previous = residual_;
    // Each iterate costs an O(P^2)-per-joint application of dMM (added_mass_derivative.h); past a few
    // iterates forming the dense dMM_j once is cheaper (Newton at its rounding floor, docs/swim.md "Speed").
    if (iters_ == kIteratesBeforeDenseDmm) fa.dmm.densify();
    b -= ld.d1_jacobian(fa, b, fa.dmm.empty() ? nullptr : &dmm_eta).partialPivLu().solve(r);
    ++iters_;
  }
  if (!b.allFinite()) return false;
  // Accept: momentum, energy, work, velocities.
  const VecX p_next = ld.d2(fa, b) + f_half;
  energy_ = ld.energy(fa, b);
  const VecX psi_a = model_.chain.joint_angles(q_), psi_b = model_.chain.joint_angles(b);
  for (int j = 0; j + 1 < p_.elements; ++j) work_ += joint_torque(j, t_mid) * (psi_b[j] - psi_a[j]);
  const Vec2 com_a = centre_of_mass();
  q_prev_ = q_;
  q_ = b;
  mom_ = p_next;
  ++n_;
  com_velocity_ = (centre_of_mass() - com_a) / dt;
  // Fluid impulse from xi = eta / dt of this step.
  const auto rb = model_.chain.centres(b);
  VecX eta(2 * p_.elements);
  for (int k = 0; k < p_.elements; ++k) {
    eta[2 * k] = (rb[k] - fa.r[k]).dot(fa.d1[k]);
    const double d = b[Chain::theta_index(k)] - fa.a[Chain::theta_index(k)];
    eta[2 * k + 1] = p_.variant == LagrangianVariant::kPaper ? std::sin(d) : d;
  }
  const VecX g = fa.mm * eta / dt;
  fluid_impulse_ = Vec2::Zero();
  for (int k = 0; k < p_.elements; ++k) fluid_impulse_ += g[2 * k] * fa.d1[k];
  // Keep this step's metric until the next one is built: its few MB of influence derivatives (N = 27) are
  // then freed below the new ones and reused by the allocator, instead of being returned to the system and
  // faulted in again every step (which cost more than the arithmetic saved; docs/swim.md "Speed").
  last_metric_ = std::move(fa);
  return true;
}

double Swimmer::angular_momentum() const {
  // Generator of rotations in Q: (dX, dY, dtheta_k) = (-Y, X, 1) (spec 7.9).
  double l = q_[0] * mom_[1] - q_[1] * mom_[0];
  for (int k = 0; k < p_.elements; ++k) l += mom_[Chain::theta_index(k)];
  return l;
}

Vec2 Swimmer::centre_of_mass() const {
  const auto r = model_.chain.centres(q_);
  Vec2 c = Vec2::Zero();
  double mt = 0;
  for (int k = 0; k < p_.elements; ++k) {
    c += model_.mass[k] * r[k];
    mt += model_.mass[k];
  }
  return c / mt;
}

}  // namespace fsdyn::swim
