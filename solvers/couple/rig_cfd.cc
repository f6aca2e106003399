#include "solvers/couple/rig_cfd.h"

#include <algorithm>
#include <cmath>
#include <ctime>

#include "solvers/rig/rig_model.h"

namespace fsdyn::couple {

namespace {

double thread_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

// Adds the CPU time of its scope to *sink.
class CpuTimer {
 public:
  explicit CpuTimer(double* sink) : sink_(sink), t0_(thread_cpu_seconds()) {}
  ~CpuTimer() { *sink_ += thread_cpu_seconds() - t0_; }
  CpuTimer(const CpuTimer&) = delete;
  CpuTimer& operator=(const CpuTimer&) = delete;

 private:
  double* sink_;
  double t0_;
};

Vec3 tank_centre(const RigCfdParams& p, int i) { return {i == 0 ? p.tank_arm : -p.tank_arm, 0, p.tank_height}; }

}  // namespace

void validate(const RigCfdParams& p, FieldViolations& out) {
  auto positive = [&](const char* path, double v) {
    if (!(v > 0) || !std::isfinite(v)) out.add(path, "must be > 0 and finite");
  };
  auto non_negative = [&](const char* path, double v) {
    if (!(v >= 0) || !std::isfinite(v)) out.add(path, "must be >= 0 and finite");
  };
  auto finite = [&](const char* path, double v) {
    if (!std::isfinite(v)) out.add(path, "must be finite");
  };
  positive("upper_mass", p.upper_mass);
  positive("i_xx", p.i_xx);
  positive("i_yy", p.i_yy);
  positive("i_zz", p.i_zz);
  finite("cg_height", p.cg_height);
  non_negative("shaft_inertia", p.shaft_inertia);
  positive("tank_arm", p.tank_arm);
  finite("tank_height", p.tank_height);
  const double a = p.tank.shape.radius();
  positive("tank.radius", a);
  if (a > 0 && p.tank_arm > 0 && p.tank_arm <= p.tank.shape.half_extent()[0])
    out.add("tank_arm", "must exceed the tank's half width (the two tanks would overlap the spin axis)");
  if (!(p.tank.fill_fraction > 0 && p.tank.fill_fraction < 1)) out.add("tank.fill_fraction", "must be in (0, 1)");
  positive("tank.density", p.tank.liquid.density);
  non_negative("tank.viscosity", p.tank.liquid.viscosity);
  if (p.tank.cells_per_radius < 4 || p.tank.cells_per_radius > 64) out.add("tank.cells_per_radius", "must be in [4, 64]");
  if (!(p.tank.cfl > 0 && p.tank.cfl <= 0.5)) out.add("tank.cfl", "must be in (0, 0.5]");
  finite("spin.rate", p.spin.rate);
  if (p.spin.ramp_time != 0 || p.spin.modulation_amplitude != 0)
    out.add("spin", "the CFD rig holds a constant spin rate (no ramp or modulation)");
  non_negative("c_psi", p.c_psi);
  non_negative("c_lambda1", p.c_lambda1);
  non_negative("c_lambda2", p.c_lambda2);
  non_negative("gravity", p.gravity);
  for (auto [path, v] : {std::pair{"lambda1", p.lambda1}, {"lambda2", p.lambda2}})
    if (!(std::abs(v) < 1.0)) out.add(path, "must be in (-1, 1) rad");
  finite("lambda1_rate", p.lambda1_rate);
  finite("lambda2_rate", p.lambda2_rate);
  non_negative("settle_time", p.settle_time);
  positive("coupling_step", p.coupling_step);
  if (p.coupling_step > 0.05) out.add("coupling_step", "must be <= 0.05 s");
  if (p.rig_substeps < 1 || p.rig_substeps > 100) out.add("rig_substeps", "must be in [1, 100]");
  positive("tolerance", p.tolerance);
  if (p.max_iterations < 1 || p.max_iterations > 200) out.add("max_iterations", "must be in [1, 200]");
  if (!(p.relaxation > 0 && p.relaxation <= 1)) out.add("relaxation", "must be in (0, 1]");
  positive("end_time", p.end_time);
  positive("sample_rate", p.sample_rate);
}

RigCfdSolver::RigCfdSolver(const RigCfdParams& p) : p_(p) {
  const Mat3 i_g = Vec3(p.i_xx, p.i_yy, p.i_zz).asDiagonal();
  dry_ = RigidMass::from_centre(p.upper_mass, Vec3(0, 0, p.cg_height), i_g);
  s_.q = Vec3::Zero();  // held at lambda = 0 until the release
  s_.qd = Vec3(p.spin.rate, 0, 0);
  const JointKinematics k = joint_kinematics(s_.q, s_.qd);
  tanks_.reserve(2);
  double liquid_mass = 0;
  for (int i = 0; i < 2; ++i) {
    const Vec3 h = tank_centre(p, i);
    tanks_.emplace_back(p.tank, h, tank_motion(h, k.omega, k.alpha0, gravity4(k)));
    mp_n_[i] = tanks_[i].rigid_mass();
    r_n_[i] = r_prev_[i] = Vec3::Zero();
    liquid_mass += tanks_[i].liquid_mass();
  }
  // Residual scale: the moment of the liquid's weight under the effective gravity at the tank radius.
  const double g_eff = std::hypot(p.gravity, p.spin.rate * p.spin.rate * p.tank_arm);
  moment_scale_ = std::max(liquid_mass * g_eff * p.tank.shape.radius(), 1e-300);
}

RigidMass RigCfdSolver::composite() const {
  RigidMass c = dry_;
  for (const TankLiquid& t : tanks_) c += t.rigid_mass();
  return c;
}

bool RigCfdSolver::settle(const std::function<void(double)>& observer) {
  if (!p_.freeze_liquid && p_.settle_time > 0) {
    CpuTimer timer(&cpu_liquid_);
    const JointKinematics k = joint_kinematics(s_.q, s_.qd);
    // Held rig: steady kinematics, one advance per coupling step (the flow sub-steps at its own dt).
    const int n = int(std::ceil(p_.settle_time / p_.coupling_step - 1e-9));
    for (int j = 1; j <= n; ++j) {
      for (TankLiquid& t : tanks_)
        if (!t.advance(j * p_.coupling_step, tank_motion(t.centre(), k.omega, k.alpha0, gravity4(k)))) {
          failure_ = t.failure();
          return false;
        }
      if (observer) observer(j * p_.coupling_step);
    }
    flow_offset_ = n * p_.coupling_step;
  }
  // Release at t = 0: the joint rates start, the liquid's current state is the reference of the ledger.
  s_.t = 0;
  const JointKinematics kh = joint_kinematics(s_.q, s_.qd);  // the held rig the flow last saw
  s_.q = Vec3(0, p_.lambda1, p_.lambda2);
  s_.qd = Vec3(p_.spin.rate, p_.lambda1_rate, p_.lambda2_rate);
  apply_spin(0, s_.q, s_.qd);
  const JointKinematics k = joint_kinematics(s_.q, s_.qd);
  for (int i = 0; i < 2; ++i) {
    mp_n_[i] = tanks_[i].rigid_mass();
    // The held flow's remainder (with the held kinematics its pressure balances).
    r_n_[i] = p_.freeze_liquid ? Vec3::Zero() : tanks_[i].remainder_moment(kh.omega, kh.alpha0, gravity4(kh));
    r_prev_[i] = r_n_[i];
  }
  s_.qdd = accelerations(0, s_.q, s_.qd, 0, mp_n_, r_n_, &s_.motor_torque);
  ledger_ = {};
  ledger_.energy0 = ledger_.energy = liquid_energy(k, &dissipation_n_);
  power_n_ = 0;
  for (const TankLiquid& t : tanks_) power_n_ += k.omega.dot(p_.freeze_liquid ? Vec3::Zero() : t.wall_moment());
  return true;
}

void RigCfdSolver::apply_spin(double t, Vec3& q, Vec3& qd) const {
  if (p_.spin.free_spin) return;
  q[0] = rig::spin_angle(p_.spin, t);
  qd[0] = rig::spin_rate(p_.spin, t);
}

Vec3 RigCfdSolver::accelerations(double t, const Vec3& q, const Vec3& qd, double w,
                                 const std::array<RigidMass, 2>& mp_end, const std::array<Vec3, 2>& r_end,
                                 double* motor_torque) const {
  const JointKinematics k = joint_kinematics(q, qd);
  RigidMass body = dry_;
  Vec3 moment = Vec3::Zero();
  for (int i = 0; i < 2; ++i) {
    body += RigidMass::blend(mp_n_[i], mp_end[i], w);
    moment += (1 - w) * r_n_[i] + w * r_end[i];
  }
  const BodyEquations e = body_equations(body, k, p_.gravity, p_.shaft_inertia);
  Vec3 force = k.jw.transpose() * moment;
  force -= Vec3(p_.c_psi * qd[0], p_.c_lambda1 * qd[1], p_.c_lambda2 * qd[2]);
  const double psi_dd = p_.spin.free_spin ? 0.0 : rig::spin_acceleration(p_.spin, t);
  return body_accelerations(e, force, psi_dd, p_.spin.free_spin, motor_torque);
}

RigCfdState RigCfdSolver::integrate(const std::array<RigidMass, 2>& mp_end, const std::array<Vec3, 2>& r_end) const {
  // Classical RK4 on (q, qdot); the driven psi follows its profile (its derivative is the profile's rate).
  const int n = p_.rig_substeps;
  const double h = p_.coupling_step / n;
  auto f = [&](double w, const State6& y) {
    Vec3 q = y.head<3>(), qd = y.tail<3>();
    const double t = s_.t + w * p_.coupling_step;
    apply_spin(t, q, qd);
    State6 d;
    d << qd, accelerations(t, q, qd, w, mp_end, r_end, nullptr);
    return d;
  };
  State6 y;
  y << s_.q, s_.qd;
  for (int j = 0; j < n; ++j) {
    const double w0 = double(j) / n, wh = (j + 0.5) / n, w1 = double(j + 1) / n;
    const State6 k1 = f(w0, y), k2 = f(wh, y + 0.5 * h * k1), k3 = f(wh, y + 0.5 * h * k2), k4 = f(w1, y + h * k3);
    y += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  RigCfdState e;
  e.t = s_.t + p_.coupling_step;
  e.q = y.head<3>();
  e.qd = y.tail<3>();
  apply_spin(e.t, e.q, e.qd);
  e.qdd = accelerations(e.t, e.q, e.qd, 1, mp_end, r_end, &e.motor_torque);
  return e;
}

double RigCfdSolver::liquid_energy(const JointKinematics& k, double* dissipation_rate) const {
  double e = 0, d = 0;
  for (const TankLiquid& t : tanks_) {
    const LiquidEnergy le = t.energy(k.omega, gravity4(k));
    e += le.kinetic + le.potential;
    d += le.dissipation_rate;
  }
  if (dissipation_rate) *dissipation_rate = p_.freeze_liquid ? 0 : d;
  return e;
}

bool RigCfdSolver::step() {
  report_ = {};
  if (p_.freeze_liquid) {
    CpuTimer timer(&cpu_rig_);
    s_ = integrate(mp_n_, r_n_);
    report_.iterations = 1;
    report_.residuals = {0};
    report_.converged = true;
    ++steps_;
    return true;
  }
  using Vec6 = Eigen::Matrix<double, 6, 1>;
  auto pack = [](const std::array<Vec3, 2>& r) {
    Vec6 x;
    x << r[0], r[1];
    return x;
  };
  for (TankLiquid& t : tanks_) t.save();
  const bool lagged = p_.scheme == RigCfdParams::Scheme::kLagged;
  // Guess: linear extrapolation of the last two steps (the lagged scheme keeps R(t_n)).
  Vec6 x = lagged || steps_ == 0 ? pack(r_n_) : Vec6(2 * pack(r_n_) - pack(r_prev_));
  std::array<RigidMass, 2> mp_end = mp_n_;
  std::array<Vec3, 2> r_new{};
  RigCfdState end;
  Vec6 res_prev = Vec6::Zero();
  double omega = p_.relaxation;
  const int passes = lagged ? 1 : p_.max_iterations;
  for (int it = 0; it < passes; ++it) {
    const std::array<Vec3, 2> r_guess = {x.head<3>(), x.tail<3>()};
    {
      CpuTimer timer(&cpu_rig_);
      end = integrate(mp_end, r_guess);
    }
    const JointKinematics k = joint_kinematics(end.q, end.qd);
    const Vec3 wd = k.angular_acceleration(end.qdd), g4 = gravity4(k);
    {
      CpuTimer timer(&cpu_liquid_);
      for (int i = 0; i < 2; ++i) {
        TankLiquid& t = tanks_[i];
        if (it > 0) t.restore();
        if (!t.advance(end.t + flow_offset_, tank_motion(t.centre(), k.omega, wd, g4))) {
          failure_ = t.failure();
          return false;
        }
        mp_end[i] = t.rigid_mass();
        r_new[i] = t.remainder_moment(k.omega, wd, g4);
      }
    }
    const Vec6 res = pack(r_new) - x;
    const double rel = res.norm() / moment_scale_;
    report_.residuals.push_back(rel);
    report_.iterations = it + 1;
    if (rel <= p_.tolerance) {
      report_.converged = true;
      break;
    }
    if (it + 1 == passes) break;
    // Aitken's dynamic relaxation (vector form of Kuettler & Wall 2008, Eq. 44).
    if (p_.aitken && it > 0) {
      const Vec6 dr = res - res_prev;
      const double den = dr.squaredNorm();
      if (den > 0) omega = std::clamp(-omega * res_prev.dot(dr) / den, 0.05, 1.5);
    } else if (p_.aitken) {
      omega = std::min(last_omega_, 1.0);
    }
    x += omega * res;
    res_prev = res;
  }
  if (p_.aitken && report_.iterations > 1) last_omega_ = std::max(omega, 0.1);
  if (lagged) report_.converged = true;

  // Commit t_(n+1).
  r_prev_ = r_n_;
  r_n_ = r_new;
  mp_n_ = mp_end;
  s_ = end;
  ++steps_;
  const JointKinematics k = joint_kinematics(s_.q, s_.qd);
  double power = 0;
  for (const TankLiquid& t : tanks_) power += k.omega.dot(t.wall_moment());
  double dissipation = 0;
  ledger_.energy = liquid_energy(k, &dissipation);
  ledger_.work_on_rig += 0.5 * p_.coupling_step * (power + power_n_);
  ledger_.dissipated += 0.5 * p_.coupling_step * (dissipation + dissipation_n_);
  power_n_ = power;
  dissipation_n_ = dissipation;
  return true;
}

SolverOutcome run_rig_cfd(const RigCfdParams& p, SolverContext& ctx) {
  RigCfdSolver solver(p);
  std::vector<ChannelInfo> ch = {
      {"psi", "rad", "spin angle of the lower shaft"},
      {"lambda1", "rad", "Hooke-joint angle about shaft-fixed y2 (pitch)"},
      {"lambda2", "rad", "Hooke-joint angle about body-fixed x3 (yaw)"},
      {"psi_rate", "rad/s", "spin rate"},
      {"lambda1_rate", "rad/s", "rate of lambda1"},
      {"lambda2_rate", "rad/s", "rate of lambda2"},
      {"beta", "rad", "half-cone angle arccos(cos lambda1 cos lambda2)"},
      {"motor_torque", "N m", "torque holding the spin profile (0 in free spin)"},
  };
  for (const char* tank : {"tank1", "tank2"})
    for (const char* axis : {"x", "y", "z"})
      ch.push_back({std::string(tank) + ".liquid_centre_" + axis, "m", "liquid mass centre from the tank centre, F4"});
  for (const char* tank : {"tank1", "tank2"})
    for (const char* axis : {"x", "y", "z"})
      ch.push_back({std::string(tank) + ".remainder_moment_" + axis, "N m",
                    "exchanged liquid moment about O beyond the rigid-equivalent liquid, F4"});
  ch.push_back({"coupling_iterations", "1", "flow passes of the last coupling step"});
  ch.push_back({"coupling_residual", "1", "relative residual of the exchanged moment at the last pass"});
  ch.push_back({"liquid_energy", "J", "kinetic + potential energy of the fluids (inertial), from t = 0"});
  ch.push_back({"work_by_liquid", "J", "work done by the liquid on the rig since t = 0"});
  ch.push_back({"dissipated", "J", "viscous dissipation in the fluids since t = 0"});
  ch.push_back({"energy_imbalance", "J", "work_by_liquid + liquid energy change + dissipated"});
  ctx.declare_channels(ch);

  double max_beta = 0, max_residual = 0, iterations = 0;
  int64_t steps = 0, unconverged = 0, max_iterations = 0;
  auto finish = [&](SolverOutcome out) {
    ctx.set_summary({"max_beta", max_beta, "", "rad"});
    ctx.set_summary({"coupling_steps", double(steps), "", "1"});
    ctx.set_summary({"mean_coupling_iterations", steps > 0 ? iterations / double(steps) : 0.0, "", "1"});
    ctx.set_summary({"max_coupling_iterations", double(max_iterations), "", "1"});
    ctx.set_summary({"unconverged_steps", double(unconverged), "", "1"});
    ctx.set_summary({"max_final_residual", max_residual, "", "1"});
    ctx.set_summary({"energy_imbalance", solver.ledger().imbalance(), "", "J"});
    ctx.set_summary({"work_by_liquid", solver.ledger().work_on_rig, "", "J"});
    ctx.set_summary({"dissipated", solver.ledger().dissipated, "", "J"});
    ctx.set_summary({"cpu_liquid", solver.cpu_liquid_seconds(), "", "s"});
    ctx.set_summary({"cpu_rig", solver.cpu_rig_seconds(), "", "s"});
    ctx.set_summary({"liquid_mass", solver.tanks()[0].liquid_mass() + solver.tanks()[1].liquid_mass(), "", "kg"});
    return out;
  };
  auto emit = [&]() {
    const RigCfdState& s = solver.state();
    std::vector<double> row = {s.q[0], s.q[1], s.q[2], s.qd[0], s.qd[1], s.qd[2],
                               rig::half_cone_angle(s.q[1], s.q[2]), s.motor_torque};
    for (const TankLiquid& t : solver.tanks()) {
      const slosh::Diagnostics d = t.solver().diagnostics();
      for (int a = 0; a < 3; ++a) row.push_back(d.mass_centre[a]);
    }
    for (const Vec3& r : solver.remainders())
      for (int a = 0; a < 3; ++a) row.push_back(r[a]);
    const CouplingReport& rep = solver.last_report();
    row.push_back(rep.iterations);
    row.push_back(rep.residuals.empty() ? 0.0 : rep.residuals.back());
    const LiquidLedger& l = solver.ledger();
    row.push_back(l.energy - l.energy0);
    row.push_back(l.work_on_rig);
    row.push_back(l.dissipated);
    row.push_back(l.imbalance());
    ctx.record(s.t, row);
  };

  if (!solver.settle()) return finish(SolverOutcome::diverged("liquid failed while settling: " + solver.failure(), 0, 0));
  emit();
  const double dt_sample = 1.0 / p.sample_rate;
  int64_t next_sample = 1;
  const int64_t n_steps = int64_t(std::ceil(p.end_time / p.coupling_step - 1e-9));
  for (int64_t n = 0; n < n_steps; ++n) {
    if (ctx.stop_requested()) return finish(SolverOutcome::stopped(steps, solver.state().t));
    if (!solver.step())
      return finish(SolverOutcome::diverged(solver.failure() + " at t = " + std::to_string(solver.state().t) + " s",
                                            steps, solver.state().t));
    ++steps;
    const CouplingReport& rep = solver.last_report();
    iterations += rep.iterations;
    max_iterations = std::max<int64_t>(max_iterations, rep.iterations);
    if (!rep.converged) ++unconverged;
    max_residual = std::max(max_residual, rep.residuals.back());
    const RigCfdState& s = solver.state();
    if (!s.q.allFinite() || !s.qd.allFinite())
      return finish(SolverOutcome::diverged("non-finite rig state at t = " + std::to_string(s.t) + " s", steps, s.t));
    max_beta = std::max(max_beta, rig::half_cone_angle(s.q[1], s.q[2]));
    if (s.t >= double(next_sample) * dt_sample - 1e-9 * p.coupling_step || n + 1 == n_steps) {
      emit();
      while (double(next_sample) * dt_sample <= s.t + 1e-9 * p.coupling_step) ++next_sample;
    }
    ctx.report_progress(s.t, s.t / p.end_time, steps);
  }
  return finish(SolverOutcome::completed(steps, solver.state().t));
}

}  // namespace fsdyn::couple
