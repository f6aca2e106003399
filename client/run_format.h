// How the CLI prints runs: a table for `list`, a detail block for `get`, protobuf JSON for `-o json`
// (lowerCamelCase, as the HTTP gateway answers), and the one-line progress bar of `watch`.
//
// Invariants: none.
// Thread safety: pure functions.
#pragma once

#include <google/protobuf/message.h>

#include <map>
#include <string>
#include <vector>

#include "fsdyn/v1/runs.pb.h"

namespace fsdyn::client {

// Pretty protobuf JSON of any message, ending in a newline.
std::string to_json(const google::protobuf::Message& message);

// "1h02m", "3m05s", "4.2s", "--" for a negative value.
std::string format_duration(double seconds);

// The short state name: "SUCCEEDED".
std::string state_name(fsdyn::v1::Run::State state);

// True for SUCCEEDED, FAILED, CANCELLED.
bool is_terminal(fsdyn::v1::Run::State state);

// ID, KIND, STATE, PROGRESS, PRIORITY, CREATED (UTC), TITLE columns; a header line even when empty.
std::string format_run_table(const std::vector<fsdyn::v1::Run>& runs);

// Every field a user reads: state, progress, times, labels, channels, summary, error.
std::string format_run_detail(const fsdyn::v1::Run& run);

// "[#########-----------]  45.0%  t=4.50 s  eta 12s  theta=0.0312 rad"; `width` is the bar's length.
std::string format_progress(const fsdyn::v1::Progress& progress, const std::map<std::string, std::string>& latest,
                            int width = 30);

// "2026-12-13T14:00:04Z" of a timestamp; "-" when unset.
std::string format_time(const google::protobuf::Timestamp& t);

}  // namespace fsdyn::client
