#include "results/view.h"

#include "results/beam_shapes.h"
#include "results/line_plot.h"
#include "results/surface_profiles.h"
#include "results/sweep_map.h"

namespace fsdyn::results {

std::string resolve_view(const std::vector<RunData>& runs, const ViewRequest& r, FieldViolations& v) {
  if (runs.empty()) {
    v.add("runs", "name at least one run");
    return "";
  }
  std::string view = r.view;
  const std::string& kind = runs.front().run.kind();
  if (view == "auto") {
    if (!r.channels.empty()) view = "line";
    else if (kind == "sweep") view = "map";
    else if (kind == "swim") view = "shapes";
    else if (kind == "slosh") view = "surface";
    else {
      v.add("channels", "name the channels to plot (a " + kind + " run has no default picture)");
      return "";
    }
  }
  if (view != "line" && view != "map" && view != "shapes" && view != "surface") {
    v.add("view", "must be auto, line, map, shapes or surface, got \"" + r.view + "\"");
    return "";
  }
  if (view != "line" && runs.size() > 1) {
    v.add("runs", "the " + view + " view draws one run, got " + std::to_string(runs.size()));
    return "";
  }
  return view;
}

std::optional<Figure> make_view(const std::vector<RunData>& runs, const ViewRequest& r, FieldViolations& v) {
  const std::string view = resolve_view(runs, r, v);
  if (view.empty()) return std::nullopt;
  auto common = [&](auto& o) {
    if (r.width > 0) o.width = r.width;
    if (r.height > 0) o.height = r.height;
    if (r.width < 0 || r.height < 0) o.width = r.width, o.height = r.height;  // refused by check_size
    o.title = r.title;
  };
  if (view == "line") {
    LinePlotOptions o;
    common(o);
    o.channels = r.channels;
    o.x_channel = r.x_channel;
    o.x_scale = r.x_scale;
    o.y_scale = r.y_scale;
    o.reference = r.reference;
    o.reference_label = r.reference_label;
    o.x_label = r.x_label;
    o.y_label = r.y_label;
    return line_plot(runs, o, v);
  }
  if (view == "map") {
    SweepMapOptions o;
    common(o);
    return sweep_map(runs.front(), o, v);
  }
  if (view == "shapes") {
    BeamShapesOptions o;
    common(o);
    o.times = r.times;
    return beam_shapes(runs.front(), o, v);
  }
  SurfaceProfilesOptions o;
  common(o);
  o.times = r.times;
  return surface_profiles(runs.front(), o, v);
}

}  // namespace fsdyn::results
