// A case file is the protobuf JSON form of fsdyn.v1.RunSpec (docs/contributing.md "Case files"). Loading one
// is strict: malformed JSON, unknown fields and values of the wrong JSON type are refused, all of them at
// once, each named by its field path (the proto field names, "rig.tanks[1].radius"), before anything is sent
// to the server. Range rules (positive sizes, fractions, NaN) are the server's: it validates every spec.
//
// Invariants: on success violations is empty and message holds the parsed message.
// Thread safety: pure functions.
#pragma once

#include <google/protobuf/message.h>

#include <string>
#include <string_view>
#include <vector>

#include "client/call_error.h"
#include "fsdyn/v1/runs.pb.h"

namespace fsdyn::client {

// Every structural problem of `json` as the JSON form of `message`'s type; parses into `message` when there
// is none. `origin` (a file name) names problems that have no field path, such as malformed JSON.
std::vector<FieldViolation> parse_strict_json(std::string_view json, std::string_view origin,
                                              google::protobuf::Message& message);

struct CaseFile {
  fsdyn::v1::RunSpec spec;
  std::vector<FieldViolation> violations;  // empty when the file is valid
  bool ok() const { return violations.empty(); }
};

// Reads and parses a case file; an unreadable file is a violation named by its path.
CaseFile load_case_file(const std::string& path);

}  // namespace fsdyn::client
