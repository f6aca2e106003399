// Conversion of the case-file schema fsdyn.v1.SwimSpec (proto/fsdyn/v1/swim.proto) into the solver's
// SwimParams: start from the Table 1 case named by table1_case (or case i) defaults), then apply every field
// that is present. Problems that only the proto can have (an unknown case name, an unknown variant) are
// added to `out` with paths relative to SwimSpec; the physics rules are left to fsdyn::swim::validate.
// Invariants: none. Thread safety: pure function.
#pragma once

#include "fsdyn/v1/swim.pb.h"
#include "solvers/common/field_violations.h"
#include "solvers/swim/swim_params.h"

namespace fsdyn::jobs::swim {

fsdyn::swim::SwimParams to_params(const fsdyn::v1::SwimSpec& spec, FieldViolations& out);

}  // namespace fsdyn::jobs::swim
