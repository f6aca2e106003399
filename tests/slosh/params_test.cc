// Validation of SloshParams (issue 5 item 5): every violation at once, each named by its SloshSpec path.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "solvers/slosh/slosh_params.h"
#include "solvers/slosh/surface_tension.h"
#include "tests/slosh/test_cases.h"

namespace fsdyn::slosh {
namespace {

std::set<std::string> fields_of(const SloshParams& p) {
  FieldViolations v;
  p.validate(v);
  std::set<std::string> out;
  for (const auto& x : v.list()) out.insert(x.field);
  return out;
}

TEST(SloshParams, ValidTankHasNoViolations) {
  EXPECT_TRUE(fields_of(testing::water_tank(1, 0.75, 0.5, 64, 48)).empty());
  EXPECT_TRUE(fields_of(testing::dam_break(0.146, 40)).empty());
  EXPECT_TRUE(fields_of(testing::cavity(32, 100)).empty());
}

TEST(SloshParams, ReportsEveryViolationWithItsPath) {
  auto p = testing::water_tank(1, 0.75, 0.5, 64, 48);
  p.box.ny = 1;                       // grid.ny
  p.liquid.density = -5;              // liquid.density
  p.gas.viscosity = NAN;              // gas.viscosity
  p.fill.level = 2.0;                 // fill.depth (above the lid) -- grid invalid, so only finite checked
  p.cfl = 0.9;                        // numerics.cfl
  p.motion.acceleration[0] = ScalarProfile::table({0, 1, 1, 2}, {0, 1, 2, NAN});
  p.probes = {{"Left", 0.1, 0}, {"r", 7, 0}};
  const auto f = fields_of(p);
  for (const char* want : {"grid.ny", "liquid.density", "gas.viscosity", "numerics.cfl",
                           "motion.translation.x.table.times[2]", "motion.translation.x.table.values[3]",
                           "probes[0].name"})
    EXPECT_TRUE(f.count(want)) << want;
}

TEST(SloshParams, ChecksFillAndProbesAgainstTheContainer) {
  auto p = testing::water_tank(1, 0.75, 0.5, 64, 48);
  p.fill.level = 0.8;
  p.probes = {{"r", 1.5, 0}, {"r", 0.5, 0}};
  p.end_time = 0;
  p.surface_tension = -0.07;
  const auto f = fields_of(p);
  for (const char* want : {"fill.depth", "probes[0].x", "probes[1].name", "end_time", "surface_tension"})
    EXPECT_TRUE(f.count(want)) << want;
}

// Surface tension is accepted; one whose capillary limit (Brackbill et al. 1992:
// sqrt((rho_l + rho_g) h^3 / (4 pi sigma)), 0.0658 s for water/air, sigma 0.07 N/m, h = 1/64 m) falls below
// numerics.min_dt is refused.
TEST(SloshParams, SurfaceTensionAndTheCapillaryLimit) {
  auto p = testing::water_tank(1, 0.75, 0.5, 64, 48);
  p.surface_tension = 0.07;
  EXPECT_TRUE(fields_of(p).empty());
  const double h = 1.0 / 64, want = std::sqrt((998 + 1.2) * h * h * h / (4 * M_PI * 0.07));
  EXPECT_NEAR(capillary_dt(h, 998, 1.2, 0.07), want, 1e-15);
  p.min_dt = 2 * want;
  EXPECT_TRUE(fields_of(p).count("surface_tension"));
  p.min_dt = 0.5 * want;
  EXPECT_TRUE(fields_of(p).empty());
}

}  // namespace
}  // namespace fsdyn::slosh
