// Checks every spec gets before its kind's own validation: no NaN or infinite number anywhere in the message
// (the protobuf JSON mapping accepts "NaN" and "Infinity" for doubles), found by reflection so that every job
// kind is covered, with each offending field named by its path ("rig.spin.rate", "flex.members[2].area").
#pragma once

#include <google/protobuf/message.h>

#include "solvers/common/field_violations.h"

namespace fsdyn::server {

void check_all_numbers_finite(const google::protobuf::Message& message, FieldViolations& out);

}  // namespace fsdyn::server
