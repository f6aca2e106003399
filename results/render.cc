#include "results/render.h"

#include <cairo-pdf.h>
#include <cairo-svg.h>
#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <vector>
#include <stdexcept>

#include "results/colour_map.h"
#include "results/plot_frame.h"

namespace fsdyn::results {

namespace {

constexpr double kFont = 12;       // tick labels, legend
constexpr double kTitleFont = 14;  // axis titles and title
constexpr double kLegendRow = 18;
constexpr double kLegendPad = 8;
constexpr double kSwatch = 24;

cairo_status_t append(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

void set_colour(cairo_t* cr, const Rgb& c) { cairo_set_source_rgb(cr, c.r, c.g, c.b); }

double text_width(cairo_t* cr, const std::string& s) {
  cairo_text_extents_t e;
  cairo_text_extents(cr, s.c_str(), &e);
  return e.x_advance;
}

// Text with its anchor at (x, y): ax, ay in {0, 0.5, 1} of its width / cap height.
void text(cairo_t* cr, const std::string& s, double x, double y, double ax, double ay, double angle = 0) {
  cairo_text_extents_t e;
  cairo_text_extents(cr, s.c_str(), &e);
  cairo_font_extents_t fe;
  cairo_font_extents(cr, &fe);
  cairo_save(cr);
  cairo_translate(cr, x, y);
  cairo_rotate(cr, angle);
  cairo_move_to(cr, -ax * e.x_advance, ay * fe.ascent * 0.75);
  cairo_show_text(cr, s.c_str());
  cairo_restore(cr);
}

// Canvas points of a polyline, NaN = pen up. A series with x non-decreasing and many more points than half
// canvas units across the plot is reduced per half-unit column to its first, minimum, maximum and last point
// (M4 aggregation, Jugel et al., VLDB 2014): the drawn line is the same at this resolution, and cairo does not
// stroke a million segments (issue 9 "Speed"; bench/results).
std::vector<Point> canvas_points(const PlotFrame& p, const Layer& l) {
  const std::size_t n = std::min(l.x.size(), l.y.size());
  std::vector<Point> out;
  const double columns = 2 * (p.right - p.left);
  bool monotone = n > 4 * columns;
  for (std::size_t k = 1; k < n && monotone; ++k) monotone = !(l.x[k] < l.x[k - 1]);
  if (!monotone) {
    out.reserve(n);
    for (std::size_t k = 0; k < n; ++k) out.push_back({p.px(l.x[k]), p.py(l.y[k])});
    return out;
  }
  long column = std::numeric_limits<long>::min();
  Point first{}, lo{}, hi{}, last{};
  std::size_t lo_k = 0, hi_k = 0;
  bool open = false;
  auto flush = [&] {
    if (!open) return;
    out.push_back(first);
    if (lo_k <= hi_k) out.push_back(lo), out.push_back(hi);
    else out.push_back(hi), out.push_back(lo);
    out.push_back(last);
    open = false;
  };
  for (std::size_t k = 0; k < n; ++k) {
    if (!std::isfinite(l.x[k]) || !std::isfinite(l.y[k])) {
      flush();
      out.push_back({NAN, NAN});
      continue;
    }
    const Point q{p.px(l.x[k]), p.py(l.y[k])};
    const long c = static_cast<long>(std::floor(2 * (q.x - p.left)));
    if (!open || c != column) {
      flush();
      column = c, first = lo = hi = last = q, lo_k = hi_k = k, open = true;
      continue;
    }
    last = q;
    if (q.y > lo.y) lo = q, lo_k = k;  // canvas y grows downwards: "lo" is the smallest value
    if (q.y < hi.y) hi = q, hi_k = k;
  }
  flush();
  return out;
}

void draw_polyline(cairo_t* cr, const PlotFrame& p, const Layer& l) {
  bool pen = false;
  for (const Point& q : canvas_points(p, l)) {
    if (!std::isfinite(q.x) || !std::isfinite(q.y)) {
      pen = false;
      continue;
    }
    if (pen) cairo_line_to(cr, q.x, q.y);
    else cairo_move_to(cr, q.x, q.y);
    pen = true;
  }
  cairo_stroke(cr);
}

void draw_markers(cairo_t* cr, const PlotFrame& p, const Layer& l) {
  for (std::size_t k = 0; k < l.x.size() && k < l.y.size(); ++k) {
    if (!std::isfinite(l.x[k]) || !std::isfinite(l.y[k])) continue;
    cairo_new_sub_path(cr);
    cairo_arc(cr, p.px(l.x[k]), p.py(l.y[k]), l.marker_radius, 0, 2 * M_PI);
  }
  cairo_stroke(cr);
}

void draw_layer(cairo_t* cr, const PlotFrame& p, const Layer& l) {
  set_colour(cr, l.colour);
  cairo_set_line_width(cr, l.line_width);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  if (l.mark != Mark::kMarkers) {
    const double dash[2] = {6, 4};
    cairo_set_dash(cr, dash, l.dashed ? 2 : 0, 0);
    draw_polyline(cr, p, l);
    cairo_set_dash(cr, nullptr, 0, 0);
  }
  if (l.mark != Mark::kLine) draw_markers(cr, p, l);
}

void draw_heat_map(cairo_t* cr, const PlotFrame& p, const HeatMap& h) {
  const double dx = (h.x1 - h.x0) / h.nx, dy = (h.y1 - h.y0) / h.ny;
  cairo_set_antialias(cr, CAIRO_ANTIALIAS_NONE);  // no hairline seams between cells
  for (int j = 0; j < h.ny; ++j)
    for (int i = 0; i < h.nx; ++i) {
      set_colour(cr, heat_colour(h, h.values[static_cast<std::size_t>(j) * h.nx + i]));
      const double xa = p.px(h.x0 + i * dx), xb = p.px(h.x0 + (i + 1) * dx);
      const double ya = p.py(h.y0 + (j + 1) * dy), yb = p.py(h.y0 + j * dy);
      cairo_rectangle(cr, std::floor(xa), std::floor(ya), std::ceil(xb) - std::floor(xa), std::ceil(yb) - std::floor(ya));
      cairo_fill(cr);
    }
  cairo_set_antialias(cr, CAIRO_ANTIALIAS_DEFAULT);
}

void draw_colour_bar(cairo_t* cr, const Figure& f, const PlotFrame& p, const HeatMap& h) {
  const double x = p.right + 16, w = 14, top = p.top, bottom = p.bottom;
  const int n = 128;
  for (int k = 0; k < n; ++k) {
    const double v = h.v_min + (k + 0.5) / n * (h.v_max - h.v_min);
    set_colour(cr, heat_colour(h, v));
    const double ya = bottom - (k + 1.0) / n * (bottom - top), yb = bottom - double(k) / n * (bottom - top);
    cairo_rectangle(cr, x, ya, w, yb - ya + 0.5);
    cairo_fill(cr);
  }
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_line_width(cr, 1);
  cairo_rectangle(cr, x + 0.5, top + 0.5, w, bottom - top);
  cairo_stroke(cr);
  const AxisTicks t = nice_ticks(h.v_min, h.v_max, 4);
  cairo_set_font_size(cr, kFont - 1);
  for (double v : t.values) {
    if (v < h.v_min - 1e-12 || v > h.v_max + 1e-12 || h.v_max <= h.v_min) continue;
    const double y = bottom - (v - h.v_min) / (h.v_max - h.v_min) * (bottom - top);
    cairo_move_to(cr, x + w, y);
    cairo_line_to(cr, x + w + 4, y);
    cairo_stroke(cr);
    text(cr, tick_label(v, t.step), x + w + 6, y, 0, 0.5);
  }
  cairo_set_font_size(cr, kFont);
  text(cr, h.value_label, std::min(f.width - 6.0, x + w + 58), 0.5 * (top + bottom), 0.5, 0.5, -M_PI / 2);
}

struct LegendBox {
  double x = 0, y = 0, w = 0, h = 0;
};

// The legend goes into the corner of the plot (top right, top left, bottom right, bottom left: the first of
// the least covered) where it hides the fewest samples.
LegendBox legend_box(cairo_t* cr, const Figure& f, const PlotFrame& p) {
  int n = 0;
  double w = 0;
  cairo_set_font_size(cr, kFont);
  for (const Layer& l : f.layers)
    if (!l.label.empty()) ++n, w = std::max(w, text_width(cr, l.label));
  LegendBox b;
  if (n == 0) return b;
  b.w = kLegendPad * 3 + kSwatch + w;
  b.h = kLegendPad * 2 + n * kLegendRow - 4;
  const double xs[2] = {p.right - 8 - b.w, p.left + 8}, ys[2] = {p.top + 8, p.bottom - 8 - b.h};
  long best = -1;
  for (int corner = 0; corner < 4; ++corner) {
    const double x = xs[corner % 2], y = ys[corner / 2];
    long covered = 0;
    for (const Layer& l : f.layers)
      for (std::size_t k = 0; k < l.x.size() && k < l.y.size(); ++k) {
        const double cx = p.px(l.x[k]), cy = p.py(l.y[k]);
        covered += cx >= x - 4 && cx <= x + b.w + 4 && cy >= y - 4 && cy <= y + b.h + 4;
      }
    if (best < 0 || covered < best) best = covered, b.x = x, b.y = y;
    if (covered == 0) break;
  }
  return b;
}

// Draws `s` centred at (x, y) in at most `max_width`: the font shrinks to 10, then the text is cut with "...".
void fitted_text(cairo_t* cr, std::string s, double x, double y, double size, double max_width) {
  cairo_set_font_size(cr, size);
  while (size > 10 && text_width(cr, s) > max_width) cairo_set_font_size(cr, size -= 0.5);
  if (text_width(cr, s) > max_width) {
    while (s.size() > 4 && text_width(cr, s + "...") > max_width) s.pop_back();
    s += "...";
  }
  text(cr, s, x, y, 0.5, 0.5);
}

void draw_legend(cairo_t* cr, const Figure& f, const PlotFrame& p) {
  const LegendBox b = legend_box(cr, f, p);
  if (b.w == 0) return;
  cairo_set_source_rgba(cr, 1, 1, 1, 0.85);
  cairo_rectangle(cr, b.x, b.y, b.w, b.h);
  cairo_fill_preserve(cr);
  cairo_set_source_rgb(cr, 0.6, 0.6, 0.6);
  cairo_set_line_width(cr, 1);
  cairo_stroke(cr);
  int k = 0;
  for (const Layer& l : f.layers) {
    if (l.label.empty()) continue;
    const double y = b.y + kLegendPad + (k + 0.5) * kLegendRow - 2;
    const double x0 = b.x + kLegendPad;
    set_colour(cr, l.colour);
    cairo_set_line_width(cr, std::max(2.0, l.line_width));
    if (l.mark != Mark::kMarkers) {
      cairo_move_to(cr, x0, y);
      cairo_line_to(cr, x0 + kSwatch, y);
      cairo_stroke(cr);
    }
    if (l.mark != Mark::kLine) {
      cairo_set_line_width(cr, l.line_width);
      cairo_new_sub_path(cr);
      cairo_arc(cr, x0 + kSwatch / 2, y, l.marker_radius, 0, 2 * M_PI);
      cairo_stroke(cr);
    }
    cairo_set_source_rgb(cr, 0, 0, 0);
    text(cr, l.label, x0 + kSwatch + kLegendPad, y, 0, 0.5);
    ++k;
  }
}

void draw(cairo_t* cr, const Figure& f) {
  const PlotFrame p = layout(f);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);

  cairo_save(cr);
  cairo_rectangle(cr, p.left, p.top, p.right - p.left, p.bottom - p.top);
  cairo_clip(cr);
  if (f.heat_map) draw_heat_map(cr, p, *f.heat_map);
  // Grid lines at the ticks, light, under the data.
  cairo_set_source_rgb(cr, 0.88, 0.88, 0.88);
  cairo_set_line_width(cr, 1);
  if (!f.heat_map) {
    for (double v : p.x.values) cairo_move_to(cr, std::round(p.px(v)) + 0.5, p.top), cairo_line_to(cr, std::round(p.px(v)) + 0.5, p.bottom);
    for (double v : p.y.values) cairo_move_to(cr, p.left, std::round(p.py(v)) + 0.5), cairo_line_to(cr, p.right, std::round(p.py(v)) + 0.5);
    cairo_stroke(cr);
  }
  for (const Layer& l : f.layers) draw_layer(cr, p, l);
  cairo_restore(cr);

  // Frame, ticks, labels.
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_line_width(cr, 1);
  cairo_rectangle(cr, p.left + 0.5, p.top + 0.5, p.right - p.left, p.bottom - p.top);
  cairo_stroke(cr);
  cairo_set_font_size(cr, kFont);
  for (double v : p.x.values) {
    const double x = std::round(p.px(v)) + 0.5;
    cairo_move_to(cr, x, p.bottom);
    cairo_line_to(cr, x, p.bottom + 5);
    cairo_stroke(cr);
    text(cr, tick_label(v, p.x.step), x, p.bottom + 16, 0.5, 0.5);
  }
  double label_w = 0;
  for (double v : p.y.values) {
    const double y = std::round(p.py(v)) + 0.5;
    cairo_move_to(cr, p.left - 5, y);
    cairo_line_to(cr, p.left, y);
    cairo_stroke(cr);
    const std::string s = tick_label(v, p.y.step);
    label_w = std::max(label_w, text_width(cr, s));
    text(cr, s, p.left - 8, y, 1, 0.5);
  }
  cairo_set_font_size(cr, kTitleFont);
  if (!f.x_label.empty()) text(cr, f.x_label, 0.5 * (p.left + p.right), p.bottom + 40, 0.5, 0.5);
  if (!f.y_label.empty())
    text(cr, f.y_label, std::max(10.0, p.left - 16 - label_w), 0.5 * (p.top + p.bottom), 0.5, 0.5, -M_PI / 2);
  if (!f.title.empty()) fitted_text(cr, f.title, 0.5 * f.width, p.top / 2, kTitleFont, f.width - 16.0);
  if (f.heat_map) draw_colour_bar(cr, f, p, *f.heat_map);
  draw_legend(cr, f, p);
}

struct SurfaceDeleter {
  void operator()(cairo_surface_t* s) const { cairo_surface_destroy(s); }
};
struct ContextDeleter {
  void operator()(cairo_t* c) const { cairo_destroy(c); }
};

void check(cairo_surface_t* s) {
  if (cairo_surface_status(s) != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error(std::string("cairo: ") + cairo_status_to_string(cairo_surface_status(s)));
}

}  // namespace

std::optional<ImageFormat> image_format_of(const std::string& name_or_path) {
  const auto dot = name_or_path.rfind('.');
  std::string ext = dot == std::string::npos ? name_or_path : name_or_path.substr(dot + 1);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext == "png") return ImageFormat::kPng;
  if (ext == "svg") return ImageFormat::kSvg;
  if (ext == "pdf") return ImageFormat::kPdf;
  return std::nullopt;
}

const char* mime_type(ImageFormat f) {
  switch (f) {
    case ImageFormat::kPng: return "image/png";
    case ImageFormat::kSvg: return "image/svg+xml";
    case ImageFormat::kPdf: return "application/pdf";
  }
  return "application/octet-stream";
}

std::string render(const Figure& f, ImageFormat format) {
  std::string out;
  std::unique_ptr<cairo_surface_t, SurfaceDeleter> surface;
  switch (format) {
    case ImageFormat::kPng: surface.reset(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, f.width, f.height)); break;
    case ImageFormat::kSvg: surface.reset(cairo_svg_surface_create_for_stream(append, &out, f.width, f.height)); break;
    case ImageFormat::kPdf: surface.reset(cairo_pdf_surface_create_for_stream(append, &out, f.width, f.height)); break;
  }
  check(surface.get());
  {
    std::unique_ptr<cairo_t, ContextDeleter> cr(cairo_create(surface.get()));
    draw(cr.get(), f);
    cairo_show_page(cr.get());
  }
  if (format == ImageFormat::kPng) {
    if (cairo_surface_write_to_png_stream(surface.get(), append, &out) != CAIRO_STATUS_SUCCESS)
      throw std::runtime_error("cairo: PNG encoding failed");
  }
  cairo_surface_finish(surface.get());  // flushes SVG and PDF into `out`
  check(surface.get());
  return out;
}

Point legend_swatch(const Figure& f, int k) {
  std::unique_ptr<cairo_surface_t, SurfaceDeleter> s(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, 1, 1));
  std::unique_ptr<cairo_t, ContextDeleter> cr(cairo_create(s.get()));
  cairo_select_font_face(cr.get(), "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  const LegendBox b = legend_box(cr.get(), f, layout(f));
  return {b.x + kLegendPad + kSwatch / 2, b.y + kLegendPad + (k + 0.5) * kLegendRow - 2};
}

}  // namespace fsdyn::results
