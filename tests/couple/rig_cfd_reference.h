// Reference runs of the pendulum-model rig for the rig-with-CFD-tanks tests (docs/rig_cfd.md "Checks"):
// recorded series of rig::run_rig, and the frequencies of the pendulum-analogy rig's two symmetric modes
// (docs/reference/rigid-pendulum.md 1.6: mode 2, phi1 = -phi2, tangential; mode 3, theta1 = -theta2,
// radial), which leave the rig untilted and so compare with the liquid's sloshing while the rig is held.
#pragma once

#include <map>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "solvers/common/memory_context.h"
#include "solvers/couple/rig_cfd_equivalents.h"
#include "solvers/rig/simulate.h"
#include "tests/couple/rig_cfd_signals.h"

namespace fsdyn::couple::testing {

struct RigSeries {
  std::vector<double> t;
  std::map<std::string, std::vector<double>> series;
};

inline RigSeries run_rig_series(const rig::RigParams& rp) {
  MemoryContext ctx;
  const SolverOutcome out = rig::run_rig(rp, ctx);
  EXPECT_EQ(out.status, SolverStatus::kCompleted) << out.message;
  RigSeries r;
  r.t = ctx.times();
  for (const ChannelInfo& c : ctx.channels()) r.series[c.name] = ctx.series(c.name);
  return r;
}

struct SymmetricModes {
  double radial = 0, tangential = 0;  // rad/s
};

inline SymmetricModes pendulum_symmetric_modes(const RigCfdParams& p) {
  rig::RigParams rp = pendulum_rig(p);
  rp.lambda1 = rp.lambda2 = 0;
  rp.end_time = 3;
  rp.sample_rate = 400;
  SymmetricModes m;
  rp.d_theta1 = -0.01;  // mode 3: both masses out (docs/reference/rigid-pendulum.md 1.6)
  rp.d_theta2 = 0.01;
  RigSeries r = run_rig_series(rp);
  m.radial = crossing_frequency(r.t, r.series.at("theta1"));
  rp.d_theta1 = rp.d_theta2 = 0;
  rp.d_phi1 = 0.01;  // mode 2: scissors
  rp.d_phi2 = -0.01;
  r = run_rig_series(rp);
  m.tangential = crossing_frequency(r.t, r.series.at("phi1"));
  return m;
}

}  // namespace fsdyn::couple::testing
