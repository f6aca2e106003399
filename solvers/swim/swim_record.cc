// run_swim: the Swimmer driven into a SolverContext (channels, samples, summary, progress, stop).
#include <algorithm>
#include <cmath>
#include <numbers>

#include "solvers/common/run_driver.h"
#include "solvers/swim/swim.h"

namespace fsdyn::swim {

std::vector<ChannelInfo> swim_channels(int n) {
  std::vector<ChannelInfo> c;
  for (int k = 1; k <= n; ++k) {
    const std::string s = std::to_string(k);
    c.push_back({"x_" + s, "m", "centre of element " + s + " (1 = head), x"});
    c.push_back({"y_" + s, "m", "centre of element " + s + ", y"});
    c.push_back({"theta_" + s, "rad", "tangent angle of element " + s});
  }
  const std::vector<ChannelInfo> rest = {
      {"head_x", "m", "head tip (s = 0), x"},
      {"head_y", "m", "head tip, y"},
      {"tail_x", "m", "tail tip (s = l), x"},
      {"tail_y", "m", "tail tip, y"},
      {"com_x", "m", "centre of mass, x"},
      {"com_y", "m", "centre of mass, y"},
      {"com_vx", "m/s", "centre-of-mass velocity over the last step, x"},
      {"com_vy", "m/s", "centre-of-mass velocity over the last step, y"},
      {"heading", "rad", "angle of the tail-to-head chord (unwrapped; pi = swimming towards -x)"},
      {"p_x", "kg m/s", "total (beam + fluid) linear momentum map, x"},
      {"p_y", "kg m/s", "total linear momentum map, y"},
      {"l_z", "kg m^2/s", "total angular momentum map about the origin"},
      {"fluid_px", "kg m/s", "fluid impulse, x (paper mode)"},
      {"fluid_py", "kg m/s", "fluid impulse, y"},
      {"e_beam", "J", "beam kinetic energy of the last step"},
      {"e_fluid", "J", "fluid kinetic energy of the last step (per unit depth)"},
      {"e_stored", "J", "stored bending energy at the step midpoint"},
      {"e_total", "J", "e_beam + e_fluid + e_stored"},
      {"work", "J", "cumulative work of the joint torques"},
      {"e_balance", "J", "e_total - e_total(0) - work"},
      {"newton_iterations", "1", "Newton iterations of the last step"},
      {"newton_residual", "N m s", "final max|R| of the last step"},
  };
  c.insert(c.end(), rest.begin(), rest.end());
  return c;
}

namespace {

struct Recorder {
  const Swimmer& sw;
  SolverContext& ctx;
  double e0 = 0;
  double heading = std::numbers::pi;
  Vec2 head0, tail0;
  std::vector<double> row;

  Vec2 head() const { return sw.model().chain.head_tip(sw.model().chain.centres(sw.q()), sw.q()); }
  Vec2 tail() const { return sw.model().chain.tail_tip(sw.model().chain.centres(sw.q()), sw.q()); }

  void update_heading() {
    const Vec2 c = head() - tail();
    const double raw = std::atan2(c.y(), c.x());
    double d = raw - heading;
    d -= 2 * std::numbers::pi * std::round(d / (2 * std::numbers::pi));
    heading += d;
  }

  void record() {
    const int n = sw.model().chain.n_elements();
    const auto r = sw.model().chain.centres(sw.q());
    row.clear();
    for (int k = 0; k < n; ++k) {
      row.push_back(r[k].x());
      row.push_back(r[k].y());
      row.push_back(sw.q()[Chain::theta_index(k)]);
    }
    const Vec2 h = head(), t = tail(), c = sw.centre_of_mass(), v = sw.centre_of_mass_velocity();
    const Vec2 p = sw.linear_momentum(), pf = sw.fluid_impulse();
    const StepEnergy& e = sw.energy();
    const double et = e.beam + e.fluid + e.stored;
    const double vals[] = {h.x(), h.y(), t.x(), t.y(), c.x(), c.y(), v.x(), v.y(), heading, p.x(), p.y(),
                           sw.angular_momentum(), pf.x(), pf.y(), e.beam, e.fluid, e.stored, et, sw.work(),
                           et - e0 - sw.work(), static_cast<double>(sw.newton_iterations()),
                           sw.newton_residual()};
    row.insert(row.end(), std::begin(vals), std::end(vals));
    ctx.record(sw.time(), row);
  }
};

}  // namespace

SolverOutcome run_swim(const SwimParams& p, SolverContext& ctx) {
  RunDriver driver(ctx, p.end_time, 0);  // fixed steps: the driver's stop, progress and wall time
  Swimmer sw(p);
  ctx.declare_channels(swim_channels(p.elements));
  Recorder rec{sw, ctx, 0.0, std::numbers::pi, Vec2::Zero(), Vec2::Zero(), {}};
  rec.e0 = sw.energy().beam + sw.energy().fluid + sw.energy().stored;
  rec.head0 = rec.head();
  rec.tail0 = rec.tail();
  rec.record();
  const Vec2 com0 = sw.centre_of_mass();
  const Vec2 p0 = sw.linear_momentum();
  const double l0 = sw.angular_momentum();
  const int n = p.elements;
  const int64_t steps = static_cast<int64_t>(std::llround(p.end_time / p.time_step));
  double drift_p = 0, drift_l = 0, max_res = 0, max_rel_e = 0, onset = -1;
  int max_it = 0;
  double max_psi_head = 0, max_psi_tail = 0;
  double mean_theta0 = 0;
  for (int k = 0; k < n; ++k) mean_theta0 += sw.q()[Chain::theta_index(k)] / n;
  int64_t last_recorded = 0;
  SolverOutcome outcome = SolverOutcome::completed(steps, steps * p.time_step);
  for (int64_t s = 0; s < steps; ++s) {
    if (driver.should_stop(sw.time(), sw.step_index())) {
      outcome = driver.outcome();
      break;
    }
    if (!sw.step()) {
      if (last_recorded != sw.step_index()) rec.record();
      char msg[160];
      std::snprintf(msg, sizeof msg, "Newton did not converge in step %lld at t = %.6g s (max|R| = %.3g > tol %.3g)",
                    static_cast<long long>(sw.step_index() + 1), sw.time() + p.time_step, sw.newton_residual(),
                    p.newton_tolerance);
      ctx.log(msg);
      outcome = SolverOutcome::diverged(msg, sw.step_index() + 1, sw.time() + p.time_step);
      break;
    }
    rec.update_heading();
    drift_p = std::max(drift_p, (sw.linear_momentum() - p0).cwiseAbs().maxCoeff());
    drift_l = std::max(drift_l, std::abs(sw.angular_momentum() - l0));
    max_res = std::max(max_res, sw.newton_residual());
    max_it = std::max(max_it, sw.newton_iterations());
    const double et = sw.energy().beam + sw.energy().fluid + sw.energy().stored;
    if (rec.e0 > 0) max_rel_e = std::max(max_rel_e, std::abs(et - rec.e0) / rec.e0);
    const VecX psi = sw.model().chain.joint_angles(sw.q());
    for (int j = 0; j + 1 < n; ++j) {
      const double sj = (j + 1) * sw.model().chain.dl();
      double& m = sj < 0.5 * p.length ? max_psi_head : max_psi_tail;
      m = std::max(m, std::abs(psi[j]));
    }
    if (onset < 0) {
      const double thr = p.instability_threshold * p.length;
      if (std::abs(rec.head().y() - rec.head0.y()) > thr || std::abs(rec.tail().y() - rec.tail0.y()) > thr)
        onset = sw.time();
    }
    if (sw.step_index() % p.output_every == 0 || sw.step_index() == steps) {
      rec.record();
      last_recorded = sw.step_index();
    }
    driver.progress(sw.time(), sw.step_index());
  }
  const double t = std::max(sw.time(), 1e-300);
  const Vec2 disp = sw.centre_of_mass() - com0;
  double mean_theta = 0;
  for (int k = 0; k < n; ++k) mean_theta += sw.q()[Chain::theta_index(k)] / n;
  ctx.set_summary({"mean_vx", disp.x() / t, "", "m/s"});
  ctx.set_summary({"mean_vy", disp.y() / t, "", "m/s"});
  ctx.set_summary({"mean_speed", disp.norm() / t, "", "m/s"});
  ctx.set_summary({"heading_change", rec.heading - std::numbers::pi, "", "rad"});
  ctx.set_summary({"net_rotation", mean_theta - mean_theta0, "", "rad"});
  if (onset >= 0) ctx.set_summary({"instability_onset", onset, "", "s"});
  else ctx.set_summary({"instability_onset", 0, "none", "s"});
  ctx.set_summary({"max_linear_momentum_drift", drift_p, "", "kg m/s"});
  ctx.set_summary({"max_angular_momentum_drift", drift_l, "", "kg m^2/s"});
  ctx.set_summary({"max_relative_energy_deviation", max_rel_e, "", "1"});
  ctx.set_summary({"max_newton_iterations", static_cast<double>(max_it), "", "1"});
  ctx.set_summary({"max_newton_residual", max_res, "", "N m s"});
  ctx.set_summary({"max_joint_angle_head_half", max_psi_head, "", "rad"});
  ctx.set_summary({"max_joint_angle_tail_half", max_psi_tail, "", "rad"});
  ctx.set_summary({"model", 0, p.variant == LagrangianVariant::kPaper ? "paper mode, paper-faithful L_d"
                                                                       : "paper mode, angle variant", ""});
  return driver.finish(outcome);
}

}  // namespace fsdyn::swim
