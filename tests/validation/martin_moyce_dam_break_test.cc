// Dam break (spec 7.3 B4) on 48 x 48 cells against Martin & Moyce (1952). The validation README: simulations
// lead the experiment by a near-constant 0.2-0.3 in T (gate release); assert within 0.35 in T. Here every
// experimental point with 1.2 < Z < 3.8 must be reached by the simulation between 0 and 0.35 earlier, and
// the leads must be near-constant (spread <= 0.2). Volume error < 1e-8 (A2).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "tests/validation/dam_break.h"

namespace fsdyn::slosh {
namespace {

TEST(DamBreak, FrontMatchesMartinMoyce) {
  double verr = 0;
  const auto h = testing::run_dam_break(48, 3.2, 0.146, &verr);
  const auto leads = testing::martin_moyce_leads(h);
  ASSERT_GE(leads.size(), 5u);
  for (double l : leads) {
    EXPECT_GE(l, 0.0);
    EXPECT_LE(l, 0.35);
  }
  const auto [lo, hi] = std::minmax_element(leads.begin(), leads.end());
  std::printf("B4 48^2: Martin & Moyce lead in T from %.3f to %.3f over %zu points, volume error %.1e\n", *lo, *hi,
              leads.size(), verr);
  EXPECT_LE(*hi - *lo, 0.2);
  EXPECT_LT(verr, 1e-8);
  // Ritter's inviscid front speed bound dZ/dT <= sqrt(2) (spec 6.4).
  EXPECT_LE((testing::front_at_time(h, 2.5) - testing::front_at_time(h, 1.5)) / 1.0, std::sqrt(2.0));
}

}  // namespace
}  // namespace fsdyn::slosh
