#include "results/beam_shapes.h"

#include <algorithm>
#include <cmath>

#include "results/line_plot.h"

namespace fsdyn::results {

int element_count(const RunData& r) {
  int n = 0;
  while (r.find("x_" + std::to_string(n + 1)) && r.find("y_" + std::to_string(n + 1)) &&
         r.find("theta_" + std::to_string(n + 1)))
    ++n;
  return n;
}

BeamShape shape_at(const RunData& r, double t) {
  BeamShape s;
  const ChannelData* x1 = r.find("x_1");
  if (!x1 || x1->t.empty()) return s;
  const auto it = std::lower_bound(x1->t.begin(), x1->t.end(), t);
  std::size_t k = static_cast<std::size_t>(it - x1->t.begin());
  if (k == x1->t.size() || (k > 0 && t - x1->t[k - 1] <= x1->t[k] - t)) k = k == 0 ? 0 : k - 1;
  s.t = x1->t[k];
  const int n = element_count(r);
  for (int e = 1; e <= n; ++e) {
    const std::string i = std::to_string(e);
    s.x.push_back(r.find("x_" + i)->v.at(k));
    s.y.push_back(r.find("y_" + i)->v.at(k));
    s.theta.push_back(r.find("theta_" + i)->v.at(k));
  }
  return s;
}

double element_length(const BeamShape& s) {
  if (s.x.size() < 2) return NAN;
  double sum = 0;
  for (std::size_t k = 0; k + 1 < s.x.size(); ++k)
    sum += std::hypot(s.x[k + 1] - s.x[k], s.y[k + 1] - s.y[k]) / std::cos(0.5 * (s.theta[k + 1] - s.theta[k]));
  return sum / double(s.x.size() - 1);
}

std::optional<Figure> beam_shapes(const RunData& r, const BeamShapesOptions& o, FieldViolations& v) {
  const std::size_t before = v.list().size();
  check_size(o.width, o.height, v);
  if (r.run.kind() != "swim") v.add("kind", "beam shapes need a swim run, run " + r.run.id() + " is " + r.run.kind());
  const int n = element_count(r);
  if (r.run.kind() == "swim" && n < 2) v.add("history", "the run has no element channels x_k, y_k, theta_k");
  if (v.list().size() != before) return std::nullopt;
  const ChannelData& x1 = *r.find("x_1");
  if (x1.t.empty()) {
    v.add("history", "the run has no samples");
    return std::nullopt;
  }
  std::vector<double> times = o.times;
  if (times.empty())
    for (int k = 0; k < 6; ++k) times.push_back(x1.t.front() + k * (x1.t.back() - x1.t.front()) / 5);
  for (std::size_t k = 0; k < times.size(); ++k)
    if (!(times[k] >= x1.t.front() - 1e-12 && times[k] <= x1.t.back() + 1e-12))
      v.add("times[" + std::to_string(k) + "]", "must lie in the run's time span [" + FieldViolations::format(x1.t.front()) +
                                                    ", " + FieldViolations::format(x1.t.back()) + "] s");
  if (v.list().size() != before) return std::nullopt;

  Figure f;
  f.width = o.width;
  f.height = o.height;
  f.equal_aspect = true;
  f.x_label = "x (m)";
  f.y_label = "y (m)";
  f.title = o.title.empty() ? "beam shapes, run " + r.label() : o.title;
  if (const ChannelData* cx = r.find("com_x"); cx && r.find("com_y"))
    f.layers.push_back({"centre of mass", cx->v, r.find("com_y")->v, {0.55, 0.55, 0.55}, Mark::kLine, 1.0, 3.5, true});
  for (std::size_t k = 0; k < times.size(); ++k) {
    const BeamShape s = shape_at(r, times[k]);
    const double dl = element_length(s);
    Layer body, ticks;
    body.colour = ticks.colour = palette(static_cast<int>(k));
    body.line_width = 2.5;
    ticks.line_width = 1.0;
    char buf[48];
    std::snprintf(buf, sizeof buf, "t = %.4g s", s.t);
    body.label = buf;
    for (std::size_t e = 0; e < s.x.size(); ++e) {
      // Element e: centre +- (dl / 2) d1, with a gap of 4 % so the joints show; normal tick (dl / 4) d2.
      const double c = std::cos(s.theta[e]), sn = std::sin(s.theta[e]), h = 0.48 * dl;
      body.x.insert(body.x.end(), {s.x[e] - h * c, s.x[e] + h * c, NAN});
      body.y.insert(body.y.end(), {s.y[e] - h * sn, s.y[e] + h * sn, NAN});
      ticks.x.insert(ticks.x.end(), {s.x[e], s.x[e] - 0.25 * dl * sn, NAN});
      ticks.y.insert(ticks.y.end(), {s.y[e], s.y[e] + 0.25 * dl * c, NAN});
    }
    f.layers.push_back(std::move(body));
    f.layers.push_back(std::move(ticks));
  }
  return f;
}

}  // namespace fsdyn::results
