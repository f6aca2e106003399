// Proto -> solver conversion for the box container of SloshSpec (proto/fsdyn/v1/slosh.proto): builds the
// flow solver's SloshParams (solvers/slosh/slosh_params.h) with the spec's defaults filled in. Validation
// of the result is SloshParams::validate (paths relative to SloshSpec). Thread safety: pure functions.
#pragma once

#include "fsdyn/v1/slosh.pb.h"
#include "solvers/slosh/slosh_params.h"

namespace fsdyn::slosh {

// REQUIRES: spec.has_box(). Never throws; invalid numbers pass through for validate() to name.
fsdyn::slosh::SloshParams to_params(const fsdyn::v1::SloshSpec& spec);

fsdyn::slosh::ScalarProfile to_profile(const fsdyn::v1::Profile& p);

}  // namespace fsdyn::slosh
