// The channels a box-container run of SloshSolver records (SloshSolver::run, solvers/slosh/run.cc), in the
// order of its rows: the one list, which the run declares and the job's estimate counts (jobs/slosh_job.cc).
#pragma once

#include <vector>

#include "solvers/common/solver_context.h"
#include "solvers/slosh/slosh_params.h"

namespace fsdyn::slosh {

std::vector<ChannelInfo> slosh_channels(const SloshParams& p);

}  // namespace fsdyn::slosh
