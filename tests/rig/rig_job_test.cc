// The rig and sweep job kinds (jobs/rig_job.cc) end to end: every examples/rig case file parsed from its
// protobuf JSON, validated, estimated and run into a MemoryContext; bad specs answered with every violation
// named by its field path; the stability fast path. Physics references as in the solver tests
// (docs/reference/rigid-pendulum.md 5.5, 6.4, 6.5).
#include <chrono>
#include <cmath>
#include <set>
#include <string>

#include <google/protobuf/util/json_util.h>
#include <gtest/gtest.h>

#include "examples/embedded_examples.h"
#include "jobs/kinds.h"
#include "jobs/rig/spec_convert.h"
#include "jobs/rig_job.h"
#include "solvers/common/memory_context.h"

namespace fsdyn::jobs {
namespace {

fsdyn::v1::RunSpec parse(std::string_view json) {
  fsdyn::v1::RunSpec spec;
  const auto st = google::protobuf::util::JsonStringToMessage(std::string(json), &spec);
  EXPECT_TRUE(st.ok()) << st.ToString();
  return spec;
}

const fsdyn::v1::RunSpec& example(const std::string& name) {
  for (const auto& e : fsdyn::examples::embedded_examples())
    if (e.name == name) {
      static thread_local fsdyn::v1::RunSpec spec;
      spec = parse(e.json);
      return spec;
    }
  ADD_FAILURE() << "no example " << name;
  static fsdyn::v1::RunSpec empty;
  return empty;
}

std::set<std::string> paths(const FieldViolations& v) {
  std::set<std::string> s;
  for (const auto& f : v.list()) s.insert(f.field);
  return s;
}

TEST(RigJob, EveryExampleValidatesAndRuns) {
  int n = 0;
  for (const auto& e : fsdyn::examples::embedded_examples()) {
    if (e.name.substr(0, 4) != "rig/") continue;
    ++n;
    const fsdyn::v1::RunSpec spec = parse(e.json);
    const JobKind* kind = find_job_kind(spec.kind_case());
    ASSERT_NE(kind, nullptr) << e.name;
    FieldViolations v;
    kind->validate(spec, v);
    for (const auto& f : v.list()) ADD_FAILURE() << e.name << ": " << f.field << ": " << f.description;
    if (!v.empty()) continue;
    const ResourceEstimate est = kind->estimate(spec);
    EXPECT_GT(est.samples, 0) << e.name;
    MemoryContext ctx;
    const SolverOutcome out = kind->run(spec, ctx);
    EXPECT_GT(ctx.sample_count(), 0u) << e.name;
    // The case files are chosen to end before any collar stop or chart limit (docs/rig.md "Examples").
    EXPECT_EQ(out.status, SolverStatus::kCompleted) << e.name << ": " << out.reason << " " << out.message;
  }
  EXPECT_GE(n, 17);
}

// The seed's tables as named case files (issue 3 item 7): 1S, 1C, 3S, 3C, 1E, 1SE, 2E, 2SE, S1-S4.
TEST(RigJob, SeedRunsHaveCaseFiles) {
  std::set<std::string> names;
  for (const auto& e : fsdyn::examples::embedded_examples()) names.insert(std::string(e.name));
  for (const char* want : {"rig/cams_1s", "rig/cams_1c", "rig/cams_3s", "rig/cams_3c", "rig/exp_1e", "rig/exp_1se",
                           "rig/exp_2e", "rig/exp_2se", "rig/satell_s1", "rig/satell_s2", "rig/satell_s3",
                           "rig/satell_s4", "rig/seed_nominal", "rig/satell_s2_si"})
    EXPECT_TRUE(names.count(want)) << want;
  bool sweep = false;
  for (const auto& e : fsdyn::examples::embedded_examples())
    if (e.name.substr(0, 4) == "rig/" && parse(e.json).has_sweep()) sweep = true;
  EXPECT_TRUE(sweep);
}

// The SI case file is the US one converted: same lambda(1 s) of S2 (spec 6.5: +0.1192, -0.0260).
TEST(RigJob, SiCaseFileMatchesScenario) {
  MemoryContext ctx;
  ASSERT_EQ(rig_job_kind().run(example("rig/satell_s2_si"), ctx).status, SolverStatus::kCompleted);
  EXPECT_NEAR(ctx.value("lambda1", 100), 0.1192, 1.5e-4);
  EXPECT_NEAR(ctx.value("lambda2", 100), -0.0260, 1.5e-4);
}

// The server's demo case: S2 in 1 g for 2 s, lambda(1 s) = (+0.1192, -0.0260) (spec 6.5), well under 1 s.
TEST(RigJob, SeedNominalIsShortAndMatchesScenario) {
  const fsdyn::v1::RunSpec& spec = example("rig/seed_nominal");
  MemoryContext ctx;
  const auto t0 = std::chrono::steady_clock::now();
  const SolverOutcome out = rig_job_kind().run(spec, ctx);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ASSERT_EQ(out.status, SolverStatus::kCompleted);
  EXPECT_LT(wall, 1.0);  // a property of the demo case file (not a timing test of the solver)
  const std::size_t i = 100;  // t = 1 s at 100 Hz
  EXPECT_NEAR(ctx.times()[i], 1.0, 1e-12);
  EXPECT_NEAR(ctx.value("lambda1", i), 0.1192, 1.5e-4);
  EXPECT_NEAR(ctx.value("lambda2", i), -0.0260, 1.5e-4);
  // SI outputs: composite inertia of S2 about x4 is 0.48712 slug ft^2 (spec 3.6) = 0.66044 kg m^2.
  EXPECT_NEAR(ctx.summary("composite_ix").number, 0.48712 * rig_spec::kSlugFt2, 1e-3 * rig_spec::kSlugFt2);
  EXPECT_NEAR(ctx.summary("cg_height").number, 0.076004 * rig_spec::kFoot, 1e-6);
  EXPECT_EQ(ctx.summary("verdict").text, "asymptotically_stable");
}

// S1 (fails Eq. 15): collar contact recorded just before 0.930 s (spec G3 on its 200-Hz grid).
TEST(RigJob, SatellS1RecordsCollarContact) {
  MemoryContext ctx;
  rig_job_kind().run(example("rig/satell_s1"), ctx);
  const double t = ctx.summary("collar_contact_time").number;
  EXPECT_GT(t, 0.925);
  EXPECT_LE(t, 0.930);
  EXPECT_EQ(ctx.summary("hessian_index").number, 1);
}

// A US spec and the same rig typed in SI give the same angles (unit conversion, spec K8).
TEST(RigJob, UsAndSiSpecsAgree) {
  fsdyn::v1::RunSpec us = example("rig/seed_nominal");
  // Fix p in both: left unset it is balanced in each system's standard gravity, and 32.174 ft/s^2 (the
  // seed's) is 9.806635 m/s^2, not 9.80665.
  us.mutable_rig()->mutable_upper()->set_cg_height(0.07600420268);
  fsdyn::v1::RunSpec si = us;
  auto* r = si.mutable_rig();
  r->set_units(fsdyn::v1::RigSpec::SI);
  using namespace rig_spec;
  r->mutable_upper()->set_mass(us.rig().upper().mass() * kSlug);
  r->mutable_upper()->set_cg_height(0.07600420268 * kFoot);
  r->mutable_upper()->mutable_inertia()->set_xx(0.444 * kSlugFt2);
  r->mutable_upper()->mutable_inertia()->set_yy(0.233 * kSlugFt2);
  r->mutable_upper()->mutable_inertia()->set_zz(0.448 * kSlugFt2);
  r->set_shaft_inertia(0.01 * kSlugFt2);
  r->mutable_tanks()->set_hinge_radius(0.833 * kFoot);
  r->mutable_tanks()->set_hinge_height(-0.6973 * kFoot);
  r->mutable_pendulum()->set_mass(0.0354 * kSlug);
  r->mutable_pendulum()->set_length(0.1625 * kFoot);
  r->set_gravity(32.174 * kFoot);
  for (auto set : {&fsdyn::v1::RigDamping::set_theta1, &fsdyn::v1::RigDamping::set_phi1, &fsdyn::v1::RigDamping::set_theta2,
                   &fsdyn::v1::RigDamping::set_phi2})
    (r->mutable_damping()->*set)(0.002 * kFtLbfS);
  MemoryContext cu, cs;
  rig_job_kind().run(us, cu);
  rig_job_kind().run(si, cs);
  ASSERT_EQ(cu.sample_count(), cs.sample_count());
  double err = 0;
  for (std::size_t i = 0; i < cu.sample_count(); ++i)
    err = std::max(err, std::abs(cu.value("lambda1", i) - cs.value("lambda1", i)) +
                            std::abs(cu.value("phi1", i) - cs.value("phi1", i)));
  EXPECT_LT(err, 1e-10);
}

TEST(RigJob, BadRigSpecNamesEveryViolation) {
  fsdyn::v1::RunSpec spec = example("rig/seed_nominal");
  auto* r = spec.mutable_rig();
  r->mutable_upper()->set_mass(-1);
  r->mutable_upper()->mutable_inertia()->set_zz(5.0);  // > xx + yy
  r->mutable_pendulum()->set_tank_radius(0.1);           // length 0.1625 is not shorter
  r->mutable_integrator()->set_rtol(0.5);
  r->set_sample_rate(-5);
  r->mutable_collar()->set_limit(2.0);
  r->mutable_damping()->set_lambda1(-0.1);
  r->mutable_initial()->set_phi1(std::nan(""));
  r->mutable_tanks()->set_hinge_radius(0);
  FieldViolations v;
  rig_job_kind().validate(spec, v);
  const auto p = paths(v);
  for (const char* want : {"rig.upper.mass", "rig.upper.inertia", "rig.pendulum.length", "rig.integrator.rtol",
                           "rig.sample_rate", "rig.collar.limit", "rig.damping.lambda1", "rig.initial.phi1",
                           "rig.tanks.hinge_radius"})
    EXPECT_TRUE(p.count(want)) << "missing " << want;
  for (const auto& f : v.list()) EXPECT_FALSE(f.description.empty()) << f.field;
}

TEST(RigJob, MissingPendulumModelAndBadTank) {
  fsdyn::v1::RunSpec spec = example("rig/seed_nominal");
  spec.mutable_rig()->clear_pendulum();
  FieldViolations v;
  rig_job_kind().validate(spec, v);
  EXPECT_EQ(paths(v), std::set<std::string>{"rig.pendulum_model"});
  auto* t = spec.mutable_rig()->mutable_spherical_tank();
  t->set_radius(0.25);
  t->set_fill_fraction(0.99);
  t->set_liquid_density(-1);
  FieldViolations w;
  rig_job_kind().validate(spec, w);
  EXPECT_EQ(paths(w), (std::set<std::string>{"rig.spherical_tank.fill_fraction", "rig.spherical_tank.liquid_density"}));
}

TEST(RigJob, BadSweepSpecNamesEveryViolation) {
  fsdyn::v1::RunSpec spec = example("rig/sweep_s3_iyy");
  auto* s = spec.mutable_sweep();
  s->mutable_axes(0)->set_parameter("upper.inertia.qq");
  auto* a1 = s->add_axes();
  a1->set_parameter("spin.rate");
  a1->set_from(1);
  a1->set_to(2);
  a1->set_count(0);
  s->mutable_base()->mutable_upper()->mutable_inertia()->set_xx(-1);
  FieldViolations v;
  sweep_job_kind().validate(spec, v);
  const auto p = paths(v);
  for (const char* want : {"sweep.axes[0].parameter", "sweep.axes[1].count", "sweep.base.upper.inertia.xx"})
    EXPECT_TRUE(p.count(want)) << "missing " << want;
  fsdyn::v1::RunSpec three = example("rig/sweep_s3_iyy");
  for (int i = 0; i < 2; ++i) *three.mutable_sweep()->add_axes() = three.sweep().axes(0);
  FieldViolations w;
  sweep_job_kind().validate(three, w);
  EXPECT_TRUE(paths(w).count("sweep.axes"));
}

// The zero-g S3 sweep over I_yy finds the Mode-1 boundary where the composite I_z - I_y = 2 m_p l cg^2 / r
// (spec 5.5, R3): I_yy = I_zz - m_u p^2 - 2 m_p cg^2 - 2 m_p l cg^2 / r = 0.30084 slug ft^2.
TEST(RigJob, SweepFindsModeOneBoundary) {
  MemoryContext ctx;
  const SolverOutcome out = sweep_job_kind().run(example("rig/sweep_s3_iyy"), ctx);
  ASSERT_EQ(out.status, SolverStatus::kCompleted);
  EXPECT_EQ(ctx.sample_count(), 81u);
  const double m_p = 0.0354, l = 0.1625, r = 0.833, cg = -0.4484, m_u = 0.5701, p = 0.061398;
  const double iyy = 0.320 - m_u * p * p - 2 * m_p * cg * cg - 2 * m_p * l * cg * cg / r;
  EXPECT_NEAR(ctx.summary("first_verdict_change").number / rig_spec::kSlugFt2, iyy, 5e-4);
  EXPECT_EQ(ctx.value("verdict", 0), 1);   // c = 0 below the boundary: neutral
  EXPECT_EQ(ctx.value("verdict", 80), 2);  // above: divergence
  EXPECT_EQ(ctx.value("hessian_index", 80), 1);
}

// The 100 x 100 S1 map: the Mode-4 divergence boundary of R6 (I_xx = 0.45819 in 1 g) separates Hessian index
// 1 from 0 in every I_yy column.
TEST(RigJob, SweepMapShowsModeFourBoundary) {
  MemoryContext ctx;
  const SolverOutcome out = sweep_job_kind().run(example("rig/sweep_s1_ixx_iyy"), ctx);
  ASSERT_EQ(out.status, SolverStatus::kCompleted);
  ASSERT_EQ(ctx.sample_count(), 10000u);
  for (std::size_t i = 0; i < ctx.sample_count(); ++i) {
    const double ixx = ctx.value("param1", i) / rig_spec::kSlugFt2;
    if (ixx < 0.4567) {
      EXPECT_EQ(ctx.value("hessian_index", i), 0) << ixx;
    } else if (ixx > 0.4597) {
      EXPECT_EQ(ctx.value("hessian_index", i), 1) << ixx;
      EXPECT_EQ(ctx.value("verdict", i), 2) << ixx;
    }
  }
}

TEST(RigJob, StabilityFastPath) {
  fsdyn::v1::RigStabilityReport rep;
  const FieldViolations v = analyze_rig_stability(example("rig/satell_s1").rig(), &rep);
  ASSERT_TRUE(v.empty());
  EXPECT_EQ(rep.verdict(), "unstable");
  EXPECT_EQ(rep.hessian_index(), 1);
  EXPECT_EQ(rep.classification(), "odd_index");
  EXPECT_FALSE(rep.eq15_pass());
  EXPECT_TRUE(rep.eq11_pass());
  EXPECT_EQ(rep.eigenvalues_size(), 12);
  EXPECT_EQ(rep.stiffness_matrix_size(), 36);
  EXPECT_NEAR(rep.droop_angle(), 1.283825, 1e-6);
  EXPECT_NEAR(rep.eq15_threshold(), 0.011453 * rig_spec::kSlugFt2, 1e-5 * rig_spec::kSlugFt2);
  fsdyn::v1::RigSpec bad = example("rig/satell_s1").rig();
  bad.mutable_upper()->set_mass(0);
  fsdyn::v1::RigStabilityReport untouched;
  const FieldViolations w = analyze_rig_stability(bad, &untouched);
  EXPECT_TRUE(paths(w).count("rig.upper.mass"));
  EXPECT_EQ(untouched.eigenvalues_size(), 0);
}

}  // namespace
}  // namespace fsdyn::jobs
