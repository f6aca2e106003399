// A sweep run split into its points, for batch execution (docs/operations.md "Cluster"): each task of a job
// array evaluates some points and stores each as an opaque row; the task that stores the last one gathers
// every row into the run's channels and summary exactly as a sweep run on the local executor records them
// (solvers/rig/sweep.h record_sweep). Only in builds with the rig solver (FSDYN_HAVE_RIG).
//
// Rows are the point's numbers as native float64s: written and read by the same fsdyn build on the nodes of
// one cluster.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "fsdyn/v1/runs.pb.h"
#include "solvers/common/solver_context.h"

namespace fsdyn::jobs {

// Points of a valid sweep spec (RunSpec.sweep).
int64_t sweep_point_count(const fsdyn::v1::RunSpec& spec);

// Evaluates point `index` (row-major, 0 <= index < sweep_point_count) of a valid sweep spec.
std::string evaluate_sweep_point(const fsdyn::v1::RunSpec& spec, int64_t index);

// Records every point (rows by point index; all of 0..count-1 must be there) into ctx as the sweep kind's
// run does, with wall_seconds as its wall time. A missing or malformed row fails the run (INTERNAL).
SolverOutcome gather_sweep(const fsdyn::v1::RunSpec& spec, const std::vector<std::pair<int64_t, std::string>>& rows,
                           double wall_seconds, SolverContext& ctx);

}  // namespace fsdyn::jobs
