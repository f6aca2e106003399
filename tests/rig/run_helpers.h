// Small helpers for the rig tests: run a RigParams into a MemoryContext and read samples back.
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "solvers/common/memory_context.h"
#include "solvers/rig/simulate.h"

namespace fsdyn::rig::test {

struct RunResult {
  MemoryContext ctx;
  SolverOutcome outcome;
  // Value of a channel at the sample nearest to t (samples are on a fixed grid).
  double at(const std::string& channel, double t) const {
    const auto& ts = ctx.times();
    std::size_t best = 0;
    for (std::size_t i = 0; i < ts.size(); ++i)
      if (std::abs(ts[i] - t) < std::abs(ts[best] - t)) best = i;
    return ctx.value(channel, best);
  }
};

inline std::unique_ptr<RunResult> run(const RigParams& p) {
  auto r = std::make_unique<RunResult>();
  r->outcome = run_rig(p, r->ctx);
  return r;
}

// Composite Simpson integral of equally spaced samples (odd count; a trailing interval uses the trapezoid).
inline double simpson(const std::vector<double>& y, double dt) {
  if (y.size() < 2) return 0;
  const std::size_t n = (y.size() - 1) / 2 * 2;
  double s = 0;
  for (std::size_t i = 0; i + 2 <= n; i += 2) s += (y[i] + 4 * y[i + 1] + y[i + 2]) * dt / 3;
  if (n + 1 < y.size()) s += 0.5 * (y[n] + y[n + 1]) * dt;
  return s;
}

}  // namespace fsdyn::rig::test
