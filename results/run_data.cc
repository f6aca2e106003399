#include "results/run_data.h"

#include <algorithm>
#include <cmath>

namespace fsdyn::results {

namespace {

// Dam-break front on the probe row (header comment): depth threshold half a cell height of the spec's grid.
std::optional<ChannelData> surge_front(const RunData& r, const std::string& field, FieldViolations& v) {
  const auto& s = r.run.spec().slosh();
  const auto probes = probes_by_x(r.run);
  if (r.run.kind() != "slosh" || !s.has_box()) {
    v.add(field, "surge_front needs a slosh run in a box container");
    return std::nullopt;
  }
  if (probes.size() < 2) {
    v.add(field, "surge_front needs at least 2 probes along the bottom (slosh.probes), the run has " +
                     std::to_string(probes.size()));
    return std::nullopt;
  }
  if (s.grid().ny() <= 0) {
    v.add(field, "surge_front needs slosh.grid.ny (the depth threshold is half a cell height)");
    return std::nullopt;
  }
  const int ny = s.grid().ny();
  const double threshold = 0.5 * s.box().height() / ny;
  std::vector<const ChannelData*> cols;
  for (const auto& [x, name] : probes) {
    const ChannelData* c = r.find(name);
    if (!c) {
      v.add(field, "probe channel " + name + " has no stored samples");
      return std::nullopt;
    }
    cols.push_back(c);
  }
  ChannelData out{"surge_front", "m", "dam-break front on the probe row (depth < half a cell)", cols[0]->t, {}};
  for (std::size_t k = 0; k < out.t.size(); ++k) {
    double front = NAN;
    bool wet = false;
    for (std::size_t p = 0; p < cols.size(); ++p) {
      const double d = k < cols[p]->v.size() ? cols[p]->v[k] : NAN;
      if (!wet) {
        wet = d >= threshold;
        continue;
      }
      if (d < threshold) {
        const double d0 = cols[p - 1]->v[k];
        const double w = (d0 - threshold) / (d0 - d);
        front = probes[p - 1].first + w * (probes[p].first - probes[p - 1].first);
        break;
      }
    }
    if (wet && std::isnan(front)) front = probes.back().first;  // wet to the last probe
    out.v.push_back(front);
  }
  return out;
}

}  // namespace

const ChannelData* RunData::find(const std::string& name) const {
  for (const auto& c : channels)
    if (c.name == name) return &c;
  return nullptr;
}

std::optional<ChannelData> RunData::find_or_derive(const std::string& name, const std::string& field,
                                                   FieldViolations& v) const {
  if (const ChannelData* c = find(name)) return *c;
  if (name == "surge_front") return surge_front(*this, field, v);
  std::string known;
  for (const auto& c : run.channels()) known += (known.empty() ? "" : ", ") + c.name();
  for (const auto& d : derived_channel_names(run)) known += (known.empty() ? "" : ", ") + d + " (derived)";
  v.add(field, "run " + run.id() + " has no channel \"" + name + "\" (channels: " + known + ")");
  return std::nullopt;
}

std::string RunData::label() const {
  return run.spec().title().empty() ? run.id() : run.id() + " (" + run.spec().title() + ")";
}

RunData make_run_data(const fsdyn::v1::Run& run, const fsdyn::v1::TimeHistory& history) {
  RunData r;
  r.run = run;
  for (const auto& s : history.series()) {
    ChannelData c;
    c.name = s.channel();
    c.unit = s.unit();
    for (const auto& meta : run.channels())
      if (meta.name() == s.channel()) {
        if (c.unit.empty()) c.unit = meta.unit();
        c.description = meta.description();
      }
    c.t.assign(s.t().begin(), s.t().end());
    c.v.assign(s.values().begin(), s.values().end());
    r.channels.push_back(std::move(c));
  }
  return r;
}

std::vector<std::string> derived_channel_names(const fsdyn::v1::Run& run) {
  if (run.kind() == "slosh" && run.spec().slosh().has_box() && run.spec().slosh().probes_size() >= 2) return {"surge_front"};
  return {};
}

std::vector<std::pair<double, std::string>> probes_by_x(const fsdyn::v1::Run& run) {
  std::vector<std::pair<double, std::string>> p;
  for (const auto& probe : run.spec().slosh().probes()) p.emplace_back(probe.x(), "probe." + probe.name());
  std::stable_sort(p.begin(), p.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  return p;
}

}  // namespace fsdyn::results
