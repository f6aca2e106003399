// A JobKind is what the service knows about one kind of run (rig, sweep, flex, slosh, swim): how to validate
// its spec, how big it is, and how to run it into a SolverContext. It is the seam between the API (proto) and
// a solver library (docs/design.md, "Layers": server -> jobs -> solvers). Each kind lives in jobs/<kind>_job.cc
// and is listed in jobs/registry.cc.
//
// Thread safety: the functions are called concurrently from several worker threads and must not share
// mutable state.
#pragma once

#include <cstdint>
#include <functional>
#include <string>

#include "fsdyn/v1/runs.pb.h"
#include "solvers/common/field_violations.h"
#include "solvers/common/solver_context.h"

namespace fsdyn::jobs {

// What a run will cost, estimated before it is queued, so that the server can refuse runs over its limits
// (RESOURCE_EXHAUSTED naming the limit). Zero means "not applicable".
struct ResourceEstimate {
  double memory_bytes = 0;    // peak memory of the solver
  double samples = 0;         // rows x channels it will record
  double steps = 0;           // time steps (or analysis points)
  double cells = 0;           // grid cells / degrees of freedom
};

struct JobKind {
  std::string name;                          // "rig"; equals the RunSpec oneof field name
  fsdyn::v1::RunSpec::KindCase spec_case;    // RunSpec::kRig

  // Appends every violation of `spec` to `out`. Paths start with the oneof field name: "rig.p", so a
  // JobKind validates with `out.scoped("rig")`. Must never throw or crash on any input.
  std::function<void(const fsdyn::v1::RunSpec& spec, FieldViolations& out)> validate;

  // Called only on a valid spec.
  std::function<ResourceEstimate(const fsdyn::v1::RunSpec& spec)> estimate;

  // Called only on a valid spec, on a worker thread. Returns how the solver ended. Exceptions are caught by
  // the caller and turn the run FAILED with reason "INTERNAL".
  std::function<SolverOutcome(const fsdyn::v1::RunSpec& spec, SolverContext& ctx)> run;
};

}  // namespace fsdyn::jobs
