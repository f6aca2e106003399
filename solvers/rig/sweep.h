// Parameter sweeps of the rig's linear stability (docs/reference/rigid-pendulum.md 5.4, issue 3 item 5): a map
// over one or two parameters of a base RigParams, each point analysed by analyze_stability() (and
// optionally integrated with run_rig()), in parallel on std::thread workers. Results are recorded as one row
// per point in row-major order (t = point index; the second parameter varies fastest).
//
// Threading: the workers never touch the SolverContext; the calling thread polls stop_requested() and
// reports progress while they run, and records all rows when they are done (SolverContext contract).
#pragma once

#include <string>
#include <vector>

#include "solvers/common/solver_context.h"
#include "solvers/rig/rig_params.h"

namespace fsdyn::rig {

struct SweepAxis {
  std::string parameter;  // a name of sweep_parameter_names()
  double from = 0, to = 0;
  int count = 0;  // >= 1; values from + (to - from) k / (count - 1) (count 1: from)
  double value(int k) const { return count <= 1 ? from : from + (to - from) * k / (count - 1); }
};

struct SweepParams {
  RigParams base;
  std::vector<SweepAxis> axes;  // 1 or 2
  bool nonlinear = false;       // also integrate each point (base end_time, sample_rate ignored)
  // When set, the upper CG height is re-derived at every point by balancing the composite CM at the joint in
  // g_balance (spec 3.6), as the seed does when it changes the rig.
  bool rebalance_cg_height = false;
  double g_balance = 0;
  int threads = 0;  // 0 = std::thread::hardware_concurrency()
};

// Parameters a sweep can vary, named by their RigSpec field paths.
const std::vector<std::string>& sweep_parameter_names();

// Sets the parameter `name` of p to v; false when the name is unknown.
bool set_sweep_parameter(const std::string& name, double v, RigParams* p);

// Paths relative to the SweepSpec message ("axes[0].parameter", "axes[1].count", ...); the base spec is
// validated by the caller (its paths depend on its message).
void validate(const SweepParams& s, FieldViolations& out);

// Verdict code per point: 0 asymptotically stable, 1 marginally stable, 2 unstable, -1 invalid point (the
// swept values break a rule of validate(RigParams)).
struct SweepPoint {
  double values[2] = {0, 0};
  double max_real_part = 0;
  int verdict = -1;
  int hessian_index = 0;
  double max_abs_lambda = 0;      // nonlinear only
  double collar_contact_time = -1;  // nonlinear only; -1 = none
};

// Runs all points; records the map and summary entries into ctx. REQUIRES: validate found nothing.
SolverOutcome run_sweep(const SweepParams& s, SolverContext& ctx);

// The pieces of run_sweep, for a sweep whose points are evaluated elsewhere (one batch job per point,
// docs/operations.md "Cluster"): the number of points, one point by its row-major index, and the recording
// of all points (in index order) into ctx, exactly as run_sweep records them.
int64_t sweep_point_count(const SweepParams& s);
SweepPoint evaluate_sweep_point(const SweepParams& s, int64_t index);
SolverOutcome record_sweep(const SweepParams& s, const std::vector<SweepPoint>& points, double wall_seconds,
                           bool stopped, SolverContext& ctx);

// The same points without a context (for programs and tests); honours no stop flag.
std::vector<SweepPoint> sweep_points(const SweepParams& s);

// CSV of the map: header "param1[,param2],max_real_part,verdict,hessian_index[,max_abs_lambda,
// collar_contact_time]", one line per point, %.10g.
std::string sweep_csv(const SweepParams& s, const std::vector<SweepPoint>& points);

}  // namespace fsdyn::rig
