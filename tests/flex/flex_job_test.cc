// The flex job adapter (jobs/flex_job.cc): every examples/flex case file parses into fsdyn.v1.RunSpec,
// validates clean and runs a shortened version into a MemoryContext; bad specs name every violated field with
// its "flex."-prefixed path at once.
#include <gtest/gtest.h>

#include <google/protobuf/util/json_util.h>

#include <set>

#include "examples/embedded_examples.h"
#include "jobs/kinds.h"
#include "solvers/common/memory_context.h"

namespace fsdyn::jobs {
namespace {

fsdyn::v1::RunSpec parse(std::string_view json) {
  fsdyn::v1::RunSpec spec;
  const auto st = google::protobuf::util::JsonStringToMessage(std::string(json), &spec);
  EXPECT_TRUE(st.ok()) << st.message();
  return spec;
}

std::set<std::string> fields(const FieldViolations& v) {
  std::set<std::string> out;
  for (const auto& f : v.list()) out.insert(f.field);
  return out;
}

TEST(FlexJob, EveryExampleValidatesAndRunsShortened) {
  const JobKind* k = find_job_kind(fsdyn::v1::RunSpec::kFlex);
  ASSERT_NE(k, nullptr);
  int count = 0;
  for (const auto& ex : fsdyn::examples::embedded_examples()) {
    if (ex.name.substr(0, 5) != "flex/") continue;
#ifndef FSDYN_HAVE_COUPLE
    // The coupled examples need fsdyn_couple (FSDYN_SOLVERS with couple); this build rejects them.
    if (std::string_view(ex.json).find("\"SLOSH\"") != std::string_view::npos) continue;
#endif
    ++count;
    fsdyn::v1::RunSpec spec = parse(ex.json);
    FieldViolations v;
    k->validate(spec, v);
    ASSERT_TRUE(v.empty()) << ex.name << ": " << v.list()[0].field << " " << v.list()[0].description;
    spec.mutable_flex()->set_end_time(std::min(0.1, spec.flex().end_time()));
    const ResourceEstimate est = k->estimate(spec);
    EXPECT_GT(est.cells, 3) << ex.name;
    MemoryContext ctx;
    const SolverOutcome out = k->run(spec, ctx);
    EXPECT_EQ(out.status, SolverStatus::kCompleted) << ex.name << " " << out.message;
    EXPECT_GT(ctx.sample_count(), 1u) << ex.name;
    // Every recorded value is finite.
    for (const auto& c : ctx.channels())
      for (double x : ctx.series(c.name)) ASSERT_TRUE(std::isfinite(x)) << ex.name << " " << c.name;
  }
  EXPECT_GE(count, 7);
}

// The 2.3 spin-up to 60 rpm, run in full from its case file (spec 6.6 P4, here with frozen liquid): the tank
// oscillates about the static flare of the same model at 60 rpm (computed independently by the modal job's
// equilibrium), mean over the last second within 5 %, at 2-5 Hz (spec 5.6: flare mode 3.3-3.5 Hz). Against the
// experiment (19 mm) the frozen liquid over-predicts by about a third; the spec's 19 mm +- 30 % acceptance is
// for the sloshing-coupled run, which needs solvers/slosh, so it is only reported here.
TEST(FlexJob, Spinup60RpmExampleOscillatesAboutStaticFlare) {
  const JobKind* k = find_job_kind(fsdyn::v1::RunSpec::kFlex);
  fsdyn::v1::RunSpec spec;
  for (const auto& ex : fsdyn::examples::embedded_examples())
    if (ex.name == "flex/spinup_60rpm") spec = parse(ex.json);
  ASSERT_TRUE(spec.has_flex());
  MemoryContext ctx;
  ASSERT_EQ(k->run(spec, ctx).status, SolverStatus::kCompleted);
  fsdyn::v1::RunSpec modal = spec;
  modal.mutable_flex()->set_analysis(fsdyn::v1::FlexSpec::MODAL);
  modal.mutable_flex()->mutable_modal()->set_spin_rate(spec.flex().spin().rate());
  MemoryContext mctx;
  ASSERT_EQ(k->run(modal, mctx).status, SolverStatus::kCompleted);
  const double static_radial = mctx.summary("tank1.static_radial").number;
  const auto r = ctx.series("tank1.radial");
  const auto& t = ctx.times();
  double mean = 0;
  int n = 0, crossings = 0;
  for (std::size_t i = 0; i < r.size(); ++i)
    if (t[i] >= 2.0) mean += r[i], ++n;
  mean /= n;
  for (std::size_t i = 1; i < r.size(); ++i)
    if (t[i] >= 2.0 && (r[i] - mean) * (r[i - 1] - mean) < 0) ++crossings;
  const double hz = crossings / 2.0 / (t.back() - 2.0);
  std::printf("spinup_60rpm: mean radial %.2f mm over the last second (static %.2f mm, experiment 19 mm), "
              "oscillation %.2f Hz, lowest mode %.2f Hz\n", 1e3 * mean, 1e3 * static_radial, hz,
              mctx.value("frequency", 0));
  EXPECT_NEAR(mean, static_radial, 0.05 * static_radial);
  EXPECT_GT(hz, 2.0);
  EXPECT_LT(hz, 5.0);
}

// The SLOSH liquid (FlexLiquid.slosh, docs/flex.md coupled mode): every bad value names its field and rule;
// zeros take the defaults.
TEST(FlexJob, BadSloshLiquidNamesEveryField) {
  const JobKind* k = find_job_kind(fsdyn::v1::RunSpec::kFlex);
  ASSERT_NE(k, nullptr);
  fsdyn::v1::RunSpec spec;
  for (const auto& ex : fsdyn::examples::embedded_examples())
    if (ex.name == "flex/coupled_spinup_60rpm") spec = parse(ex.json);
  ASSERT_TRUE(spec.has_flex());
  {
    fsdyn::v1::RunSpec zeros = spec;
    zeros.mutable_flex()->mutable_tanks(1)->mutable_liquid()->mutable_slosh()->Clear();
    FieldViolations v;
    k->validate(zeros, v);
    const auto got = fields(v);
#ifdef FSDYN_HAVE_COUPLE
    EXPECT_TRUE(v.empty()) << v.list()[0].field << " " << v.list()[0].description;
#else
    EXPECT_TRUE(got.count("flex.tanks[0].liquid.model"));
#endif
  }
  auto* s = spec.mutable_flex()->mutable_tanks(0)->mutable_liquid()->mutable_slosh();
  s->set_cells_per_radius(100);
  s->set_fill_fraction(1.5);
  s->set_density(-1);
  s->set_viscosity(-2);
  s->set_tank_radius(-0.1);
  s->set_cfl(0.9);
  s->set_coupling(static_cast<fsdyn::v1::FlexSloshLiquid::Coupling>(7));
  FieldViolations v;
  k->validate(spec, v);
  const auto got = fields(v);
  for (const char* f : {"cells_per_radius", "fill_fraction", "density", "viscosity", "tank_radius", "cfl", "coupling"})
    EXPECT_TRUE(got.count(std::string("flex.tanks[0].liquid.slosh.") + f)) << "missing " << f;
  EXPECT_FALSE(got.count("flex.tanks[1].liquid.slosh.cfl"));
  for (const auto& x : v.list()) EXPECT_FALSE(x.description.empty()) << x.field;
}

TEST(FlexJob, BadSpecNamesEveryFieldPath) {
  const JobKind* k = find_job_kind(fsdyn::v1::RunSpec::kFlex);
  ASSERT_NE(k, nullptr);
  fsdyn::v1::RunSpec spec;
  for (const auto& ex : fsdyn::examples::embedded_examples())
    if (ex.name == "flex/s1_spinup_no_tilt") spec = parse(ex.json);
  auto* f = spec.mutable_flex();
  f->mutable_beams(0)->set_length(-1);
  f->mutable_beams(1)->mutable_section()->set_diameter(0);
  f->mutable_beams(1)->mutable_section()->set_area(0);
  f->mutable_bodies(0)->set_mass(0);
  f->mutable_joints(2)->clear_parents();
  f->mutable_joints(2)->add_parents("nowhere");
  f->mutable_integrator()->set_dt(0.2);  // omega dt = 1.26 for the explicit rigid phase
  f->mutable_integrator()->set_gamma(0.7);
  f->mutable_integrator()->set_beta(0.3);
  f->add_impulses()->set_body("no_such_body");
  FieldViolations v;
  k->validate(spec, v);
  const auto got = fields(v);
  for (const char* want : {"flex.model.beams[0].length", "flex.model.beams[1].section.area",
                           "flex.model.bodies[0].mass", "flex.model.joints[2].parents[0]", "flex.integrator.dt",
                           "flex.integrator.beta", "flex.impulses[0].body"})
    EXPECT_TRUE(got.count(want)) << "missing " << want;
  for (const auto& x : v.list()) EXPECT_FALSE(x.description.empty()) << x.field;
  // A cycle and a dangling member.
  fsdyn::v1::RunSpec cyc;
  auto* c = cyc.mutable_flex();
  c->set_end_time(1);
  auto* b = c->add_bodies();
  b->set_name("a");
  b->set_mass(1);
  b = c->add_bodies();
  b->set_name("b");
  b->set_mass(1);
  b = c->add_bodies();
  b->set_name("lonely");
  b->set_mass(1);
  auto* j = c->add_joints();
  j->set_child("a");
  j->add_parents("b");
  j = c->add_joints();
  j->set_child("b");
  j->add_parents("a");
  FieldViolations v2;
  k->validate(cyc, v2);
  const auto got2 = fields(v2);
  EXPECT_TRUE(got2.count("flex.model.joints[0].parents")) << "cycle not reported";
  EXPECT_TRUE(got2.count("flex.model.bodies[2].name")) << "unattached body not reported";
}

}  // namespace
}  // namespace fsdyn::jobs
