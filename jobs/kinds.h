// The job kinds the service knows. Each is defined in jobs/<solver>_job.cc, next to nothing else, and is
// listed by jobs/registry.cc when that solver is built (FSDYN_SOLVERS).
#pragma once

#include <string>
#include <vector>

#include "jobs/job_kind.h"

namespace fsdyn::jobs {

JobKind rig_job_kind();    // jobs/rig_job.cc   (RunSpec.rig)
JobKind sweep_job_kind();  // jobs/rig_job.cc   (RunSpec.sweep)
JobKind flex_job_kind();   // jobs/flex_job.cc  (RunSpec.flex)
JobKind slosh_job_kind();  // jobs/slosh_job.cc (RunSpec.slosh)
JobKind swim_job_kind();   // jobs/swim_job.cc  (RunSpec.swim)

// Every kind compiled into this build.
const std::vector<JobKind>& all_job_kinds();

// The kind for a spec's oneof case, or nullptr when this build does not have it.
const JobKind* find_job_kind(fsdyn::v1::RunSpec::KindCase kind_case);

// The name of a spec's kind, the RunSpec oneof field's name ("rig"; JobKind::name), also for a kind this
// build lacks; "" when no kind is set.
std::string kind_name(const fsdyn::v1::RunSpec& spec);

}  // namespace fsdyn::jobs
