// Checks every spec gets before its kind's own validation: no NaN or infinite number anywhere in the message
// and no string longer than the server takes
// (the protobuf JSON mapping accepts "NaN" and "Infinity" for doubles), found by reflection so that every job
// kind is covered, with each offending field named by its path ("rig.spin.rate", "flex.members[2].area").
#pragma once

#include <google/protobuf/message.h>

#include "solvers/common/field_violations.h"

namespace fsdyn::server {

void check_all_numbers_finite(const google::protobuf::Message& message, FieldViolations& out);

// The same walk, also bounding every string field (the title, names) to max_string_bytes: a spec's text is
// stored with the run and sent back in every GetRun and ListRuns (server/request_limits.h).
void check_spec_fields(const google::protobuf::Message& message, size_t max_string_bytes, FieldViolations& out);

}  // namespace fsdyn::server
