// The `rig` job with a CFD liquid (RigSpec.cfd_liquid, docs/rig_cfd.md): RigSpec -> couple::RigCfdParams
// (SI), validation with field paths relative to the RigSpec, the resource estimate and the run. The seed
// fields convert as for the pendulum rig (jobs/rig/spec_convert.h, spherical_tank's analogy), after which
// the analogy's non-slosh masses are removed again, so the upper assembly is the dry structure and the CFD
// liquid replaces pendulums and non-slosh masses together (couple::dry_rig_from_seed).
// Used by jobs/rig_job.cc when spec.has_cfd_liquid(). Builds without solvers/couple refuse the field.
#pragma once

#include "fsdyn/v1/rig.pb.h"
#include "jobs/job_kind.h"
#include "solvers/common/field_violations.h"
#include "solvers/common/solver_context.h"

namespace fsdyn::jobs::rig_spec {

void validate_cfd(const fsdyn::v1::RigSpec& spec, FieldViolations& v);
ResourceEstimate estimate_cfd(const fsdyn::v1::RigSpec& spec);
// REQUIRES: validate_cfd found nothing.
SolverOutcome run_cfd(const fsdyn::v1::RigSpec& spec, SolverContext& ctx);

}  // namespace fsdyn::jobs::rig_spec
