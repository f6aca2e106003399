// Writing a time history (ReadTimeHistory's answer) as CSV or JSON for `fsdyn history`.
//
// CSV: when every series shares one time base (the usual case: the channels of one run are recorded row by
// row), one wide table `t,<ch1>,<ch2>,...`; otherwise, a long table `channel,t,value`. Numbers are printed
// with 17 significant digits, so a float64 survives the round trip. JSON: the protobuf JSON of TimeHistory.
//
// Invariants: none.
// Thread safety: pure functions.
#pragma once

#include <string>

#include "fsdyn/v1/runs.pb.h"

namespace fsdyn::client {

std::string history_csv(const fsdyn::v1::TimeHistory& history);
std::string history_json(const fsdyn::v1::TimeHistory& history);

// True when all series have identical time arrays (and there is at least one).
bool shares_time_base(const fsdyn::v1::TimeHistory& history);

}  // namespace fsdyn::client
