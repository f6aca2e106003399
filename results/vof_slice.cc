#include "results/vof_slice.h"

#include <algorithm>

#include "results/contour.h"
#include "results/line_plot.h"

namespace fsdyn::results {

std::optional<Figure> vof_slice(const VtiImage& img, const VofSliceOptions& o, FieldViolations& v) {
  const std::size_t before = v.list().size();
  check_size(o.width, o.height, v);
  const auto it = img.cell_data.find(o.array);
  if (it == img.cell_data.end()) {
    std::string names;
    for (const auto& [n, _] : img.cell_data) names += (names.empty() ? "" : ", ") + n;
    v.add("array", "the image has no cell array \"" + o.array + "\" (arrays: " + names + ")");
  }
  const int k = o.k < 0 ? img.n[2] / 2 : o.k;
  if (k >= img.n[2]) v.add("k", "must be in [0, " + std::to_string(img.n[2] - 1) + "], got " + std::to_string(k));
  if (v.list().size() != before) return std::nullopt;
  HeatMap h;
  h.nx = img.n[0], h.ny = img.n[1];
  h.x0 = img.origin[0], h.x1 = img.origin[0] + img.n[0] * img.spacing[0];
  h.y0 = img.origin[1], h.y1 = img.origin[1] + img.n[1] * img.spacing[1];
  const std::size_t layer = static_cast<std::size_t>(h.nx) * h.ny;
  h.values.assign(it->second.begin() + k * layer, it->second.begin() + (k + 1) * layer);
  const bool fraction = o.array == "volume_fraction";
  h.v_min = fraction ? 0 : *std::min_element(h.values.begin(), h.values.end());
  h.v_max = fraction ? 1 : *std::max_element(h.values.begin(), h.values.end());
  if (!(h.v_max > h.v_min)) h.v_max = h.v_min + 1;
  h.value_label = fraction ? "volume fraction" : o.array;
  Figure f;
  f.width = o.width;
  f.height = o.height;
  f.heat_map = h;
  f.equal_aspect = true;  // a tank slice keeps its shape
  f.x_label = "x (m)";
  f.y_label = "y (m)";
  f.title = o.title.empty() ? o.array + (img.n[2] > 1 ? ", layer k = " + std::to_string(k) : "") : o.title;
  if (fraction) {
    Layer s = class_boundary(h, [](double a) { return a >= 0.5; });
    s.label = "free surface (alpha = 0.5)";
    s.colour = {0.9, 0.1, 0.1};
    s.line_width = 1.5;
    f.layers.push_back(std::move(s));
  }
  return f;
}

}  // namespace fsdyn::results
