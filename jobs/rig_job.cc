// Job kinds "rig" (one nonlinear run) and "sweep" (stability map), over solvers/rig. Spec -> SI parameters:
// jobs/rig/spec_convert.h. Both kinds are stateless and safe to call from several workers at once.
#include "jobs/rig_job.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <thread>

#include "jobs/kinds.h"
#include "jobs/prepare.h"
#include "jobs/rig/cfd_liquid_convert.h"
#include "jobs/rig/spec_convert.h"
#include "solvers/rig/rig.h"

namespace fsdyn::jobs {

namespace {

void fill_report(const fsdyn::rig::StabilityAnalysis& a, fsdyn::v1::RigStabilityReport* r) {
  r->Clear();
  r->set_spin_rate(a.spin_rate);
  r->set_droop_angle(a.droop);
  for (int i = 1; i < 7; ++i) r->add_equilibrium(a.lin.q_eq[i]);
  r->set_equilibrium_residual(a.lin.residual);
  for (auto e : a.eigenvalues) {
    auto* ev = r->add_eigenvalues();
    ev->set_real(e.real());
    ev->set_imag(e.imag());
  }
  r->set_max_real_part(a.max_real_part);
  r->set_tolerance(a.tolerance);
  for (int i = 0; i < 6; ++i) r->add_hessian_eigenvalues(a.hessian_eigenvalues[i]);
  r->set_hessian_index(a.hessian_index);
  r->set_classification(fsdyn::rig::to_string(a.hessian_class));
  r->set_verdict(fsdyn::rig::to_string(a.verdict));
  r->set_composite_ix(a.composite_inertia.x());
  r->set_composite_iy(a.composite_inertia.y());
  r->set_composite_iz(a.composite_inertia.z());
  r->set_total_mass(a.total_mass);
  r->set_eq11_threshold(a.seed_rules.eq11_threshold);
  r->set_eq11_margin(a.seed_rules.eq11_margin);
  r->set_eq11_pass(a.seed_rules.eq11_pass());
  r->set_eq15_threshold(a.seed_rules.eq15_threshold);
  r->set_eq15_margin(a.seed_rules.eq15_margin);
  r->set_eq15_pass(a.seed_rules.eq15_pass());
  r->set_mode1_threshold(a.mode1_threshold);
  r->set_mode1_margin(a.mode1_margin);
  r->set_mode4_threshold(a.mode4_threshold);
  r->set_mode4_margin(a.mode4_margin);
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) {
      r->add_mass_matrix(a.lin.mass(i, j));
      r->add_gyroscopic_matrix(a.lin.gyroscopic(i, j));
      r->add_damping_matrix(a.lin.damping(i, j));
      r->add_stiffness_matrix(a.lin.stiffness(i, j));
    }
}

// Summary entries of the linear analysis, shared by the rig run.
void stability_summary(const fsdyn::rig::StabilityAnalysis& a, SolverContext& ctx) {
  ctx.set_summary({"max_real_part", a.max_real_part, "", "1/s"});
  ctx.set_summary({"verdict", 0, fsdyn::rig::to_string(a.verdict), ""});
  ctx.set_summary({"hessian_index", static_cast<double>(a.hessian_index), "", "1"});
  ctx.set_summary({"classification", 0, fsdyn::rig::to_string(a.hessian_class), ""});
  ctx.set_summary({"composite_ix", a.composite_inertia.x(), "", "kg m^2"});
  ctx.set_summary({"composite_iy", a.composite_inertia.y(), "", "kg m^2"});
  ctx.set_summary({"composite_iz", a.composite_inertia.z(), "", "kg m^2"});
  ctx.set_summary({"eq11_margin", a.seed_rules.eq11_margin, "", "kg m^2"});
  ctx.set_summary({"eq15_margin", a.seed_rules.eq15_margin, "", "kg m^2"});
  std::string eig;
  char buf[64];
  for (auto e : a.eigenvalues) {
    std::snprintf(buf, sizeof buf, "%s%.6g%+.6gi", eig.empty() ? "" : " ", e.real(), e.imag());
    eig += buf;
  }
  ctx.set_summary({"eigenvalues", 0, eig, "1/s"});
}

// Rig: 30 channels (rig_channels()) at sample_rate over end_time.
ResourceEstimate estimate_rig(const fsdyn::rig::RigParams& p) {
  ResourceEstimate e;
  const double rows = std::floor(p.end_time * p.sample_rate) + 2;
  e.samples = rows * static_cast<double>(fsdyn::rig::rig_channels().size());
  // DOPRI5 takes ~ (fastest frequency) * T * (1/rtol)^(1/5) / 8 steps on this model (measured: 20 s of S2
  // at rtol 1e-10 is 10383 steps, bench/rig); the fastest frequency is the Mode-3 pendulum
  // Omega sqrt((r + l) / l), plus the gravity pendulum sqrt(g / l).
  const double w = std::abs(p.spin.rate) * std::sqrt((p.hinge_radius + p.pendulum_length) / p.pendulum_length) +
                   std::sqrt(p.gravity / p.pendulum_length) + 1;
  e.steps = w * p.end_time * std::pow(1.0 / p.rtol, 0.2) / 8;
  e.memory_bytes = e.samples * 8 + 64e3;
  return e;
}

// Sweep: one analysis point per grid point; axes, 3 verdict columns and 2 nonlinear ones per point.
ResourceEstimate estimate_sweep(const fsdyn::rig::SweepParams& s) {
  ResourceEstimate e;
  double n = 1;
  for (const auto& a : s.axes) n *= std::max(1, a.count);
  e.steps = n;
  e.samples = n * (s.axes.size() + 3 + (s.nonlinear ? 2 : 0));
  e.memory_bytes = n * 128 + e.samples * 8 + 1e5 * std::max(1u, std::thread::hardware_concurrency());
  return e;
}

SolverOutcome run_rig_with_summary(const fsdyn::rig::RigParams& p, SolverContext& ctx) {
  stability_summary(fsdyn::rig::analyze_stability(p), ctx);
  ctx.set_summary({"cg_height", p.cg_height, "", "m"});
  return fsdyn::rig::run_rig(p, ctx);
}

}  // namespace

FieldViolations analyze_rig_stability(const fsdyn::v1::RigSpec& rig, fsdyn::v1::RigStabilityReport* report) {
  FieldViolations v;
  FieldViolations scoped = v.scoped("rig");
  fsdyn::rig::RigParams p;
  rig_spec::to_params(rig, scoped, &p);
  if (v.empty()) fill_report(fsdyn::rig::analyze_stability(p), report);
  return v;
}

JobKind rig_job_kind() {
  JobKind k{"rig", fsdyn::v1::RunSpec::kRig, {}};
  k.convert = [](const fsdyn::v1::RunSpec& spec) -> StatusOr<PreparedRun> {
    FieldViolations v;
    FieldViolations scoped = v.scoped("rig");
    if (spec.rig().has_cfd_liquid()) {  // the rig with CFD tanks (docs/rig_cfd.md)
      rig_spec::validate_cfd(spec.rig(), scoped);
      if (!v.empty()) return invalid_spec(v);
      return prepared(rig_spec::estimate_cfd(spec.rig()), spec.rig(), rig_spec::run_cfd);
    }
    fsdyn::rig::RigParams p;
    rig_spec::to_params(spec.rig(), scoped, &p);
    if (!v.empty()) return invalid_spec(v);
    const ResourceEstimate e = estimate_rig(p);  // before p moves into the run
    return prepared(e, std::move(p), run_rig_with_summary);
  };
  return k;
}

JobKind sweep_job_kind() {
  JobKind k{"sweep", fsdyn::v1::RunSpec::kSweep, {}};
  k.convert = [](const fsdyn::v1::RunSpec& spec) -> StatusOr<PreparedRun> {
    FieldViolations v;
    FieldViolations scoped = v.scoped("sweep");
    fsdyn::rig::SweepParams s;
    rig_spec::to_sweep_params(spec.sweep(), scoped, &s);
    if (!v.empty()) return invalid_spec(v);
    const ResourceEstimate e = estimate_sweep(s);  // before s moves into the run
    return prepared(e, std::move(s), [](const fsdyn::rig::SweepParams& in, SolverContext& ctx) {
      return fsdyn::rig::run_sweep(in, ctx);
    });
  };
  return k;
}

}  // namespace fsdyn::jobs
