// RunData is one run as the results library sees it: the run message (id, kind, spec, channel metadata,
// summary; runs.proto Run) and the full time histories of its channels (runs.proto TimeHistory), with units.
// Channel units come from the store (Series.unit, the unit each solver declared in its ChannelInfo), falling
// back to Run.channels; no per-kind table is needed.
//
// Derived channels are computed from stored ones when asked for by name (find_or_derive):
//   surge_front (slosh, m): the x position where the free-surface depth first falls below half a cell
//     height, scanning the run's probes in increasing x from the first wet probe, linear between probes.
//     It is the dam-break front of Martin and Moyce (1952) measured on the probe row (docs/results.md).
//
// Invariants: every channel's t and v have the same length, t non-decreasing.
// Thread safety: plain values; const methods may be called concurrently.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "fsdyn/v1/runs.pb.h"
#include "solvers/common/field_violations.h"

namespace fsdyn::results {

struct ChannelData {
  std::string name, unit, description;
  std::vector<double> t, v;
};

struct RunData {
  fsdyn::v1::Run run;
  std::vector<ChannelData> channels;

  const ChannelData* find(const std::string& name) const;
  // A stored channel, or a derived one (above); violations name `field` ("--channels") and list what exists.
  std::optional<ChannelData> find_or_derive(const std::string& name, const std::string& field, FieldViolations& v) const;
  // "ID" or "ID (title)" for legends.
  std::string label() const;
};

RunData make_run_data(const fsdyn::v1::Run& run, const fsdyn::v1::TimeHistory& history);

// Channels derivable for this run's kind (names only).
std::vector<std::string> derived_channel_names(const fsdyn::v1::Run& run);

// The slosh probes of a run sorted by x: (x, channel name "probe.<name>").
std::vector<std::pair<double, std::string>> probes_by_x(const fsdyn::v1::Run& run);

}  // namespace fsdyn::results
