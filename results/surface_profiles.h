// Free-surface profiles of a `slosh` run at chosen times (issue 9, Build 2): the free-surface height that
// each probe records (channel probe.<name>, m: the liquid depth of the column through the probe,
// solvers/slosh/diagnostics.cc) plotted against the probe's x position from the run's spec, one curve per
// time. A profile is as fine as the probe row; a run with probes every cell gives the full surface.
//
// Thread safety: pure function.
#pragma once

#include <optional>
#include <vector>

#include "results/figure.h"
#include "results/run_data.h"

namespace fsdyn::results {

struct SurfaceProfilesOptions {
  std::vector<double> times;  // empty: 5 evenly spaced over the run
  std::string title;
  int width = 800, height = 500;
};

// Violations: not a slosh run ("kind"), fewer than 2 probes ("spec"), times outside the run ("times[i]").
std::optional<Figure> surface_profiles(const RunData& run, const SurfaceProfilesOptions& o, FieldViolations& v);

}  // namespace fsdyn::results
