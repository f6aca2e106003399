// A JobKind is what the service knows about one kind of run (rig, sweep, flex, slosh, swim): how to turn its
// spec into the solver's input, what that input will cost, and how to run it into a SolverContext. It is the
// seam between the API (proto) and a solver library (docs/design.md, "Layers": server -> jobs -> solvers).
// Each kind lives in jobs/<kind>_job.cc and is listed in jobs/registry.cc.
//
// One call does the work: prepare(spec) converts the spec once, validates the result, estimates its cost and
// returns a PreparedRun that holds the converted input; or it returns the Status that says why not
// (INVALID_ARGUMENT with every field violation, or RESOURCE_EXHAUSTED naming the bound the run is over).
// The server validates, checks its limits and (on the worker) runs from that one result
// (docs/design.md, "One run, start to end").
//
// Thread safety: prepare is called concurrently from several threads and shares no mutable state; a
// PreparedRun belongs to the thread that runs it.
#pragma once

#include <cstdint>
#include <functional>
#include <string>

#include "base/status_or.h"
#include "fsdyn/v1/runs.pb.h"
#include "solvers/common/field_violations.h"
#include "solvers/common/solver_context.h"

namespace fsdyn::jobs {

// What a run will cost, estimated before it is queued, so that the server can refuse runs over its limits
// (RESOURCE_EXHAUSTED naming the limit). Every figure is a finite upper bound (prepare refuses a spec whose
// estimate is not; jobs/run_bounds.h). Zero means "not applicable".
struct ResourceEstimate {
  double memory_bytes = 0;  // peak memory of the solver
  double samples = 0;       // rows x channels it will record
  double steps = 0;         // time steps (or analysis points)
  double cells = 0;         // grid cells / degrees of freedom
  double stored_bytes = 0;  // bytes its samples take in the store (a time and a value, float64 each)
};

// A spec converted, validated and costed: the solver's input is inside `run`, so the run uses exactly what
// was validated and estimated.
struct PreparedRun {
  ResourceEstimate estimate;
  // OK, or the bound of the kind's own that the run is over (RESOURCE_EXHAUSTED naming it, e.g. a sloshing
  // run that needs more than its max_steps): prepare() refuses it; a tool may still run it (run()).
  Status over_bound;
  // Runs the prepared input; returns how the solver ended. Exceptions are the caller's to catch (the worker
  // turns them FAILED with reason "INTERNAL").
  std::function<SolverOutcome(SolverContext& ctx)> run;
};

struct JobKind {
  std::string name;                        // "rig"; equals the RunSpec oneof field name
  fsdyn::v1::RunSpec::KindCase spec_case;  // RunSpec::kRig

  // The kind's conversion of `spec` (whose oneof case is spec_case): the solver input, validated, with its
  // estimate and the bound it is over if any, or INVALID_ARGUMENT with every violation. Violation paths
  // start with the oneof field name ("rig.pendulum_length"). Must never throw or crash on any input.
  std::function<StatusOr<PreparedRun>(const fsdyn::v1::RunSpec& spec)> convert;

  // The one call the service makes: convert(spec), refused RESOURCE_EXHAUSTED (413, naming the bound) when
  // the run is over a bound of its kind's or its estimate is not finite (jobs/prepare.h check_bounded).
  StatusOr<PreparedRun> prepare(const fsdyn::v1::RunSpec& spec) const;

  // Conveniences over convert() for tests and tools that want one part of its answer.
  // Appends the violations of `spec` to `out` (nothing when it is valid, whatever its size).
  void validate(const fsdyn::v1::RunSpec& spec, FieldViolations& out) const;
  // The estimate of a valid spec (every figure infinite when it is not valid).
  ResourceEstimate estimate(const fsdyn::v1::RunSpec& spec) const;
  // Converts and runs, whatever its size (the bounds are the service's); an invalid spec ends kFailed with
  // reason "INVALID_SPEC".
  SolverOutcome run(const fsdyn::v1::RunSpec& spec, SolverContext& ctx) const;
};

}  // namespace fsdyn::jobs
