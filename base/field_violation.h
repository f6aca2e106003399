// FieldViolation names one problem of an input by its dotted field path ("slosh.tank.fill_fraction") and
// the rule it breaks ("must be in (0, 1), got 1.5"): google.rpc.BadRequest.FieldViolation without protobuf.
// Collected by solvers/common/field_violations.h, carried by base/status.h.
#pragma once

#include <string>

namespace fsdyn {

struct FieldViolation {
  std::string field;        // "tank.fill_fraction"
  std::string description;  // the rule, e.g. "must be in (0, 1), got 1.5"
};

}  // namespace fsdyn
