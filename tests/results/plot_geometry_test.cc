// Line plots (issue 9, Tests "Plots"): the files are valid images of the requested size, a synthetic run's
// samples land at the pixels the layout predicts (read back with cairo's PNG reader), several runs and a
// reference overlay appear with their legend swatches, axis titles carry the stored units.
#include <gtest/gtest.h>

#include <cmath>

#include "png_probe.h"
#include "results/line_plot.h"
#include "results/plot_frame.h"
#include "results/render.h"
#include "synthetic_run.h"

namespace fsdyn::results {
namespace {

using testing::PngProbe;
using testing::synthetic_run;

// theta(t) = 0.5 t^2 - t on [0, 3] (rad), 61 samples; omega = t - 1 (rad/s).
RunData quadratic_run(const std::string& id, double scale = 1) {
  std::vector<double> t, theta, omega;
  for (int k = 0; k <= 60; ++k) {
    const double s = 0.05 * k;
    t.push_back(s);
    theta.push_back(scale * (0.5 * s * s - s));
    omega.push_back(scale * (s - 1));
  }
  return synthetic_run(id, "rig", t, {{"theta1", "rad", theta}, {"theta1_rate", "rad/s", omega}});
}

TEST(LinePlot, SamplesLandAtTheirPixels) {
  const RunData run = quadratic_run("r1");
  FieldViolations v;
  LinePlotOptions o;
  o.channels = {"theta1"};
  o.width = 640;
  o.height = 420;
  auto f = line_plot({run}, o, v);
  ASSERT_TRUE(f) << v.list().front().description;
  EXPECT_EQ(f->x_label, "t (s)");
  EXPECT_EQ(f->y_label, "theta1 (rad)");  // unit from the stored channel metadata
  const PlotFrame p = layout(*f);
  // Nice ticks: t in [0, 3] -> 0 ... 3 step 0.5; theta in [-0.5, 1.5] -> -0.5 ... 1.5 step 0.5.
  EXPECT_DOUBLE_EQ(p.x.lo, 0);
  EXPECT_DOUBLE_EQ(p.x.hi, 3);
  EXPECT_DOUBLE_EQ(p.y.lo, -0.5);
  EXPECT_DOUBLE_EQ(p.y.hi, 1.5);

  PngProbe png(render(*f, ImageFormat::kPng));
  ASSERT_TRUE(png.ok());
  EXPECT_EQ(png.width(), 640);
  EXPECT_EQ(png.height(), 420);
  const Rgb c = f->layers[0].colour;
  const auto& ch = *run.find("theta1");
  // Every 5th sample: the line colour within one pixel of the predicted position (tolerance 0.1 of full scale
  // per colour channel: anti-aliasing of a 1.5 px line); 12 px above it, background (not the line).
  int checked = 0;
  for (std::size_t k = 0; k < ch.t.size(); k += 5) {
    const double x = p.px(ch.t[k]), y = p.py(ch.v[k]);
    // Samples on the frame (the minimum theta = -0.5 is the axis end) are covered by the black frame line.
    if (std::abs(y - p.bottom) < 3 || std::abs(y - p.top) < 3 || std::abs(x - p.left) < 3 || std::abs(x - p.right) < 3) continue;
    ++checked;
    EXPECT_LT(png.nearest(x, y, c), 0.1) << "sample " << k << " at (" << x << ", " << y << ")";
    EXPECT_GT(png.nearest(x, y - 12, c, 0), 0.3) << "sample " << k;
  }
  EXPECT_GE(checked, 9);
  // The frame's left edge is black at the middle of the plot's height.
  EXPECT_LT(png.nearest(p.left + 0.5, 0.5 * (p.top + p.bottom), {0, 0, 0}, 0), 0.05);
}

TEST(LinePlot, RunsOverlaidWithReferenceMarkersAndLegend) {
  const RunData a = quadratic_run("a"), b = quadratic_run("b", 0.5);
  Curve ref{"t", "theta1", {0.5, 1.5, 2.5}, {-0.375, -0.375, 0.625}};  // theta of run a at those times
  LinePlotOptions o;
  o.channels = {"theta1"};
  o.reference = ref;
  o.reference_label = "measured";
  FieldViolations v;
  auto f = line_plot({a, b}, o, v);
  ASSERT_TRUE(f);
  ASSERT_EQ(f->layers.size(), 3u);
  EXPECT_EQ(f->layers[0].label, "a: theta1");
  EXPECT_EQ(f->layers[1].label, "b: theta1");
  EXPECT_EQ(f->layers[2].label, "measured");
  EXPECT_NE(f->layers[0].colour, f->layers[1].colour);
  const PlotFrame p = layout(*f);
  PngProbe png(render(*f, ImageFormat::kPng));
  ASSERT_TRUE(png.ok());
  EXPECT_EQ(png.width(), 800);
  EXPECT_EQ(png.height(), 500);
  // Run b's curve at t = 3: 0.5 * 1.5 = 0.75.
  EXPECT_LT(png.nearest(p.px(2.9), p.py(0.5 * (0.5 * 2.9 * 2.9 - 2.9)), f->layers[1].colour), 0.1);
  // Reference: open black circles of radius 3.5 px; the ring passes 3.5 px right of each point.
  for (std::size_t k = 0; k < ref.x.size(); ++k)
    EXPECT_LT(png.nearest(p.px(ref.x[k]) + f->layers[2].marker_radius, p.py(ref.y[k]), {0, 0, 0}), 0.35) << k;
  // Legend: swatches of both runs in their colours, the reference's ring in black.
  for (int k = 0; k < 2; ++k) {
    const Point s = legend_swatch(*f, k);
    EXPECT_LT(png.nearest(s.x, s.y, f->layers[k].colour), 0.1) << "legend entry " << k;
  }
  const Point s = legend_swatch(*f, 2);
  EXPECT_LT(png.nearest(s.x + f->layers[2].marker_radius, s.y, {0, 0, 0}), 0.35);
}

TEST(LinePlot, VectorFormatsHaveTheRequestedPageSize) {
  LinePlotOptions o;
  o.channels = {"theta1", "theta1_rate"};
  o.width = 720;
  o.height = 360;
  FieldViolations v;
  auto f = line_plot({quadratic_run("r")}, o, v);
  ASSERT_TRUE(f);
  EXPECT_EQ(f->y_label, "theta1 (rad), theta1_rate (rad/s)");
  const std::string svg = render(*f, ImageFormat::kSvg);
  EXPECT_EQ(svg.rfind("<?xml", 0), 0u);
  EXPECT_NE(svg.find("width=\"720pt\" height=\"360pt\""), std::string::npos) << svg.substr(0, 300);
  const std::string pdf = render(*f, ImageFormat::kPdf);
  EXPECT_EQ(pdf.rfind("%PDF-", 0), 0u);
  EXPECT_NE(pdf.find("/MediaBox [ 0 0 720 360 ]"), std::string::npos);
  EXPECT_EQ(image_format_of("plot.SVG"), ImageFormat::kSvg);
  EXPECT_FALSE(image_format_of("plot.gif"));
}

// 400,000 samples of sin(2 pi 200 t) on [0, 1] (80 periods per 100 px): drawn through the per-column
// first/min/max/last reduction, every column still reaches both peaks.
TEST(LinePlot, DenseSeriesKeepsItsPeaks) {
  std::vector<double> t, y;
  for (int k = 0; k < 400000; ++k) t.push_back(k / 399999.0), y.push_back(std::sin(2 * M_PI * 200 * t.back()));
  LinePlotOptions o;
  o.channels = {"y"};
  FieldViolations v;
  auto f = line_plot({synthetic_run("d", "rig", t, {{"y", "1", y}})}, o, v);
  ASSERT_TRUE(f);
  const PlotFrame p = layout(*f);
  PngProbe png(render(*f, ImageFormat::kPng));
  ASSERT_TRUE(png.ok());
  const Rgb c = f->layers[0].colour;
  for (double x : {0.1, 0.33, 0.5, 0.77}) {
    EXPECT_LT(png.nearest(p.px(x), p.py(0.9), c), 0.1) << x;
    EXPECT_LT(png.nearest(p.px(x), p.py(-0.9), c), 0.1) << x;
    EXPECT_LT(png.nearest(p.px(x), p.py(0.0), c), 0.1) << x;
  }
}

TEST(LinePlot, BadInputNamesEveryField) {
  LinePlotOptions o;
  o.channels = {"nope", "theta1"};
  o.x_channel = "also_nope";
  o.width = 10;
  FieldViolations v;
  EXPECT_FALSE(line_plot({quadratic_run("r")}, o, v));
  ASSERT_EQ(v.list().size(), 3u);
  EXPECT_EQ(v.list()[0].field, "width");
  EXPECT_EQ(v.list()[1].field, "x");
  EXPECT_EQ(v.list()[2].field, "channels");
  EXPECT_NE(v.list()[2].description.find("channels: theta1, theta1_rate"), std::string::npos) << v.list()[2].description;
}

}  // namespace
}  // namespace fsdyn::results
