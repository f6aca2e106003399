#include "results/sweep_map.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "results/contour.h"
#include "results/line_plot.h"

namespace fsdyn::results {

std::string sweep_parameter_unit(const std::string& p) {
  static const std::map<std::string, std::string> units = {
      {"upper.mass", "kg"},          {"upper.inertia.xx", "kg m^2"}, {"upper.inertia.yy", "kg m^2"},
      {"upper.inertia.zz", "kg m^2"}, {"upper.cg_height", "m"},       {"tanks.hinge_radius", "m"},
      {"tanks.hinge_height", "m"},   {"pendulum.mass", "kg"},        {"pendulum.length", "m"},
      {"spin.rate", "rad/s"},        {"gravity", "m/s^2"},           {"damping.lambda", "N m s/rad"},
      {"damping.pendulum", "N m s/rad"}};
  const auto it = units.find(p);
  return it == units.end() ? "" : it->second;
}

std::optional<Figure> sweep_map(const RunData& r, const SweepMapOptions& o, FieldViolations& v) {
  const std::size_t before = v.list().size();
  check_size(o.width, o.height, v);
  if (r.run.kind() != "sweep") {
    v.add("kind", "a stability map needs a sweep run, run " + r.run.id() + " is " + r.run.kind());
    return std::nullopt;
  }
  const auto& axes = r.run.spec().sweep().axes();
  const ChannelData* mrp = r.find("max_real_part");
  const ChannelData* verdict = r.find("verdict");
  if (!mrp || !verdict) v.add("history", "the sweep has no max_real_part or verdict channel");
  if (axes.empty() || axes.size() > 2) v.add("spec", "a sweep has 1 or 2 axes, this one " + std::to_string(axes.size()));
  if (v.list().size() != before) return std::nullopt;
  const int n1 = std::max(axes[0].count(), 1), n2 = axes.size() == 2 ? std::max(axes[1].count(), 1) : 1;
  if (mrp->v.size() != static_cast<std::size_t>(n1) * n2 || verdict->v.size() != mrp->v.size()) {
    v.add("history", "the sweep stored " + std::to_string(mrp->v.size()) + " points, its axes make " +
                         std::to_string(n1 * n2) + " (a stopped sweep records none)");
    return std::nullopt;
  }
  Figure f;
  f.width = o.width;
  f.height = o.height;
  f.title = o.title.empty() ? "stability map, run " + r.label() : o.title;
  // Cell edges half a step outside the first and last points, from the stored (SI) parameter values: the
  // spec's from/to may be in the case's own units (a RigSpec in ft and slug), the stored values never are.
  const ChannelData* p1 = r.find("param1");
  const ChannelData* p2 = axes.size() == 2 ? r.find("param2") : nullptr;
  if (!p1 || (axes.size() == 2 && !p2)) {
    v.add("history", "the sweep has no param1/param2 channels");
    return std::nullopt;
  }
  auto edges = [](double first, double last, int n, double* lo, double* hi) {
    const double h = n > 1 ? (last - first) / (n - 1) : std::max(std::abs(first) * 0.1, 1e-9);
    *lo = first - h / 2;
    *hi = last + h / 2;
  };
  const auto& a1 = p1->v;
  const double x_first = a1.front(), x_last = a1[static_cast<std::size_t>(n1 - 1) * n2];
  f.x_label = axis_title(axes[0].parameter(), sweep_parameter_unit(axes[0].parameter()));
  if (axes.size() == 1) {
    // One axis: the curve max_real_part(param1), the zero line, and the boundary as vertical lines.
    Layer curve{"max_real_part", p1->v, mrp->v, palette(0), Mark::kLineAndMarkers};
    curve.marker_radius = 2.5;
    HeatMap strip;
    strip.nx = n1, strip.ny = 1;
    edges(x_first, x_last, n1, &strip.x0, &strip.x1);
    double lo = *std::min_element(mrp->v.begin(), mrp->v.end()), hi = *std::max_element(mrp->v.begin(), mrp->v.end());
    if (!(hi > lo)) hi = lo + 1;
    strip.y0 = lo, strip.y1 = hi;
    strip.values = verdict->v;
    Layer boundary = class_boundary(strip, [](double vd) { return vd == 2; });
    boundary.label = "stability boundary";
    boundary.colour = {0, 0, 0};
    boundary.dashed = true;
    Layer zero{"", {strip.x0, strip.x1}, {0, 0}, {0.4, 0.4, 0.4}, Mark::kLine, 1.0};
    f.layers = {zero, curve, boundary};
    f.x_min = strip.x0, f.x_max = strip.x1;
    f.y_label = "max real part (1/s)";
    return f;
  }
  HeatMap h;
  h.nx = n1, h.ny = n2;
  edges(x_first, x_last, n1, &h.x0, &h.x1);
  edges(p2->v.front(), p2->v[static_cast<std::size_t>(n2 - 1)], n2, &h.y0, &h.y1);
  h.values.resize(static_cast<std::size_t>(n1) * n2);
  HeatMap classes = h;
  double lo = INFINITY, hi = -INFINITY;
  for (int i = 0; i < n1; ++i)
    for (int j = 0; j < n2; ++j) {
      const std::size_t row = static_cast<std::size_t>(i) * n2 + j, cell = static_cast<std::size_t>(j) * n1 + i;
      const bool valid = verdict->v[row] >= 0 && std::isfinite(mrp->v[row]);
      h.values[cell] = valid ? mrp->v[row] : NAN;
      classes.values[cell] = verdict->v[row];
      if (valid) lo = std::min(lo, mrp->v[row]), hi = std::max(hi, mrp->v[row]);
    }
  if (!(lo <= hi)) lo = 0, hi = 1;
  if (!(hi > lo)) hi = lo + 1e-12;
  h.v_min = lo, h.v_max = hi;
  h.value_label = "max real part (1/s)";
  Layer boundary = class_boundary(classes, [](double vd) { return vd == 2; });
  boundary.label = "stability boundary";
  boundary.colour = {0, 0, 0};
  boundary.line_width = 2.2;
  f.heat_map = h;
  f.layers = {boundary};
  f.y_label = axis_title(axes[1].parameter(), sweep_parameter_unit(axes[1].parameter()));
  return f;
}

}  // namespace fsdyn::results
