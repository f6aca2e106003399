// The twelve simulation cases i) to xii) of the paper's Table 1 as reconstructed in
// docs/reference/swimming-beam.md section 8.2, with the readings of section 10 (10.8 stiffness at the
// joints, 10.9 switch-off after t = 50, 10.10 head mask s_j < l/2, 10.16 run lengths).
// Invariants: every returned SwimParams validates. Thread safety: pure functions.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "solvers/swim/swim_params.h"

namespace fsdyn::swim {

// "i", "ii", ..., "xii".
const std::vector<std::string>& table1_case_names();
// The case by name, or nullopt for an unknown name.
std::optional<SwimParams> table1_case(const std::string& name);

}  // namespace fsdyn::swim
