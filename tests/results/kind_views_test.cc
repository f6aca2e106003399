// Pictures per job kind (issue 9, Build 2) on synthetic runs with known answers: the sweep map's boundary
// midway between stable and unstable points, the beam's element length recovered from its recorded centres,
// the surge front from a probe row, free-surface profiles, and a volume-fraction slice from a .vti written
// the way solvers/slosh/vtk_writer.cc writes it.
#include <gtest/gtest.h>

#include <cmath>

#include "png_probe.h"
#include "results/beam_shapes.h"
#include "results/colour_map.h"
#include "results/contour.h"
#include "results/plot_frame.h"
#include "results/render.h"
#include "results/surface_profiles.h"
#include "results/sweep_map.h"
#include "results/vof_slice.h"
#include "synthetic_run.h"

namespace fsdyn::results {
namespace {

using testing::PngProbe;
using testing::synthetic_run;

// A 2-D sweep over spin.rate in [1, 5] (5 points) and pendulum.length in [0.1, 0.4] (4 points); unstable
// (verdict 2, max_real_part = rate - 3) where rate > 3, else marginal (verdict 1, 0).
RunData sweep_run() {
  fsdyn::v1::RunSpec spec;
  auto* a = spec.mutable_sweep()->add_axes();
  // from/to as a case in other units might give them (x 3.28084): the map must use the stored SI values.
  a->set_parameter("spin.rate"), a->set_from(3.28084), a->set_to(16.4042), a->set_count(5);
  auto* b = spec.mutable_sweep()->add_axes();
  b->set_parameter("pendulum.length"), b->set_from(0.1), b->set_to(0.4), b->set_count(4);
  std::vector<double> t, p1, p2, mrp, verdict;
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 4; ++j) {  // second axis fastest (solvers/rig/sweep.cc)
      t.push_back(double(t.size()));
      p1.push_back(1 + i), p2.push_back(0.1 + 0.1 * j);
      mrp.push_back(i + 1 > 3 ? i + 1 - 3.0 : 0.0);
      verdict.push_back(i + 1 > 3 ? 2 : 1);
    }
  return synthetic_run("s", "sweep", t,
                       {{"param1", "1", p1}, {"param2", "1", p2}, {"max_real_part", "1/s", mrp}, {"verdict", "1", verdict}},
                       spec);
}

TEST(SweepMap, BoundaryMidwayBetweenStableAndUnstablePoints) {
  FieldViolations v;
  auto f = sweep_map(sweep_run(), {}, v);
  ASSERT_TRUE(f) << v.list().front().description;
  ASSERT_TRUE(f->heat_map);
  EXPECT_EQ(f->x_label, "spin.rate (rad/s)");
  EXPECT_EQ(f->y_label, "pendulum.length (m)");
  EXPECT_DOUBLE_EQ(f->heat_map->x0, 0.5);  // cell edges half a step outside the first and last points
  EXPECT_DOUBLE_EQ(f->heat_map->x1, 5.5);
  const Layer& b = f->layers.at(0);
  EXPECT_EQ(b.label, "stability boundary");
  // Vertical boundary at rate = 3.5 (between points 3 and 4) over the 3 squares between the 4 lengths.
  int segments = 0;
  for (std::size_t k = 0; k < b.x.size(); ++k)
    if (!std::isnan(b.x[k])) {
      EXPECT_DOUBLE_EQ(b.x[k], 3.5);
      EXPECT_GE(b.y[k], 0.1 - 1e-12);
      EXPECT_LE(b.y[k], 0.4 + 1e-12);
      ++segments;
    }
  EXPECT_EQ(segments, 6);  // 3 segments, 2 ends each
  // Rendered: the boundary is black on the map at (3.5, 0.25); an unstable cell at (5, 0.25) has the top
  // colour of the map, a stable one at (1, 0.25) its bottom colour.
  const PlotFrame p = layout(*f);
  PngProbe png(render(*f, ImageFormat::kPng));
  ASSERT_TRUE(png.ok());
  EXPECT_EQ(png.width(), 800);
  EXPECT_EQ(png.height(), 600);
  EXPECT_LT(png.nearest(p.px(3.5), p.py(0.25), {0, 0, 0}), 0.1);
  EXPECT_LT(png.nearest(p.px(5), p.py(0.25), heat_colour(*f->heat_map, 2), 0), 0.02);
  EXPECT_LT(png.nearest(p.px(1), p.py(0.25), heat_colour(*f->heat_map, 0), 0), 0.02);
}

TEST(SweepMap, RefusesOtherKinds) {
  FieldViolations v;
  RunData r = sweep_run();
  r.run.set_kind("rig");
  EXPECT_FALSE(sweep_map(r, {}, v));
  EXPECT_EQ(v.list().at(0).field, "kind");
}

// A chain of N rigid elements of length dl: joints p_0 (head tip), p_k = p_{k-1} + dl d1_k, centres midway
// (an independent construction of what solvers/swim records as x_k, y_k, theta_k).
RunData swim_run(double dl, int n) {
  std::vector<double> t = {0, 0.5, 1.0};
  std::vector<testing::SyntheticChannel> ch;
  for (int k = 1; k <= n; ++k)
    for (const char* q : {"x_", "y_", "theta_"}) ch.push_back({q + std::to_string(k), q[0] == 't' ? "rad" : "m", {}});
  std::vector<double> cx, cy;
  for (double s : t) {
    double px = 1 + s, py = 0.2 * s;
    for (int k = 0; k < n; ++k) {
      const double th = 0.3 * std::sin(1.3 * k + 2 * s);
      const double qx = px + dl * std::cos(th), qy = py + dl * std::sin(th);
      ch[3 * k].v.push_back(0.5 * (px + qx));
      ch[3 * k + 1].v.push_back(0.5 * (py + qy));
      ch[3 * k + 2].v.push_back(th);
      px = qx, py = qy;
    }
    cx.push_back(1 + s), cy.push_back(0.2 * s);
  }
  ch.push_back({"com_x", "m", cx});
  ch.push_back({"com_y", "m", cy});
  return synthetic_run("w", "swim", t, ch);
}

TEST(BeamShapes, ElementLengthFromRecordedCentres) {
  const RunData r = swim_run(0.1, 9);
  EXPECT_EQ(element_count(r), 9);
  const BeamShape s = shape_at(r, 0.6);  // nearest sample: t = 0.5
  EXPECT_DOUBLE_EQ(s.t, 0.5);
  EXPECT_NEAR(element_length(s), 0.1, 1e-14);
  FieldViolations v;
  BeamShapesOptions o;
  o.times = {0, 1};
  auto f = beam_shapes(r, o, v);
  ASSERT_TRUE(f);
  EXPECT_TRUE(f->equal_aspect);
  // Layers: trajectory, then (body, director ticks) per time. Body element 1 at t = 0 runs from near the
  // head tip (1, 0) along theta_1.
  ASSERT_EQ(f->layers.size(), 5u);
  EXPECT_EQ(f->layers[1].label, "t = 0 s");
  const double th = 0.3 * std::sin(0.0);
  EXPECT_NEAR(f->layers[1].x[0], 1 + 0.02 * 0.1 * std::cos(th), 1e-12);
  PngProbe png(render(*f, ImageFormat::kPng));
  ASSERT_TRUE(png.ok());
  const PlotFrame p = layout(*f);
  EXPECT_NEAR((p.right - p.left) / (p.x.hi - p.x.lo), (p.bottom - p.top) / (p.y.hi - p.y.lo), 1e-9);  // equal scales
  EXPECT_LT(png.nearest(p.px(r.find("x_5")->v[2]), p.py(r.find("y_5")->v[2]), f->layers[3].colour), 0.1);
  o.times = {2};
  FieldViolations w;
  EXPECT_FALSE(beam_shapes(r, o, w));
  EXPECT_EQ(w.list().at(0).field, "times[0]");
}

// Slosh run in a 1 x 0.5 box (ny = 10: cell height 0.05, front threshold 0.025) with probes at x = 0, 0.1,
// ..., 1 and a wedge-shaped surface h(x) = 0.2 (1 - x / X(t)) with the front at X(t) = 0.3 + 0.5 t.
RunData slosh_run() {
  fsdyn::v1::RunSpec spec;
  auto* s = spec.mutable_slosh();
  s->mutable_box()->set_length(1);
  s->mutable_box()->set_height(0.5);
  s->mutable_grid()->set_nx(20);
  s->mutable_grid()->set_ny(10);
  std::vector<testing::SyntheticChannel> ch;
  const std::vector<double> t = {0, 0.4, 0.8};
  for (int k = 10; k >= 0; --k) {  // declared out of x order on purpose
    const std::string name = std::string("p").append(std::to_string(k));
    auto* p = s->add_probes();
    p->set_name(name);
    p->set_x(0.1 * k);
    testing::SyntheticChannel c{std::string("probe.").append(name), "m", {}};
    for (double tt : t) c.v.push_back(std::max(0.0, 0.2 * (1 - 0.1 * k / (0.3 + 0.5 * tt))));
    ch.push_back(c);
  }
  return synthetic_run("d", "slosh", t, ch, spec);
}

TEST(SloshViews, SurgeFrontFromTheProbeRow) {
  const RunData r = slosh_run();
  FieldViolations v;
  auto front = r.find_or_derive("surge_front", "--channel", v);
  ASSERT_TRUE(front) << v.list().front().description;
  EXPECT_EQ(front->unit, "m");
  // Depth 0.025 is reached at x = X (1 - 0.125); linear between probes 0.1 apart, exact on a linear wedge.
  for (std::size_t k = 0; k < 3; ++k) {
    const double X = 0.3 + 0.5 * front->t[k];
    EXPECT_NEAR(front->v[k], 0.875 * X, 1e-12) << "t " << front->t[k];
  }
  FieldViolations w;
  RunData no_grid = r;
  no_grid.run.mutable_spec()->mutable_slosh()->mutable_grid()->set_ny(0);
  EXPECT_FALSE(no_grid.find_or_derive("surge_front", "--channel", w));
  EXPECT_EQ(w.list().at(0).field, "--channel");
}

TEST(SloshViews, FreeSurfaceProfiles) {
  FieldViolations v;
  SurfaceProfilesOptions o;
  o.times = {0.4};
  auto f = surface_profiles(slosh_run(), o, v);
  ASSERT_TRUE(f);
  ASSERT_EQ(f->layers.size(), 1u);
  const Layer& l = f->layers[0];
  ASSERT_EQ(l.x.size(), 11u);
  for (std::size_t k = 0; k < l.x.size(); ++k) {
    EXPECT_DOUBLE_EQ(l.x[k], 0.1 * k);  // sorted by x from the spec
    EXPECT_DOUBLE_EQ(l.y[k], std::max(0.0, 0.2 * (1 - 0.1 * k / 0.5)));
  }
  PngProbe png(render(*f, ImageFormat::kPng));
  const PlotFrame p = layout(*f);
  EXPECT_LT(png.nearest(p.px(0.2), p.py(0.12), l.colour), 0.1);
}

TEST(SloshViews, VolumeFractionSliceFromAVti) {
  // 4 x 2 cells, liquid (alpha 1) in the left half, the format of solvers/slosh/vtk_writer.cc.
  const std::string vti =
      "<?xml version=\"1.0\"?>\n<VTKFile type=\"ImageData\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      "<ImageData WholeExtent=\"0 4 0 2 0 0\" Origin=\"0 0 0\" Spacing=\"0.25 0.25 0.25\">\n"
      "<Piece Extent=\"0 4 0 2 0 0\">\n<CellData Scalars=\"volume_fraction\" Vectors=\"velocity\">\n"
      "<DataArray type=\"Float64\" Name=\"volume_fraction\" format=\"ascii\">\n1 1 0 0 1 1 0 0 \n</DataArray>\n"
      "<DataArray type=\"Float64\" Name=\"velocity\" NumberOfComponents=\"3\" format=\"ascii\">\n"
      "0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 \n</DataArray>\n"
      "</CellData>\n</Piece>\n</ImageData>\n</VTKFile>\n";
  FieldViolations v;
  auto img = parse_vti(vti, "--field", v);
  ASSERT_TRUE(img) << v.list().front().description;
  EXPECT_EQ(img->n, (std::array<int, 3>{4, 2, 1}));
  EXPECT_EQ(img->cell_data.count("velocity"), 0u);
  auto f = vof_slice(*img, {}, v);
  ASSERT_TRUE(f);
  EXPECT_DOUBLE_EQ(f->heat_map->x1, 1.0);
  const Layer& s = f->layers.at(0);  // the 0.5 level: x = 0.5 between cell centres 0.375 and 0.625
  for (std::size_t k = 0; k < s.x.size(); ++k)
    if (!std::isnan(s.x[k])) {
      EXPECT_DOUBLE_EQ(s.x[k], 0.5);
    }
  VofSliceOptions bad;
  bad.array = "alpha";
  bad.k = 3;
  FieldViolations w;
  EXPECT_FALSE(vof_slice(*img, bad, w));
  ASSERT_EQ(w.list().size(), 2u);
  EXPECT_EQ(w.list()[0].field, "array");
  EXPECT_EQ(w.list()[1].field, "k");
  FieldViolations x;
  EXPECT_FALSE(parse_vti("<VTKFile/>", "--field", x));
  EXPECT_EQ(x.list().at(0).field, "--field");
}

}  // namespace
}  // namespace fsdyn::results
