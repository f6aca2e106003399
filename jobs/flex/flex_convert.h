// Conversion of the case-file message fsdyn.v1.FlexSpec (proto/fsdyn/v1/flex.proto) into the solver's
// fsdyn::flex::FlexParams, applying the documented defaults (0 -> default). Problems the solver cannot see
// after conversion (unknown enum values) are reported into `out` with spec-relative paths.
// Invariants: none. Thread safety: pure function.
#pragma once

#include "fsdyn/v1/flex.pb.h"
#include "solvers/common/field_violations.h"
#include "solvers/flex/flex.h"

namespace fsdyn::jobs::flex {

fsdyn::flex::FlexParams to_params(const fsdyn::v1::FlexSpec& spec, FieldViolations& out);

}  // namespace fsdyn::jobs::flex
