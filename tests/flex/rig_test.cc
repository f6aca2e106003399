// Rig checks G2, G3 and C6 of specs/seed-flexible-rig.md 6.4-6.5. References: the spec's section 5.6 [D]
// plausibility numbers from an independent FE of the same idealization (rigid arm, 5 mm rods, rigid 1.96 kg
// box tank, tilt shared): flare 3.36 Hz, twist 5.7 Hz (bending only), sway 8.98 Hz, static 60 rpm tank-centre
// displacement 23.1 mm; the experiment (seed 2.3): 19 mm at 60 rpm, tolerance 30 %. C6: exact mirror symmetry.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "solvers/common/memory_context.h"
#include "solvers/flex/flex.h"
#include "solvers/flex/modal.h"
#include "solvers/flex/seed_rig.h"

namespace fsdyn::flex {
namespace {

FlexModel idealized_rig() {
  SeedRigOptions o;
  o.rigid_arm = true;
  o.rod_elements = 8;
  o.tank_mass = 1.96;
  FlexModel m = seed_rig(o);
  return m;
}

bool has_mode_near(const ModalResult& r, double hz, double tol) {
  for (const auto& md : r.modes)
    if (std::abs(md.frequency_hz - hz) <= tol * hz) return true;
  return false;
}

TEST(Rig, G2CollarNonSpinningModes) {
  FlexModel m = idealized_rig();
  m.gravity = 0;
  const AssembledModel am = assemble(m);
  const ModalResult r = modal_analysis(am, 0.0, {true, true, true});
  std::printf("G2 lowest modes (Hz):");
  for (int i = 0; i < 8; ++i) std::printf(" %.3f", r.modes[i].frequency_hz);
  std::printf("\n");
  EXPECT_NEAR(r.modes[0].frequency_hz, 3.36, 0.02 * 3.36);
  EXPECT_TRUE(has_mode_near(r, 5.7, 0.02)) << "twist";
  EXPECT_TRUE(has_mode_near(r, 8.98, 0.02)) << "sway";
}

TEST(Rig, G3SteadySixtyRpmTankDisplacement) {
  FlexModel m = idealized_rig();
  const AssembledModel am = assemble(m);
  const ModalResult r = modal_analysis(am, 2 * std::numbers::pi, {true, true, true});
  const int tank = am.body_index("tank1");
  const double radial = (am.bodies[tank].frame.translation * r.equilibrium.tail(am.n)).x();
  std::printf("G3 tank-centre radial displacement at 60 rpm: %.2f mm (spec [D] 23.1, experiment 19)\n", 1e3 * radial);
  EXPECT_NEAR(radial, 0.019, 0.3 * 0.019);
  EXPECT_NEAR(radial, 0.0231, 0.05 * 0.0231);  // the spec's independent FE, 5 %
}

TEST(Rig, C6SymmetricRigStaysSymmetric) {
  FlexParams p;
  p.model = seed_rig({});
  p.spin = {SpinProfile::Kind::kCosineRamp, 2 * std::numbers::pi, 1.0};
  p.tanks.resize(2);
  p.tanks[0].body = "tank1";
  p.tanks[1].body = "tank2";
  p.integrator.dt = 0.005;
  p.end_time = 2.0;
  MemoryContext ctx;
  ASSERT_EQ(run(p, ctx).status, SolverStatus::kCompleted);
  double l = 0, d = 0, rmax = 0;
  for (std::size_t i = 0; i < ctx.sample_count(); ++i) {
    l = std::max({l, std::abs(ctx.value("lambda1", i)), std::abs(ctx.value("lambda2", i))});
    for (const char* c : {".radial", ".tangential", ".vertical"})
      d = std::max(d, std::abs(ctx.value(std::string("tank1") + c, i) - ctx.value(std::string("tank2") + c, i)));
    rmax = std::max(rmax, std::abs(ctx.value("tank1.radial", i)));
  }
  EXPECT_LT(l, 1e-9);
  EXPECT_LT(d, 1e-9);
  EXPECT_GT(rmax, 1e-3);  // the tanks did move
}

}  // namespace
}  // namespace fsdyn::flex
