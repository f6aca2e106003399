#include "solvers/rig/simulate.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "solvers/common/dormand_prince.h"
#include "solvers/common/run_driver.h"
#include "solvers/rig/equilibrium.h"
#include "solvers/rig/rig_model.h"

namespace fsdyn::rig {

std::vector<ChannelInfo> rig_channels() {
  std::vector<ChannelInfo> c = {
      {"psi", "rad", "spin angle of the lower shaft"},
      {"lambda1", "rad", "Hooke-joint angle about shaft-fixed y2 (pitch)"},
      {"lambda2", "rad", "Hooke-joint angle about body-fixed x3 (yaw)"},
      {"theta1", "rad", "radial angle of pendulum 1"},
      {"phi1", "rad", "tangential angle of pendulum 1"},
      {"theta2", "rad", "radial angle of pendulum 2"},
      {"phi2", "rad", "tangential angle of pendulum 2"},
      {"psi_rate", "rad/s", "spin rate"},
      {"lambda1_rate", "rad/s", "rate of lambda1"},
      {"lambda2_rate", "rad/s", "rate of lambda2"},
      {"theta1_rate", "rad/s", "rate of theta1"},
      {"phi1_rate", "rad/s", "rate of phi1"},
      {"theta2_rate", "rad/s", "rate of theta2"},
      {"phi2_rate", "rad/s", "rate of phi2"},
      {"beta", "rad", "half-cone angle arccos(cos lambda1 cos lambda2)"},
      {"mode1", "rad", "pendulum mode 1 amplitude (phi1 + phi2) / 2"},
      {"mode2", "rad", "pendulum mode 2 amplitude (phi1 - phi2) / 2"},
      {"mode3", "rad", "pendulum mode 3 amplitude -(eps1 - eps2) / 2, both masses up"},
      {"mode4", "rad", "pendulum mode 4 amplitude -(eps1 + eps2) / 2, mass 1 up, mass 2 down"},
      {"motor_torque", "N m", "torque holding the spin profile (0 in free spin)"},
      {"kinetic_energy", "J", "T"},
      {"potential_energy", "J", "V"},
      {"jacobi", "J", "Jacobi integral h = T - Omega p_psi + V"},
      {"angular_momentum_z", "kg m^2/s", "p_psi, angular momentum about the spin axis z1"},
      {"composite_ix", "kg m^2", "composite inertia about O along x4"},
      {"composite_iy", "kg m^2", "composite inertia about O along y4"},
      {"composite_iz", "kg m^2", "composite inertia about O along z4"},
      {"cm_x", "m", "composite mass centre, x1"},
      {"cm_y", "m", "composite mass centre, y1"},
      {"cm_z", "m", "composite mass centre, z1"},
  };
  return c;
}

namespace {

// Maps the integrator state to (q, qdot): driven spin keeps 12 states (free coordinates and rates) and takes
// psi from the profile; free spin keeps all 14.
struct StateMap {
  const RigParams& p;
  bool free_spin;
  void unpack(double t, const Eigen::VectorXd& x, Vec7* q, Vec7* qd, double* psi_dd) const {
    if (free_spin) {
      *q = x.head<7>();
      *qd = x.tail<7>();
      *psi_dd = 0;
    } else {
      (*q)[kPsi] = spin_angle(p.spin, t);
      (*qd)[kPsi] = spin_rate(p.spin, t);
      q->tail<6>() = x.head<6>();
      qd->tail<6>() = x.tail<6>();
      *psi_dd = spin_acceleration(p.spin, t);
    }
  }
};

}  // namespace

void initial_state(const RigParams& p, double* q7, double* qd7) {
  Vec7 q = Vec7::Zero(), qd = Vec7::Zero();
  const double d = droop_angle(p.hinge_radius, p.pendulum_length, p.spin.rate, p.gravity);
  q[kLambda1] = p.lambda1;
  q[kLambda2] = p.lambda2;
  q[kTheta1] = (p.absolute_pendulum_angles ? 0 : -d) + p.d_theta1;
  q[kTheta2] = (p.absolute_pendulum_angles ? 0 : d) + p.d_theta2;
  q[kPhi1] = p.d_phi1;
  q[kPhi2] = p.d_phi2;
  for (int i = 1; i < kNumCoords; ++i) qd[i] = p.rates[i];
  qd[kPsi] = spin_rate(p.spin, 0);
  for (int i = 0; i < kNumCoords; ++i) {
    q7[i] = q[i];
    qd7[i] = qd[i];
  }
}

SolverOutcome run_rig(const RigParams& p, SolverContext& ctx) {
  const RigModel model(p);
  const bool free_spin = p.spin.free_spin;
  const StateMap map{p, free_spin};
  const int n = free_spin ? 14 : 12;
  const double delta = droop_angle(p.hinge_radius, p.pendulum_length, p.spin.rate, p.gravity);

  Vec7 q0, qd0;
  initial_state(p, q0.data(), qd0.data());
  Eigen::VectorXd x0(n);
  if (free_spin) x0 << q0, qd0;
  else x0 << q0.tail<6>(), qd0.tail<6>();

  auto rhs = [&](double t, const Eigen::VectorXd& x, Eigen::VectorXd& dx) {
    Vec7 q, qd, qdd;
    double psi_dd;
    map.unpack(t, x, &q, &qd, &psi_dd);
    model.accelerations(q, qd, psi_dd, free_spin, &qdd, nullptr);
    if (free_spin) dx << qd, qdd;
    else dx << qd.tail<6>(), qdd.tail<6>();
  };
  OdeOptions opt;
  opt.rtol = p.rtol;
  opt.atol = p.atol;
  if (p.max_step > 0) opt.h_max = p.max_step;
  DormandPrince ode(rhs, opt);
  ode.reset(0, x0);

  ctx.declare_channels(rig_channels());
  std::vector<double> row(rig_channels().size());
  double max_l1 = 0, max_l2 = 0, max_beta = 0, h0 = 0, h_last = 0;
  bool first = true;
  auto emit = [&](double t, const Eigen::VectorXd& x) {
    Vec7 q, qd, qdd;
    double psi_dd, tau;
    map.unpack(t, x, &q, &qd, &psi_dd);
    model.accelerations(q, qd, psi_dd, free_spin, &qdd, &tau);
    const Energies e = model.energies(q, qd);
    const CompositeProperties c = model.composite(q);
    const double eps1 = q[kTheta1] + delta, eps2 = q[kTheta2] - delta;
    std::size_t k = 0;
    for (int i = 0; i < kNumCoords; ++i) row[k++] = q[i];
    for (int i = 0; i < kNumCoords; ++i) row[k++] = qd[i];
    const double beta = half_cone_angle(q[kLambda1], q[kLambda2]);
    row[k++] = beta;
    row[k++] = 0.5 * (q[kPhi1] + q[kPhi2]);
    row[k++] = 0.5 * (q[kPhi1] - q[kPhi2]);
    row[k++] = -0.5 * (eps1 - eps2);
    row[k++] = -0.5 * (eps1 + eps2);
    row[k++] = tau;
    row[k++] = e.kinetic;
    row[k++] = e.potential;
    row[k++] = e.jacobi;
    row[k++] = e.p_psi;
    row[k++] = c.inertia_o_body(0, 0);
    row[k++] = c.inertia_o_body(1, 1);
    row[k++] = c.inertia_o_body(2, 2);
    row[k++] = c.center_world.x();
    row[k++] = c.center_world.y();
    row[k++] = c.center_world.z();
    ctx.record(t, row);
    max_l1 = std::max(max_l1, std::abs(q[kLambda1]));
    max_l2 = std::max(max_l2, std::abs(q[kLambda2]));
    max_beta = std::max(max_beta, beta);
    if (first) h0 = e.jacobi;
    first = false;
    h_last = e.jacobi;
  };

  const int il1 = free_spin ? 1 : 0;  // index of lambda1 in the integrator state
  auto collar_g = [&](double, const Eigen::VectorXd& x) {
    return p.collar_limit - std::max(std::abs(x[il1]), std::abs(x[il1 + 1]));
  };
  auto chart_g = [&](double, const Eigen::VectorXd& x) {
    return std::min({std::abs(std::cos(x[il1 + 3])), std::abs(std::cos(x[il1 + 5])), std::abs(std::cos(x[il1]))}) -
           kChartLimit;
  };

  auto finish = [&](SolverOutcome out) {
    ctx.set_summary({"droop_angle", delta, "", "rad"});
    ctx.set_summary({"max_abs_lambda1", max_l1, "", "rad"});
    ctx.set_summary({"max_abs_lambda2", max_l2, "", "rad"});
    ctx.set_summary({"max_beta", max_beta, "", "rad"});
    ctx.set_summary({"jacobi_change", h_last - h0, "", "J"});
    ctx.set_summary({"accepted_steps", static_cast<double>(ode.accepted_steps()), "", "1"});
    ctx.set_summary({"rejected_steps", static_cast<double>(ode.rejected_steps()), "", "1"});
    ctx.set_summary({"rhs_evaluations", static_cast<double>(ode.evaluations()), "", "1"});
    ctx.set_summary({"end_time_reached", out.time, "", "s"});
    return out;
  };

  emit(0, x0);
  ctx.set_summary({"collar_contact_time", 0, "none", "s"});
  const double dt_sample = 1.0 / p.sample_rate;
  int64_t next_sample = 1;
  int64_t steps = 0;
  bool collar_seen = collar_g(0, x0) <= 0;
  if (collar_seen) ctx.set_summary({"collar_contact_time", 0, "", "s"});
  Eigen::VectorXd xs(n);
  const double t_end = p.end_time;

  // Dense output: the samples do not constrain the steps, so the driver gives the stop and progress parts.
  RunDriver driver(ctx, t_end, 0);
  while (ode.t() < t_end) {
    if (driver.should_stop(ode.t(), steps)) return finish(driver.outcome());
    const OdeStepStatus st = ode.step(t_end);
    if (st != OdeStepStatus::kOk)
      return finish(SolverOutcome::diverged("integration failed at t = " + std::to_string(ode.t()) + " s: " +
                                                to_string(st),
                                            steps, ode.t()));
    ++steps;

    // Earliest event inside this step.
    double t_stop = ode.t();
    std::string stop_reason;
    double t_event;
    if (ode.locate_root(chart_g, 1e-12, &t_event)) {
      ode.interpolate(t_event, xs);
      const bool joint = std::abs(std::cos(xs[il1])) <= kChartLimit + 1e-9;
      t_stop = t_event;
      stop_reason = joint ? "JOINT_CHART_SINGULAR" : "PENDULUM_CHART_SINGULAR";
    }
    double t_collar = std::numeric_limits<double>::infinity();
    if (!collar_seen && ode.locate_root(collar_g, 1e-12, &t_event) && t_event <= t_stop) {
      t_collar = t_event;
      collar_seen = true;
      ctx.set_summary({"collar_contact_time", t_collar, "", "s"});
      if (p.collar_action == CollarAction::kStop) {
        t_stop = t_collar;
        stop_reason = "COLLAR_CONTACT";
      }
    }
    // Samples inside (t_prev, t_stop].
    for (;;) {
      const double ts = static_cast<double>(next_sample) * dt_sample;
      if (ts > t_stop * (1 + 1e-14) + 1e-14 || ts > t_end * (1 + 1e-14)) break;
      ode.interpolate(std::min(ts, t_end), xs);
      emit(std::min(ts, t_end), xs);
      ++next_sample;
    }
    if (!stop_reason.empty()) {
      ode.interpolate(t_stop, xs);
      emit(t_stop, xs);
      const std::string what = stop_reason == "COLLAR_CONTACT"
                                   ? "collar contact: |lambda| reached " + FieldViolations::format(p.collar_limit) + " rad"
                                   : "chart singularity: |cos| of a pendulum or joint angle fell to " +
                                         FieldViolations::format(kChartLimit);
      return finish(SolverOutcome::failed(stop_reason, what + " at t = " + FieldViolations::format(t_stop) + " s",
                                          steps, t_stop));
    }
    if (!ode.x().allFinite())
      return finish(SolverOutcome::diverged("non-finite state", steps, ode.t()));
    driver.progress(ode.t(), steps);
  }
  return finish(SolverOutcome::completed(steps, ode.t()));
}

}  // namespace fsdyn::rig
