// Reproduction-level checks: the qualitative outcomes of the paper's Table 1 (spec section 11, T20-T25),
// each case run once at full length (spec 10.16) and shared by the tests. Label: long.
// References: the paper's reported outcomes (spec 8.3) and the prototype's figures (spec 9.2-9.3); where the
// spec records a mismatch with the paper (ii vs iii, the speed level, the turning of iv and v, the passive
// onset times) the value is printed next to the paper's and not asserted (docs/swim.md discusses each).
// Tolerances: the ratios and signs of docs/reference/swimming-beam.md 11 (T20: speed(i) > 1.5 speed(ii);
// T21: v > 10 iii; T22: head / tail bending 30 % / 50 %; T23: identical to i to 1e-12 up to t = 50).
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <memory>

#include "solvers/common/memory_context.h"
#include "solvers/swim/swim.h"
#include "solvers/swim/table1.h"

namespace fsdyn::swim {
namespace {

struct CaseRun {
  std::unique_ptr<MemoryContext> ctx;
  SolverOutcome outcome;
  double summary(const std::string& k) const { return ctx->summary(k).number; }
  double speed() const { return std::hypot(summary("mean_vx"), summary("mean_vy")); }
  // Centre-of-mass position at time t (samples every 0.1 s).
  Vec2 com_at(double t) const {
    const auto& ts = ctx->times();
    std::size_t i = 0;
    while (i + 1 < ts.size() && ts[i] < t - 1e-9) ++i;
    return {ctx->value("com_x", i), ctx->value("com_y", i)};
  }
  double mean_speed(double t0, double t1) const { return (com_at(t1) - com_at(t0)).norm() / (t1 - t0); }
};

const CaseRun& run_case(const std::string& name) {
  static std::map<std::string, CaseRun> cache;
  auto it = cache.find(name);
  if (it != cache.end()) return it->second;
  CaseRun r;
  r.ctx = std::make_unique<MemoryContext>();
  r.outcome = run_swim(*table1_case(name), *r.ctx);
  std::printf("case %-4s: status %d, mean v = (%+.3e, %+.3e) m/s, speed %.3e m/s, heading change %+.4f rad, "
              "onset %s, max |psi| head/tail half %.4f/%.4f rad, wall %.1f s\n",
              name.c_str(), static_cast<int>(r.outcome.status), r.summary("mean_vx"), r.summary("mean_vy"),
              r.speed(), r.summary("heading_change"),
              r.ctx->summary("instability_onset").text == "none"
                  ? "none"
                  : std::to_string(r.summary("instability_onset")).c_str(),
              r.summary("max_joint_angle_head_half"), r.summary("max_joint_angle_tail_half"), r.summary("wall_time"));
  return cache.emplace(name, std::move(r)).first->second;
}

TEST(Table1, T20_CasesI_II_III_SwimLeftHeadFirst) {
  const CaseRun &i = run_case("i"), &ii = run_case("ii"), &iii = run_case("iii");
  for (const CaseRun* c : {&i, &ii, &iii}) {
    ASSERT_EQ(c->outcome.status, SolverStatus::kCompleted);
    EXPECT_LT(c->summary("mean_vx"), 0);
    EXPECT_LT(std::abs(c->summary("mean_vy")), 0.1 * std::abs(c->summary("mean_vx")));
  }
  std::printf("speed i/ii = %.2f, i/iii = %.2f (> 1.5; prototype 4, 4); ii/iii = %.3f (paper > 1, prototype ~1:"
              " not gated)\n", i.speed() / ii.speed(), i.speed() / iii.speed(), ii.speed() / iii.speed());
  std::printf("case i speed %.3e m/s (prototype 2.30e-3; paper figure suggests ~1e-2)\n", i.speed());
  EXPECT_GT(i.speed(), 1.5 * ii.speed());
  EXPECT_GT(i.speed(), 1.5 * iii.speed());
}

TEST(Table1, T21_CaseV_MuchFasterThanIII) {
  const CaseRun &v = run_case("v"), &iii = run_case("iii");
  ASSERT_EQ(v.outcome.status, SolverStatus::kCompleted);
  std::printf("v: speed %.3e m/s = %.1f x iii (> 10; prototype ~80), direction (%+.3e, %+.3e), heading change "
              "%+.3f rad (paper: quarter circle to the right, -1.57)\n", v.speed(), v.speed() / iii.speed(),
              v.summary("mean_vx"), v.summary("mean_vy"), v.summary("heading_change"));
  EXPECT_GT(v.speed(), 10 * iii.speed());
}

TEST(Table1, T22_NonUniformStiffness) {
  const CaseRun &vi = run_case("vi"), &vii = run_case("vii"), &i = run_case("i");
  EXPECT_LT(vi.summary("mean_vx"), 0);
  EXPECT_LT(vii.summary("mean_vx"), 0);
  EXPECT_GT(vii.speed(), vi.speed());
  EXPECT_LT(vi.speed(), i.speed());
  const double r6 = vi.summary("max_joint_angle_head_half") / vi.summary("max_joint_angle_tail_half");
  const double r7 = vii.summary("max_joint_angle_head_half") / vii.summary("max_joint_angle_tail_half");
  std::printf("head/tail max joint angle: vi %.3f (< 0.3; prototype 0.17), vii %.3f (> 0.5; prototype 0.79)\n", r6, r7);
  EXPECT_LT(r6, 0.3);
  EXPECT_GT(r7, 0.5);
}

TEST(Table1, T23_CaseVIII_IdenticalToIThenSlowsDown) {
  const CaseRun &viii = run_case("viii"), &i = run_case("i");
  double worst = 0;
  const auto& ts = viii.ctx->times();
  for (std::size_t s = 0; s < ts.size() && ts[s] <= 50 + 1e-9; ++s)
    for (const char* ch : {"com_x", "com_y", "theta_1", "theta_9", "work"})
      worst = std::max(worst, std::abs(viii.ctx->value(ch, s) - i.ctx->value(ch, s)));
  const double before = viii.mean_speed(10, 50), after = viii.mean_speed(60, 100);
  std::printf("viii: max deviation from i up to t = 50: %.2e (tol 1e-12); mean speed [10,50] %.3e, [60,100] %.3e m/s"
              " (prototype 2.3e-3 -> ~5e-6)\n", worst, before, after);
  EXPECT_LT(worst, 1e-12);
  EXPECT_LT(after, before);
}

TEST(Table1, T24_CaseIX_HeadOnlySlowLeft) {
  const CaseRun &ix = run_case("ix"), &i = run_case("i");
  std::printf("ix: mean v_x %.3e m/s, speed ratio ix/i %.3f (< 1; prototype 0.24)\n", ix.summary("mean_vx"),
              ix.speed() / i.speed());
  EXPECT_LT(ix.summary("mean_vx"), 0);
  EXPECT_LT(ix.speed(), i.speed());
}

TEST(Table1, T25_PassiveCoastsBecomeUnstable) {
  std::map<std::string, double> onset;
  for (const char* name : {"x", "xi", "xii"}) {
    const CaseRun& c = run_case(name);
    ASSERT_EQ(c.outcome.status, SolverStatus::kCompleted);
    ASSERT_NE(c.ctx->summary("instability_onset").text, "none") << name;
    onset[name] = c.summary("instability_onset");
    std::size_t s10 = 0;
    while (c.ctx->times()[s10] < 10 - 1e-9) ++s10;
    std::printf("%-3s: onset %.2f s (paper %s), heading change at t = 10: %+.4f rad (paper x: ~pi)\n", name,
                onset[name], std::string(name) == "x" ? "2.13" : (std::string(name) == "xi" ? "4.4" : "5.26"),
                c.ctx->value("heading", s10) - M_PI);
    EXPECT_LT(onset[name], 100.0);
  }
  // xi and xii behave much alike (paper): onsets within 10 %.
  EXPECT_NEAR(onset["xi"], onset["xii"], 0.1 * onset["xi"]);
}

}  // namespace
}  // namespace fsdyn::swim
