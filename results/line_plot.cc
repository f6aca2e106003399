#include "results/line_plot.h"

#include <cmath>

namespace fsdyn::results {

std::string axis_title(const std::string& name, const std::string& unit) {
  return unit.empty() || unit == "1" ? name : name + " (" + unit + ")";
}

void check_size(int width, int height, FieldViolations& v) {
  if (width < 64 || width > 8192) v.add("width", "must be in [64, 8192] pixels, got " + std::to_string(width));
  if (height < 64 || height > 8192) v.add("height", "must be in [64, 8192] pixels, got " + std::to_string(height));
}

std::optional<Figure> line_plot(const std::vector<RunData>& runs, const LinePlotOptions& o, FieldViolations& v) {
  const std::size_t before = v.list().size();
  check_size(o.width, o.height, v);
  if (o.channels.empty()) v.add("channels", "name at least one channel");
  if (!std::isfinite(o.x_scale) || o.x_scale == 0) v.add("x_scale", "must be a finite non-zero number");
  if (!std::isfinite(o.y_scale) || o.y_scale == 0) v.add("y_scale", "must be a finite non-zero number");
  if (runs.empty()) v.add("runs", "name at least one run");

  Figure f;
  f.width = o.width;
  f.height = o.height;
  std::string x_unit = "s", x_name = "t";
  std::vector<std::pair<std::string, std::string>> y_titles;  // distinct (channel, unit) for the axis title
  int colour = 0;
  for (const RunData& r : runs) {
    std::optional<ChannelData> xc;
    if (!o.x_channel.empty()) {
      xc = r.find_or_derive(o.x_channel, "x", v);
      if (xc) x_name = xc->name, x_unit = xc->unit;
    }
    for (const auto& name : o.channels) {
      auto c = r.find_or_derive(name, "channels", v);
      if (!c) continue;
      Layer l;
      l.colour = palette(colour++);
      l.label = runs.size() > 1 ? r.run.id() + ": " + c->name : c->name;
      const std::vector<double>& xs = xc ? xc->v : c->t;
      if (xs.size() != c->v.size()) {
        v.add("x", "channel " + o.x_channel + " has " + std::to_string(xs.size()) + " samples, " + c->name + " has " +
                       std::to_string(c->v.size()));
        continue;
      }
      for (std::size_t k = 0; k < xs.size(); ++k) {
        l.x.push_back(xs[k] * o.x_scale);
        l.y.push_back(c->v[k] * o.y_scale);
      }
      f.layers.push_back(std::move(l));
      const std::pair<std::string, std::string> title{c->name, c->unit};
      if (std::find(y_titles.begin(), y_titles.end(), title) == y_titles.end()) y_titles.push_back(title);
    }
  }
  if (v.list().size() != before) return std::nullopt;
  if (o.reference) {
    Layer l;
    l.colour = {0, 0, 0};
    l.mark = Mark::kMarkers;
    l.line_width = 1.2;
    l.label = o.reference_label.empty() ? "reference " + o.reference->y_name : o.reference_label;
    l.x = o.reference->x;
    l.y = o.reference->y;
    f.layers.push_back(std::move(l));
  }
  auto scaled = [](const std::string& title, double s) {
    if (s == 1) return title;
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.4g", s);
    return title + " x " + buf;
  };
  f.x_label = !o.x_label.empty() ? o.x_label : scaled(axis_title(x_name, x_unit), o.x_scale);
  if (!o.y_label.empty()) {
    f.y_label = o.y_label;
  } else {
    // One unit for all: "a, b (unit)"; else "a (u1), b (u2)".
    bool same = true;
    for (const auto& t : y_titles) same = same && t.second == y_titles.front().second;
    std::string s;
    for (const auto& t : y_titles) s += (s.empty() ? "" : ", ") + (same ? t.first : axis_title(t.first, t.second));
    if (same && !y_titles.empty()) s = axis_title(s, y_titles.front().second);
    f.y_label = scaled(s, o.y_scale);
  }
  if (!o.title.empty()) f.title = o.title;
  else if (runs.size() == 1) f.title = "run " + runs.front().label();
  else f.title = std::to_string(runs.size()) + " runs";
  return f;
}

}  // namespace fsdyn::results
