#include "solvers/rig/sweep.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <thread>

#include "solvers/common/run_driver.h"
#include "solvers/rig/equilibrium.h"
#include "solvers/rig/simulate.h"
#include "solvers/rig/stability.h"

namespace fsdyn::rig {

namespace {

using Setter = std::function<void(RigParams*, double)>;

const std::map<std::string, Setter>& setters() {
  static const std::map<std::string, Setter> m = {
      {"upper.mass", [](RigParams* p, double v) { p->upper_mass = v; }},
      {"upper.inertia.xx", [](RigParams* p, double v) { p->i_xx = v; }},
      {"upper.inertia.yy", [](RigParams* p, double v) { p->i_yy = v; }},
      {"upper.inertia.zz", [](RigParams* p, double v) { p->i_zz = v; }},
      {"upper.cg_height", [](RigParams* p, double v) { p->cg_height = v; }},
      {"tanks.hinge_radius", [](RigParams* p, double v) { p->hinge_radius = v; }},
      {"tanks.hinge_height", [](RigParams* p, double v) { p->hinge_height = v; }},
      {"pendulum.mass", [](RigParams* p, double v) { p->pendulum_mass = v; }},
      {"pendulum.length", [](RigParams* p, double v) { p->pendulum_length = v; }},
      {"spin.rate", [](RigParams* p, double v) { p->spin.rate = v; }},
      {"gravity", [](RigParams* p, double v) { p->gravity = v; }},
      {"damping.lambda", [](RigParams* p, double v) { p->damping.c[kLambda1] = p->damping.c[kLambda2] = v; }},
      {"damping.pendulum",
       [](RigParams* p, double v) { for (int i : {kTheta1, kPhi1, kTheta2, kPhi2}) p->damping.c[i] = v; }},
  };
  return m;
}

// A context that keeps only the summary (for the optional nonlinear run of a point).
class SummaryOnlyContext final : public SolverContext {
 public:
  explicit SummaryOnlyContext(const std::atomic<bool>& stop) : stop_(stop) {}
  void declare_channels(std::vector<ChannelInfo>) override {}
  void record(double, std::span<const double>) override {}
  void set_summary(SummaryValue v) override { summary_[v.key] = v; }
  bool stop_requested() const override { return stop_.load(std::memory_order_relaxed); }
  void report_progress(double, double, int64_t) override {}
  std::string artifact_dir() const override { return {}; }
  void log(std::string_view) override {}
  std::map<std::string, SummaryValue> summary_;

 private:
  const std::atomic<bool>& stop_;
};

SweepPoint evaluate_point(const SweepParams& s, int64_t index, const std::atomic<bool>& stop) {
  SweepPoint pt;
  RigParams p = s.base;
  const int n2 = s.axes.size() > 1 ? s.axes[1].count : 1;
  const int k[2] = {static_cast<int>(index / n2), static_cast<int>(index % n2)};
  for (std::size_t a = 0; a < s.axes.size(); ++a) {
    pt.values[a] = s.axes[a].value(k[a]);
    set_sweep_parameter(s.axes[a].parameter, pt.values[a], &p);
  }
  if (s.rebalance_cg_height) p.cg_height = balanced_cg_height(p, p.spin.rate, s.g_balance);
  FieldViolations v;
  validate(p, v);
  if (!v.empty()) {
    pt.max_real_part = std::numeric_limits<double>::quiet_NaN();
    pt.verdict = -1;
    return pt;
  }
  const StabilityAnalysis a = analyze_stability(p);
  pt.max_real_part = a.max_real_part;
  pt.verdict = static_cast<int>(a.verdict);
  pt.hessian_index = a.hessian_index;
  if (s.nonlinear) {
    SummaryOnlyContext ctx(stop);
    run_rig(p, ctx);
    pt.max_abs_lambda = std::max(ctx.summary_["max_abs_lambda1"].number, ctx.summary_["max_abs_lambda2"].number);
    const SummaryValue& c = ctx.summary_["collar_contact_time"];
    pt.collar_contact_time = c.text == "none" ? -1 : c.number;
  }
  return pt;
}

int64_t point_count(const SweepParams& s) {
  int64_t n = 1;
  for (const auto& a : s.axes) n *= std::max(1, a.count);
  return n;
}

// Evaluates every point on `threads` workers; `poll` runs on the calling thread every 20 ms with the number
// of finished points and returns true to stop.
std::vector<SweepPoint> evaluate_all(const SweepParams& s, const std::function<bool(int64_t)>& poll,
                                     bool* stopped) {
  const int64_t n = point_count(s);
  std::vector<SweepPoint> pts(n);
  std::atomic<int64_t> next{0}, done{0};
  std::atomic<bool> stop{false};
  int threads = s.threads > 0 ? s.threads : static_cast<int>(std::thread::hardware_concurrency());
  threads = static_cast<int>(std::clamp<int64_t>(threads, 1, std::max<int64_t>(1, n)));
  std::vector<std::thread> workers;
  for (int w = 0; w < threads; ++w)
    workers.emplace_back([&] {
      for (int64_t i; !stop.load(std::memory_order_relaxed) && (i = next.fetch_add(1)) < n;) {
        pts[i] = evaluate_point(s, i, stop);
        done.fetch_add(1);
      }
    });
  while (done.load() < n) {
    if (poll && poll(done.load())) {
      stop = true;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    // Exit the wait when every worker has run out of points (also after a stop).
    if (next.load() >= n && done.load() >= n) break;
  }
  for (auto& t : workers) t.join();
  *stopped = stop.load();
  return pts;
}

}  // namespace

const std::vector<std::string>& sweep_parameter_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> v;
    for (const auto& [k, _] : setters()) v.push_back(k);
    return v;
  }();
  return names;
}

bool set_sweep_parameter(const std::string& name, double v, RigParams* p) {
  const auto it = setters().find(name);
  if (it == setters().end()) return false;
  it->second(p, v);
  return true;
}

void validate(const SweepParams& s, FieldViolations& out) {
  if (s.axes.empty() || s.axes.size() > 2) {
    out.add("axes", "must list 1 or 2 parameters, got " + std::to_string(s.axes.size()));
    return;
  }
  int64_t n = 1;
  for (std::size_t i = 0; i < s.axes.size(); ++i) {
    FieldViolations a = out.scoped("axes[" + std::to_string(i) + "]");
    const SweepAxis& ax = s.axes[i];
    if (setters().find(ax.parameter) == setters().end()) {
      std::string list;
      for (const auto& nm : sweep_parameter_names()) list += (list.empty() ? "" : ", ") + nm;
      a.add("parameter", "unknown parameter \"" + ax.parameter + "\"; one of: " + list);
    }
    a.require_finite("from", ax.from);
    a.require_finite("to", ax.to);
    if (ax.count < 1 || ax.count > 1000) a.add("count", "must be in [1, 1000], got " + std::to_string(ax.count));
    n *= std::max(1, ax.count);
  }
  if (s.axes.size() == 2 && s.axes[0].parameter == s.axes[1].parameter)
    out.add("axes[1].parameter", "must differ from axes[0].parameter");
  if (s.nonlinear && n > 10000) out.add("nonlinear", "a nonlinear run per point is limited to 10000 points");
}

std::vector<SweepPoint> sweep_points(const SweepParams& s) {
  bool stopped = false;
  return evaluate_all(s, nullptr, &stopped);
}

std::string sweep_csv(const SweepParams& s, const std::vector<SweepPoint>& pts) {
  std::string out;
  for (const auto& a : s.axes) out += a.parameter + ",";
  out += "max_real_part,verdict,hessian_index";
  if (s.nonlinear) out += ",max_abs_lambda,collar_contact_time";
  out += "\n";
  char buf[64];
  for (const SweepPoint& p : pts) {
    for (std::size_t a = 0; a < s.axes.size(); ++a) {
      std::snprintf(buf, sizeof buf, "%.10g,", p.values[a]);
      out += buf;
    }
    std::snprintf(buf, sizeof buf, "%.10g,%d,%d", p.max_real_part, p.verdict, p.hessian_index);
    out += buf;
    if (s.nonlinear) {
      std::snprintf(buf, sizeof buf, ",%.10g,%.10g", p.max_abs_lambda, p.collar_contact_time);
      out += buf;
    }
    out += "\n";
  }
  return out;
}

SolverOutcome run_sweep(const SweepParams& s, SolverContext& ctx) {
  const int64_t n = point_count(s);
  // The points are the run's "time": progress done / n, a stop between points, the wall time.
  RunDriver driver(ctx, static_cast<double>(n), 0);
  bool stopped = false;
  const std::vector<SweepPoint> pts = evaluate_all(
      s,
      [&](int64_t done) {
        // A sweep has no simulated time: progress is the points done (step) out of n (fraction).
        ctx.report_progress(0.0, static_cast<double>(done) / n, done);
        return driver.should_stop(static_cast<double>(done), done);
      },
      &stopped);
  return record_sweep(s, pts, driver.wall_seconds(), stopped, ctx);
}

int64_t sweep_point_count(const SweepParams& s) { return point_count(s); }

SweepPoint evaluate_sweep_point(const SweepParams& s, int64_t index) {
  const std::atomic<bool> never{false};
  return evaluate_point(s, index, never);
}

SolverOutcome record_sweep(const SweepParams& s, const std::vector<SweepPoint>& pts, double wall, bool stopped,
                           SolverContext& ctx) {
  const int64_t n = point_count(s);
  std::vector<ChannelInfo> ch;
  for (std::size_t a = 0; a < s.axes.size(); ++a)
    ch.push_back({"param" + std::to_string(a + 1), "1", "value of " + s.axes[a].parameter + " (SI)"});
  ch.push_back({"max_real_part", "1/s", "largest real part of the linearised eigenvalues"});
  ch.push_back({"verdict", "1", "0 asymptotically stable, 1 marginally stable, 2 unstable, -1 invalid point"});
  ch.push_back({"hessian_index", "1", "negative eigenvalues of the effective-potential Hessian"});
  if (s.nonlinear) {
    ch.push_back({"max_abs_lambda", "rad", "largest |lambda1| or |lambda2| of the nonlinear run"});
    ch.push_back({"collar_contact_time", "s", "first collar contact of the nonlinear run, -1 = none"});
  }
  ctx.declare_channels(ch);
  int counts[4] = {0, 0, 0, 0};  // invalid, stable, marginal, unstable
  std::vector<double> row(ch.size());
  const int64_t recorded = stopped ? 0 : n;
  for (int64_t i = 0; i < recorded; ++i) {
    const SweepPoint& p = pts[i];
    std::size_t k = 0;
    for (std::size_t a = 0; a < s.axes.size(); ++a) row[k++] = p.values[a];
    row[k++] = p.max_real_part;
    row[k++] = p.verdict;
    row[k++] = p.hessian_index;
    if (s.nonlinear) {
      row[k++] = p.max_abs_lambda;
      row[k++] = p.collar_contact_time;
    }
    ctx.record(static_cast<double>(i), row);
    ++counts[p.verdict + 1];
  }
  ctx.set_summary({"points", static_cast<double>(n), "", "1"});
  ctx.set_summary({"invalid_points", static_cast<double>(counts[0]), "", "1"});
  ctx.set_summary({"stable_points", static_cast<double>(counts[1]), "", "1"});
  ctx.set_summary({"marginal_points", static_cast<double>(counts[2]), "", "1"});
  ctx.set_summary({"unstable_points", static_cast<double>(counts[3]), "", "1"});
  ctx.set_summary({"wall_time", wall, "", "s"});
  // One-parameter sweeps: where the verdict first changes (linear interpolation of max_real_part).
  if (s.axes.size() == 1 && !stopped) {
    for (int64_t i = 1; i < n; ++i)
      if (pts[i].verdict != pts[i - 1].verdict && pts[i].verdict >= 0 && pts[i - 1].verdict >= 0) {
        const double a = pts[i - 1].max_real_part, b = pts[i].max_real_part;
        const double f = (a != b) ? std::clamp(-a / (b - a), 0.0, 1.0) : 0.5;
        ctx.set_summary({"first_verdict_change", pts[i - 1].values[0] + f * (pts[i].values[0] - pts[i - 1].values[0]),
                         "", ""});
        break;
      }
  }
  if (!ctx.artifact_dir().empty() && !stopped) {
    std::ofstream f(ctx.artifact_dir() + "/sweep.csv");
    f << sweep_csv(s, pts);
  }
  if (stopped) return SolverOutcome::stopped(0, 0);
  // No simulated time (the server shows an outcome's time as the run's sim_time): the points are the steps.
  ctx.report_progress(0.0, 1.0, n);
  return SolverOutcome::completed(n, 0.0);
}

}  // namespace fsdyn::rig
