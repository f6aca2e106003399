// Turning CLI selections into API requests: `k=v` labels, and the AIP-160 filter of ListRuns built from
// --state, --kind and --label (runs.proto ListRunsRequest.filter).
//
// Invariants: a returned filter is a conjunction of comparisons with quoted string values.
// Thread safety: pure functions.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "client/call_error.h"

namespace fsdyn::client {

// Parses "key=value" items (value may contain '='; key must be non-empty, [A-Za-z0-9_.-/]). Problems are
// appended to `violations` with field "--label".
std::map<std::string, std::string> parse_labels(const std::vector<std::string>& items,
                                                std::vector<FieldViolation>& violations);

// A run state name, case-insensitive ("succeeded" -> "SUCCEEDED"), or nullopt when it is none of
// fsdyn.v1.Run.State.
std::optional<std::string> normalize_state(const std::string& state);

// `state = SUCCEEDED AND kind = "rig" AND labels.k = "v"`; empty when nothing is selected.
std::string build_filter(const std::optional<std::string>& state, const std::optional<std::string>& kind,
                         const std::map<std::string, std::string>& labels);

// An AIP-160 string literal: the value in double quotes with '"' and '\' escaped.
std::string quote(const std::string& value);

}  // namespace fsdyn::client
