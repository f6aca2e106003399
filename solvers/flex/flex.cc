#include "solvers/flex/flex.h"

#include <cmath>
#include <regex>

#include "solvers/common/run_driver.h"
#include "solvers/flex/assembly.h"
#include "solvers/flex/modal.h"

namespace fsdyn::flex {

namespace {

bool channel_safe(const std::string& s) {
  static const std::regex re("[a-z0-9_]+");
  return std::regex_match(s, re);
}

}  // namespace

void validate(const FlexParams& p, FieldViolations& out) {
  FieldViolations mv = out.scoped("model");
  validate_model(p.model, mv);
  for (std::size_t i = 0; i < p.model.beams.size(); ++i)
    if (!p.model.beams[i].name.empty() && !channel_safe(p.model.beams[i].name))
      out.add("model.beams[" + std::to_string(i) + "].name", "must match [a-z0-9_]+ (it names output channels)");
  for (std::size_t i = 0; i < p.model.bodies.size(); ++i)
    if (!p.model.bodies[i].name.empty() && !channel_safe(p.model.bodies[i].name))
      out.add("model.bodies[" + std::to_string(i) + "].name", "must match [a-z0-9_]+ (it names output channels)");
  auto body_exists = [&](const std::string& n) {
    for (const auto& b : p.model.bodies)
      if (b.name == n) return true;
    return false;
  };
  double pend_omega = 0;
  for (std::size_t i = 0; i < p.tanks.size(); ++i) {
    const auto& t = p.tanks[i];
    const std::string path = "tanks[" + std::to_string(i) + "]";
    if (!body_exists(t.body)) out.add(path + ".body", "no rigid body named '" + t.body + "'");
    for (std::size_t j = 0; j < i; ++j)
      if (p.tanks[j].body == t.body) out.add(path + ".body", "tank body '" + t.body + "' listed twice");
    if (t.liquid != LiquidKind::kNone) {
      out.require_non_negative(path + ".liquid_mass", t.liquid_mass);
      if (!t.liquid_centre.allFinite()) out.add(path + ".liquid_centre", "must be finite");
      if (!t.liquid_inertia.allFinite()) out.add(path + ".liquid_inertia", "must be finite");
    }
    if (t.liquid == LiquidKind::kSlosh) {
      // Paths follow the proto (FlexLiquid.slosh); each names its rule.
      const std::string sp = path + ".liquid.slosh";
      const SloshLiquidSpec& s = t.slosh;
      if (!p.liquid_factory)
        out.add(path + ".liquid.model", "SLOSH needs the coupled solver (fsdyn_couple), which this build lacks");
      if (p.analysis == FlexParams::Analysis::kModal)
        out.add(path + ".liquid.model", "SLOSH is for time runs only (use FROZEN or PENDULUM for a modal run)");
      if (!(s.tank_radius > 0 && s.tank_radius <= 10))
        out.add(sp + ".tank_radius", "must be in (0, 10] m, got " + FieldViolations::format(s.tank_radius));
      if (!(s.fill_fraction > 0 && s.fill_fraction < 1))
        out.add(sp + ".fill_fraction", "must be in (0, 1), got " + FieldViolations::format(s.fill_fraction));
      if (!(s.density > 0 && s.density <= 1e5))
        out.add(sp + ".density", "must be in (0, 1e5] kg/m^3, got " + FieldViolations::format(s.density));
      if (!(s.viscosity > 0 && s.viscosity <= 1e3))
        out.add(sp + ".viscosity", "must be in (0, 1e3] Pa s, got " + FieldViolations::format(s.viscosity));
      if (s.cells_per_radius < 4 || s.cells_per_radius > 64)
        out.add(sp + ".cells_per_radius", "must be in [4, 64], got " + std::to_string(s.cells_per_radius));
      if (!(s.cfl > 0 && s.cfl <= 0.5)) out.add(sp + ".cfl", "must be in (0, 0.5], got " + FieldViolations::format(s.cfl));
    }
    if (t.liquid == LiquidKind::kPendulum) {
      out.require_positive(path + ".pendulum.mass", t.pendulum.mass);
      if (out.require_positive(path + ".pendulum.length", t.pendulum.length))
        pend_omega = std::max(pend_omega, std::sqrt(std::hypot(p.model.gravity, p.spin.rate * p.spin.rate * 0.5) /
                                                    t.pendulum.length));
      out.require_non_negative(path + ".pendulum.damping_ratio", t.pendulum.damping_ratio);
    }
  }
  out.require_in_range("initial_lambda1", p.initial_lambda1, -1.2, 1.2);
  out.require_in_range("initial_lambda2", p.initial_lambda2, -1.2, 1.2);
  out.require_finite("initial_lambda1_rate", p.initial_lambda1_rate);
  out.require_finite("initial_lambda2_rate", p.initial_lambda2_rate);
  for (std::size_t i = 0; i < p.impulses.size(); ++i) {
    const auto& im = p.impulses[i];
    const std::string path = "impulses[" + std::to_string(i) + "]";
    if (!body_exists(im.body)) out.add(path + ".body", "no rigid body named '" + im.body + "'");
    if (!im.impulse.allFinite()) out.add(path + ".impulse", "must be finite");
    if (!im.offset.allFinite()) out.add(path + ".offset", "must be finite");
    out.require_non_negative(path + ".time", im.time);
    out.require_non_negative(path + ".duration", im.duration);
  }
  const auto& ig = p.integrator;
  if (p.analysis == FlexParams::Analysis::kTime) {
    out.require_non_negative("spin.rate", p.spin.rate);
    if (p.spin.kind != SpinProfile::Kind::kConstant) out.require_positive("spin.ramp_time", p.spin.ramp_time);
    out.require_positive("end_time", p.end_time);
    out.require_non_negative("output_interval", p.output_interval);
    if (out.require_positive("integrator.dt", ig.dt)) {
      if (std::isfinite(p.end_time) && p.end_time / ig.dt > 5e7)
        out.add("integrator.dt", "more than 5e7 steps; raise dt or shorten end_time");
      // Explicit rigid phase: spin and pendulum frequencies must be resolved (spec 3.8).
      const double w = std::max(p.spin.rate, pend_omega);
      if (ig.scheme != Scheme::kMonolithic && w * ig.dt > kMaxExplicitOmegaDt)
        out.add("integrator.dt", "explicit rigid phase unstable: omega dt = " + FieldViolations::format(w * ig.dt) +
                                     " > " + FieldViolations::format(kMaxExplicitOmegaDt) +
                                     " (omega = max of spin rate and pendulum frequency); use dt <= " +
                                     FieldViolations::format(kMaxExplicitOmegaDt / w) + " s or scheme MONOLITHIC");
    }
    if (out.require_in_range("integrator.gamma", ig.newmark.gamma, 0.5, 1.0) &&
        out.require_in_range("integrator.beta", ig.newmark.beta, 0.0, 1.0) && 2 * ig.newmark.beta < ig.newmark.gamma)
      out.add("integrator.beta", "must be >= gamma / 2 for unconditional stability of the implicit set, got " +
                                     FieldViolations::format(ig.newmark.beta));
    if (ig.max_iterations < 1 || ig.max_iterations > 100)
      out.add("integrator.max_iterations", "must be in [1, 100], got " + std::to_string(ig.max_iterations));
    out.require_positive("integrator.tolerance", ig.tolerance);
  } else {
    out.require_non_negative("modal.spin_rate", p.modal.spin_rate);
    if (p.modal.modes < 1 || p.modal.modes > 500)
      out.add("modal.modes", "must be in [1, 500], got " + std::to_string(p.modal.modes));
  }
}

namespace {

struct TankRuntime {
  int body = -1;
  std::unique_ptr<LiquidModel> liquid;
  Vec3 radial, tangential;
  std::string name;
};

// Liquid state -> extra body (mass-property coupling) and wall load (spec 5.1, 5.3).
void add_liquid(const AssembledModel& am, const TankRuntime& tr, Inputs& in) {
  const LiquidState s = tr.liquid->state();
  const FrameMotion& f = am.bodies[tr.body].frame;
  if (s.mass > 0) {
    ExtraBody e;
    e.mass = s.mass;
    e.r0 = f.point + s.centre;
    e.s = f.translation_at(e.r0);
    const Vec3& c = s.centre;
    e.inertia = s.inertia - s.mass * (c.squaredNorm() * Mat3::Identity() - c * c.transpose());
    e.psi = f.rotation;
    in.extra.push_back(std::move(e));
  }
  if (s.wall_force.squaredNorm() + s.wall_moment.squaredNorm() > 0)
    in.loads.push_back({tr.body, Vec3::Zero(), s.wall_force, s.wall_moment});
}

TankKinematics kinematics(const AssembledModel& am, const FlexIntegrator& it, const TankRuntime& tr) {
  const int n = am.n;
  const auto& f = am.bodies[tr.body].frame;
  const Eigen::VectorXd& q = it.q();
  const Eigen::VectorXd& qd = it.qd();
  const Eigen::VectorXd& qdd = it.qdd();
  const auto hk = HookeKinematics::at(q.head<3>(), qd.head<3>());
  TankKinematics k;
  k.time = it.time();
  k.position = f.point + f.translation * q.tail(n);
  k.velocity = f.translation * qd.tail(n);
  k.acceleration = f.translation * qdd.tail(n);
  k.rotation = f.rotation * q.tail(n);
  k.omega = hk.omega;
  k.omega_dot = hk.n * qdd.head<3>() + hk.alpha0;
  k.absolute_acceleration = k.acceleration + k.omega_dot.cross(k.position) + k.omega.cross(k.omega.cross(k.position)) +
                            2.0 * k.omega.cross(k.velocity);
  k.gravity = -am.gravity * hk.b;
  k.spin_angle = q(2);
  k.spin_rate = qd(2);
  k.spin_accel = qdd(2);
  return k;
}

SolverOutcome run_modal(const FlexParams& p, const AssembledModel& am, std::vector<TankRuntime>& tanks,
                        SolverContext& ctx) {
  Inputs in;
  for (const auto& t : tanks) add_liquid(am, t, in);
  const std::array<bool, 3> driven{p.collar, p.collar, true};
  const ModalResult r = modal_analysis(am, p.modal.spin_rate, driven, in);
  ctx.declare_channels({{"mode", "1", "mode number (1 = lowest)"},
                        {"frequency", "Hz", "natural frequency about the steady spin"},
                        {"growth_rate", "1/s", "real part of the eigenvalue (> 0: unstable)"},
                        {"dominant_coordinate", "1", "index of the free coordinate with the largest amplitude"}});
  const int count = std::min<int>(p.modal.modes, static_cast<int>(r.modes.size()));
  for (int i = 0; i < count; ++i) {
    if (ctx.stop_requested()) return SolverOutcome::stopped(i, 0);
    Eigen::Index arg = 0;
    r.modes[i].shape.maxCoeff(&arg);
    const double row[4] = {double(i + 1), r.modes[i].frequency_hz, r.modes[i].growth_rate,
                           double(r.free[static_cast<std::size_t>(arg)])};
    ctx.record(i, row);
    ctx.set_summary({"mode" + std::to_string(i + 1) + "_frequency", r.modes[i].frequency_hz, "", "Hz"});
  }
  ctx.set_summary({"degrees_of_freedom", double(3 + am.n), "", "1"});
  for (const auto& t : tanks) {
    const Vec3 u = am.bodies[t.body].frame.translation * r.equilibrium.tail(am.n);
    ctx.set_summary({t.name + ".static_radial", u.dot(t.radial), "", "m"});
  }
  ctx.report_progress(0, 1, count);
  return SolverOutcome::completed(count, 0);
}

}  // namespace

SolverOutcome run(const FlexParams& p, SolverContext& ctx) {
  RunDriver driver(ctx, p.end_time, 0);  // fixed steps: the driver's stop, progress and wall time
  // Coupled liquids are built first: their mass properties enter the preload like a frozen liquid's.
  std::vector<std::unique_ptr<LiquidModel>> coupled(p.tanks.size());
  for (std::size_t i = 0; i < p.tanks.size(); ++i)
    if (p.tanks[i].liquid == LiquidKind::kSlosh) {
      std::string error;
      coupled[i] = p.liquid_factory(p.tanks[i], Vec3(0, 0, -p.model.gravity), error);
      if (!coupled[i]) return SolverOutcome::diverged("tank '" + p.tanks[i].body + "': " + error, 0, 0);
    }
  std::vector<PreloadMass> preload;
  for (std::size_t i = 0; i < p.tanks.size(); ++i) {
    const TankSpec& t = p.tanks[i];
    if (t.liquid == LiquidKind::kNone) continue;
    double m = t.liquid_mass + (t.liquid == LiquidKind::kPendulum ? t.pendulum.mass : 0);
    Vec3 c = t.liquid_centre;
    if (coupled[i]) {
      const LiquidState s = coupled[i]->mass_properties();
      m = s.mass;
      c = s.centre;
    }
    for (const auto& b : p.model.bodies)
      if (b.name == t.body) preload.push_back({t.body, m, b.centre + c});
  }
  const AssembledModel am = assemble(p.model, preload);
  const int n = am.n;
  std::vector<TankRuntime> tanks;
  for (std::size_t i = 0; i < p.tanks.size(); ++i) {
    const TankSpec& t = p.tanks[i];
    TankRuntime tr;
    tr.body = am.body_index(t.body);
    tr.name = t.body;
    const Vec3 c = am.bodies[tr.body].frame.point;
    tr.radial = Vec3(c.x(), c.y(), 0).norm() > 1e-12 ? Vec3(Vec3(c.x(), c.y(), 0).normalized()) : Vec3::UnitX();
    tr.tangential = Vec3::UnitZ().cross(tr.radial);
    LiquidState fixed;
    fixed.mass = t.liquid == LiquidKind::kNone ? 0 : t.liquid_mass;
    fixed.centre = t.liquid_centre;
    fixed.inertia = t.liquid_inertia;
    if (coupled[i])
      tr.liquid = std::move(coupled[i]);
    else if (t.liquid == LiquidKind::kPendulum)
      tr.liquid = std::make_unique<PendulumLiquid>(t.pendulum, fixed, Vec3(0, 0, -p.model.gravity));
    else
      tr.liquid = std::make_unique<FrozenLiquid>(fixed);
    tanks.push_back(std::move(tr));
  }
  if (p.analysis == FlexParams::Analysis::kModal) return run_modal(p, am, tanks, ctx);

  // Channels.
  std::vector<ChannelInfo> ch = {
      {"lambda1", "rad", "nutation angle about the lower-shaft yoke pin"},
      {"lambda2", "rad", "nutation angle about the upper-shaft pin"},
      {"lambda3", "rad", "spin angle of the lower shaft"},
      {"lambda1_rate", "rad/s", "rate of lambda1"},
      {"lambda2_rate", "rad/s", "rate of lambda2"},
      {"lambda3_rate", "rad/s", "spin rate"},
      {"motor_torque", "N m", "torque that drives lambda3 along the profile (0 when free)"},
      {"energy_kinetic", "J", "kinetic energy incl. the lower shaft"},
      {"energy_gravity", "J", "gravity potential, zero at the joint height"},
      {"energy_elastic", "J", "strain energy 1/2 eta^T K eta"},
      {"energy_total", "J", "sum of the three"},
      {"spin_momentum", "N m s", "angular momentum about the vertical e3"}};
  for (const auto& t : tanks) {
    ch.push_back({t.name + ".radial", "m", "tank-centre displacement, radial (outward)"});
    ch.push_back({t.name + ".tangential", "m", "tank-centre displacement, tangential (spin direction)"});
    ch.push_back({t.name + ".vertical", "m", "tank-centre displacement, vertical"});
    for (const auto& [k, v] : t.liquid->outputs())
      ch.push_back({t.name + "." + k, k.starts_with("liquid_centre") ? "m" : k.starts_with("pendulum") ? "rad" : "1",
                    "liquid model output"});
  }
  for (const auto& tip : am.tips) {
    ch.push_back({tip.name + ".tip_v", "m", "own tip deflection along local y"});
    ch.push_back({tip.name + ".tip_w", "m", "own tip deflection along local z"});
  }
  ctx.declare_channels(ch);

  DrivenMotion dm;
  dm.driven = {p.collar, p.collar, !p.free_spin};
  const SpinProfile sp = p.spin;
  dm.at = [sp](double t, Eigen::Vector3d& q, Eigen::Vector3d& qd, Eigen::Vector3d& qdd) {
    const auto v = sp.at(t);
    q << 0, 0, v.angle;
    qd << 0, 0, v.rate;
    qdd << 0, 0, v.accel;
  };
  FlexIntegrator it(am, p.integrator, dm);
  Eigen::VectorXd q0 = Eigen::VectorXd::Zero(3 + n), qd0 = q0;
  if (!p.collar) {
    q0(0) = p.initial_lambda1;
    q0(1) = p.initial_lambda2;
    qd0(0) = p.initial_lambda1_rate;
    qd0(1) = p.initial_lambda2_rate;
  }
  if (p.free_spin) qd0(2) = sp.at(0).rate;
  const double dt = p.integrator.dt;
  auto inputs_at = [&](double t, const Eigen::VectorXd& q) {
    Inputs in;
    for (const auto& t2 : tanks) add_liquid(am, t2, in);
    const auto hk = HookeKinematics::at(q.head<3>(), Eigen::Vector3d::Zero());
    for (const auto& im : p.impulses) {
      const double dur = im.duration > 0 ? im.duration : dt;
      // Rectangular pulse on (time, time + dur]; the step ending at t carries it.
      if (t > im.time + 1e-12 * dt && t <= im.time + dur + 1e-9 * dt) {
        const Vec3 f_o = hk.t.transpose() * (im.impulse / dur);
        in.loads.push_back({am.body_index(im.body), im.offset, f_o, Vec3::Zero()});
      }
    }
    return in;
  };
  it.initialize(0, q0, qd0, inputs_at(0, q0));

  const int64_t steps = static_cast<int64_t>(std::ceil(p.end_time / dt - 1e-9));
  const double out_dt = p.output_interval > 0 ? p.output_interval : dt;
  double next_out = 0;
  std::vector<double> row(ch.size());
  double max_l1 = 0, max_l2 = 0, max_torque = 0;
  auto emit = [&]() {
    const Eigen::VectorXd& q = it.q();
    const Eigen::VectorXd& qd = it.qd();
    const Evaluation& ev = it.evaluation();
    const Eigen::VectorXd pm = ev.m * qd;
    const double kin = 0.5 * qd.dot(pm);
    const auto hk = HookeKinematics::at(q.head<3>(), qd.head<3>());
    double grav = am.gravity * hk.b.dot(am.c0 + am.s1 * q.tail(n));
    Inputs in;
    for (const auto& t : tanks) add_liquid(am, t, in);
    for (const auto& e : in.extra) grav += am.gravity * e.mass * hk.b.dot(e.r0 + e.s * q.tail(n));
    const double el = 0.5 * q.tail(n).dot(am.k * q.tail(n));
    std::size_t c = 0;
    for (int i = 0; i < 3; ++i) row[c++] = q(i);
    for (int i = 0; i < 3; ++i) row[c++] = qd(i);
    row[c++] = it.driven_forces()(2);
    row[c++] = kin;
    row[c++] = grav;
    row[c++] = el;
    row[c++] = kin + grav + el;
    row[c++] = pm(2);
    for (const auto& t : tanks) {
      const Vec3 u = am.bodies[t.body].frame.translation * q.tail(n);
      row[c++] = u.dot(t.radial);
      row[c++] = u.dot(t.tangential);
      row[c++] = u.z();
      for (const auto& [k, v] : t.liquid->outputs()) row[c++] = v;
    }
    for (const auto& tip : am.tips) {
      row[c++] = tip.v.dot(q.tail(n));
      row[c++] = tip.w.dot(q.tail(n));
    }
    ctx.record(it.time(), row);
    max_l1 = std::max(max_l1, std::abs(q(0)));
    max_l2 = std::max(max_l2, std::abs(q(1)));
    max_torque = std::max(max_torque, std::abs(it.driven_forces()(2)));
  };
  emit();
  next_out += out_dt;
  int64_t step = 0;
  int unconverged = 0;
  auto finish_summary = [&](double t) {
    ctx.set_summary({"degrees_of_freedom", double(3 + n), "", "1"});
    ctx.set_summary({"steps", double(step), "", "1"});
    ctx.set_summary({"max_abs_lambda1", max_l1, "", "rad"});
    ctx.set_summary({"max_abs_lambda2", max_l2, "", "rad"});
    ctx.set_summary({"max_abs_motor_torque", max_torque, "", "N m"});
    ctx.set_summary({"unconverged_steps", double(unconverged), "", "1"});
    for (const auto& tr : tanks) {
      const Vec3 u = am.bodies[tr.body].frame.translation * it.q().tail(n);
      ctx.set_summary({tr.name + ".final_radial", u.dot(tr.radial), "", "m"});
    }
    ctx.set_summary({"end_time", t, "", "s"});
  };
  const double size = [&] {
    double s = 1.0;
    for (const auto& b : p.model.beams) s = std::max(s, b.root.norm() + b.length);
    return s;
  }();
  for (step = 1; step <= steps; ++step) {
    if (driver.should_stop(it.time(), step - 1)) {
      finish_summary(it.time());
      return driver.finish(driver.outcome());
    }
    const double tn = step * dt;
    Eigen::VectorXd qguess = it.q();
    const bool ok = it.step(inputs_at(tn, qguess));
    if (!it.last_converged()) ++unconverged;
    const bool blown = !ok || it.q().tail(n).lpNorm<Eigen::Infinity>() > 10 * size ||
                       it.qd().head(3).lpNorm<Eigen::Infinity>() > 1e4;
    if (blown) {
      if (ok) emit();
      finish_summary(it.time());
      return driver.finish(SolverOutcome::diverged(
          "state left the finite range (elastic coordinate > 10 model sizes or rate > 1e4 rad/s)", step, it.time()));
    }
    for (auto& t : tanks) {
      t.liquid->advance(kinematics(am, it, t), dt);
      if (const std::string f = t.liquid->failure(); !f.empty()) {
        emit();
        finish_summary(it.time());
        return driver.finish(SolverOutcome::diverged("liquid of tank '" + t.name + "': " + f, step, it.time()));
      }
    }
    if (it.time() + 1e-9 * dt >= next_out || step == steps) {
      emit();
      next_out += out_dt;
    }
    driver.progress(it.time(), step);
  }
  finish_summary(it.time());
  return driver.finish(SolverOutcome::completed(steps, it.time()));
}

}  // namespace fsdyn::flex
