// The bounds of every free-text field a client sends (docs/api.md "Limits of text fields"): a title, a label,
// a request id, a filter or a page token is stored or parsed, and a stored one comes back in every GetRun and
// ListRuns, so an unbounded one (a 10 MB title) multiplies into every answer and the server's memory.
// Each check adds a violation naming the field and the bound, in the same answer as every other problem.
#pragma once

#include <cstddef>
#include <string>

#include "solvers/common/field_violations.h"

namespace fsdyn::server {

inline constexpr size_t kMaxSpecStringBytes = 1024;  // every string of a spec, its title included
inline constexpr size_t kMaxLabels = 64;             // labels of one run
inline constexpr size_t kMaxLabelKeyBytes = 63;      // [a-z0-9_.-]
inline constexpr size_t kMaxLabelValueBytes = 255;
inline constexpr size_t kMaxRequestIdBytes = 128;
inline constexpr size_t kMaxIdBytes = 128;           // a run id or "runs/ID"
inline constexpr size_t kMaxFilterBytes = 4096;
inline constexpr size_t kMaxOrderByBytes = 256;
inline constexpr size_t kMaxPageTokenBytes = 512;
inline constexpr size_t kMaxChannelNameBytes = 256;
inline constexpr size_t kMaxChannelsRequested = 4096;
inline constexpr size_t kMaxExampleNameBytes = 256;
inline constexpr size_t kMaxArtifactNameBytes = 255;

// Adds "<field>: must be at most <max> bytes, got <n>" when value is longer; true when it passed.
inline bool check_length(const std::string& field, const std::string& value, size_t max, FieldViolations& out) {
  if (value.size() <= max) return true;
  out.add(field, "must be at most " + std::to_string(max) + " bytes, got " + std::to_string(value.size()));
  return false;
}

// Control characters (bytes below 0x20, and 0x7f) have no place in a name or id: a NUL ends the name the
// operating system sees (an artifact "a.pvd\0.txt" was served as "a.pvd").
inline bool has_control_characters(const std::string& value) {
  for (unsigned char c : value)
    if (c < 0x20 || c == 0x7f) return true;
  return false;
}

}  // namespace fsdyn::server
