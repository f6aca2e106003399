#include "results/surface_profiles.h"

#include <algorithm>

#include "results/line_plot.h"

namespace fsdyn::results {

std::optional<Figure> surface_profiles(const RunData& r, const SurfaceProfilesOptions& o, FieldViolations& v) {
  const std::size_t before = v.list().size();
  check_size(o.width, o.height, v);
  if (r.run.kind() != "slosh") v.add("kind", "free-surface profiles need a slosh run, run " + r.run.id() + " is " + r.run.kind());
  const auto probes = probes_by_x(r.run);
  if (r.run.kind() == "slosh" && probes.size() < 2)
    v.add("spec", "free-surface profiles need at least 2 probes (slosh.probes), the run has " + std::to_string(probes.size()));
  std::vector<const ChannelData*> cols;
  for (const auto& p : probes) {
    cols.push_back(r.find(p.second));
    if (!cols.back()) v.add("history", "probe channel " + p.second + " has no stored samples");
  }
  if (v.list().size() != before) return std::nullopt;
  const std::vector<double>& t = cols.front()->t;
  if (t.empty()) {
    v.add("history", "the run has no samples");
    return std::nullopt;
  }
  std::vector<double> times = o.times;
  if (times.empty())
    for (int k = 0; k < 5; ++k) times.push_back(t.front() + k * (t.back() - t.front()) / 4);
  for (std::size_t k = 0; k < times.size(); ++k)
    if (!(times[k] >= t.front() - 1e-12 && times[k] <= t.back() + 1e-12))
      v.add("times[" + std::to_string(k) + "]", "must lie in the run's time span [" + FieldViolations::format(t.front()) +
                                                    ", " + FieldViolations::format(t.back()) + "] s");
  if (v.list().size() != before) return std::nullopt;
  Figure f;
  f.width = o.width;
  f.height = o.height;
  f.x_label = "x (m)";
  f.y_label = "free-surface height (m)";
  f.title = o.title.empty() ? "free-surface profiles, run " + r.label() : o.title;
  f.y_min = 0;
  for (std::size_t k = 0; k < times.size(); ++k) {
    auto it = std::lower_bound(t.begin(), t.end(), times[k]);
    std::size_t i = static_cast<std::size_t>(it - t.begin());
    if (i == t.size() || (i > 0 && times[k] - t[i - 1] <= t[i] - times[k])) i = i == 0 ? 0 : i - 1;
    Layer l;
    l.colour = palette(static_cast<int>(k));
    l.mark = Mark::kLineAndMarkers;
    l.marker_radius = 2.5;
    char buf[48];
    std::snprintf(buf, sizeof buf, "t = %.4g s", t[i]);
    l.label = buf;
    for (std::size_t p = 0; p < probes.size(); ++p) {
      l.x.push_back(probes[p].first);
      l.y.push_back(cols[p]->v.at(i));
    }
    f.layers.push_back(std::move(l));
  }
  return f;
}

}  // namespace fsdyn::results
