// The rig and sweep job kinds (jobs/kinds.h: rig_job_kind(), sweep_job_kind()) and the rig's fast path: a
// linear stability report answered at once, without a queued run (Analysis.AnalyzeRigStability, POST
// /v1/rig:stability, `fsdyn rig stability FILE`). docs/reference/rigid-pendulum.md 5.3-5.6, docs/rig.md.
#pragma once

#include "fsdyn/v1/rig.pb.h"
#include "solvers/common/field_violations.h"

namespace fsdyn::jobs {

// Validates `rig` (paths prefixed "rig.") and, when it is valid, fills *report (SI). Returns the violations;
// *report is untouched unless the returned list is empty. Thread-safe; takes about a millisecond.
FieldViolations analyze_rig_stability(const fsdyn::v1::RigSpec& rig, fsdyn::v1::RigStabilityReport* report);

}  // namespace fsdyn::jobs
