// The plot and export routes (issue 9, Build 5) on a real HttpGateway over a real RunService and SQLite
// store, with a synthetic run written through the storage API (insert, claim, begin_results, append_row,
// finish_run): the PNG's samples land at the predicted pixels, the HDF5 answer reads back exactly with the
// HDF5 library, bad parameters come back as 400 with field violations.
#include <gtest/gtest.h>
#include <hdf5.h>
#include <httplib.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "png_probe.h"
#include "results/line_plot.h"
#include "results/plot_frame.h"
#include "server/executor.h"
#include "server/http_gateway.h"
#include "server/run_service.h"
#include "synthetic_run.h"

namespace fsdyn::results {
namespace {

class HttpRoutesTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() / ("fsdyn_results_http_" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
    storage::Status st;
    store_ = storage::Store::open((dir_ / "runs.db").string(), {}, &st);
    ASSERT_TRUE(store_) << st.message;
    // theta1(t) = 0.5 t^2 - t, t = 0, 0.05, ..., 3 (the geometry test's run), written as fsdynd would.
    storage::RunRecord r;
    r.id = "syn1";
    r.kind = "rig";
    fsdyn::v1::RunSpec spec;
    spec.mutable_rig()->set_end_time(3);
    r.spec = spec.SerializeAsString();
    ASSERT_TRUE(store_->insert_run(r, nullptr).ok());
    ASSERT_TRUE(store_->claim_next_run());
    auto w = store_->begin_results("syn1", {{"theta1", "rad", "angle", 0}, {"theta1_rate", "rad/s", "rate", 0}});
    ASSERT_TRUE(w);
    for (int k = 0; k <= 60; ++k) {
      const double t = 0.05 * k, row[2] = {0.5 * t * t - t, t - 1};
      t_.push_back(t);
      theta_.push_back(row[0]);
      w->append_row(t, row, 2);
    }
    w->flush(true);
    ASSERT_TRUE(store_->finish_run("syn1", storage::RunState::kSucceeded, {}, "").ok());
    server::ExecutorOptions eo;
    eo.artifact_root = (dir_ / "artifacts").string();
    executor_ = std::make_unique<server::LocalExecutor>(*store_, eo);  // never started
    service_ = std::make_unique<server::RunService>(*store_, *executor_, server::ServerLimits{});
    gateway_ = std::make_unique<server::HttpGateway>(*service_, *executor_, server::HttpOptions{});
    port_ = gateway_->bind();
    ASSERT_GT(port_, 0);
    gateway_->start();
  }
  void TearDown() override {
    if (gateway_) gateway_->stop();
    gateway_.reset();
    service_.reset();
    executor_.reset();
    store_.reset();
    std::filesystem::remove_all(dir_);
  }
  httplib::Result get(const std::string& path) {
    httplib::Client c("127.0.0.1", port_);
    c.set_read_timeout(30, 0);
    return c.Get(path);
  }

  std::filesystem::path dir_;
  std::unique_ptr<storage::Store> store_;
  std::unique_ptr<server::LocalExecutor> executor_;
  std::unique_ptr<server::RunService> service_;
  std::unique_ptr<server::HttpGateway> gateway_;
  int port_ = 0;
  std::vector<double> t_, theta_;
};

TEST_F(HttpRoutesTest, PngSamplesLandAtTheirPixels) {
  auto res = get("/v1/runs/syn1/plot.png?channels=theta1&width=640&height=420");
  ASSERT_TRUE(res);
  ASSERT_EQ(res->status, 200) << res->body;
  EXPECT_EQ(res->get_header_value("Content-Type"), "image/png");
  testing::PngProbe png(res->body);
  ASSERT_TRUE(png.ok());
  EXPECT_EQ(png.width(), 640);
  EXPECT_EQ(png.height(), 420);
  // The same figure built locally gives the layout; the gateway must have drawn the stored samples there.
  RunData local = testing::synthetic_run("syn1", "rig", t_, {{"theta1", "rad", theta_}});
  LinePlotOptions o;
  o.channels = {"theta1"};
  o.width = 640;
  o.height = 420;
  FieldViolations v;
  const Figure f = *line_plot({local}, o, v);
  const PlotFrame p = layout(f);
  int checked = 0;
  for (std::size_t k = 2; k < t_.size(); k += 7) {
    const double x = p.px(t_[k]), y = p.py(theta_[k]);
    if (std::abs(y - p.bottom) < 3 || std::abs(y - p.top) < 3) continue;
    EXPECT_LT(png.nearest(x, y, f.layers[0].colour), 0.1) << "sample " << k;
    ++checked;
  }
  EXPECT_GE(checked, 6);
}

TEST_F(HttpRoutesTest, SvgOverlayOfTwoChannels) {
  auto res = get("/v1/runs/syn1/plot.svg?channels=theta1,theta1_rate&width=500&height=300");
  ASSERT_TRUE(res);
  ASSERT_EQ(res->status, 200) << res->body;
  EXPECT_EQ(res->get_header_value("Content-Type"), "image/svg+xml");
  EXPECT_NE(res->body.find("width=\"500pt\" height=\"300pt\""), std::string::npos);
}

TEST_F(HttpRoutesTest, Hdf5ExportReadsBackExactly) {
  auto res = get("/v1/runs/syn1/export.h5");
  ASSERT_TRUE(res);
  ASSERT_EQ(res->status, 200) << res->body;
  const auto path = dir_ / "got.h5";
  std::ofstream(path, std::ios::binary) << res->body;
  const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  for (const auto& [name, want] : {std::pair{"/time", &t_}, std::pair{"/channels/theta1", &theta_}}) {
    const hid_t d = H5Dopen2(f, name, H5P_DEFAULT);
    ASSERT_GE(d, 0) << name;
    std::vector<double> got(want->size());
    ASSERT_EQ(H5Sget_simple_extent_npoints(H5Dget_space(d)), static_cast<hssize_t>(want->size()));
    H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, got.data());
    EXPECT_EQ(got, *want) << name;
    H5Dclose(d);
  }
  H5Fclose(f);
  auto csv = get("/v1/runs/syn1/export.csv");
  ASSERT_TRUE(csv);
  EXPECT_EQ(csv->status, 200);
  EXPECT_EQ(csv->body.substr(0, csv->body.find('\n')), "t,theta1,theta1_rate");
}

TEST_F(HttpRoutesTest, BadParametersAre400WithFieldViolations) {
  auto res = get("/v1/runs/syn1/plot.png?channels=nope&width=10&t_scale=abc");
  ASSERT_TRUE(res);
  EXPECT_EQ(res->status, 400);
  EXPECT_NE(res->body.find("t_scale"), std::string::npos) << res->body;
  res = get("/v1/runs/syn1/plot.png?channels=nope&width=10");
  ASSERT_TRUE(res);
  EXPECT_EQ(res->status, 400);
  EXPECT_NE(res->body.find("\"width\""), std::string::npos) << res->body;
  EXPECT_NE(res->body.find("\"channels\""), std::string::npos) << res->body;
  res = get("/v1/runs/unknown/plot.svg?channels=theta1");
  ASSERT_TRUE(res);
  EXPECT_EQ(res->status, 404);
  res = get("/v1/runs/syn1/plot.png");  // a rig run has no default picture
  ASSERT_TRUE(res);
  EXPECT_EQ(res->status, 400);
}

// The run's field files over HTTP: listed as JSON, served byte for byte, and drawn by the vof view (a 4 x 2
// cell image, liquid in the left half, in the format of solvers/slosh/vtk_writer.cc).
TEST_F(HttpRoutesTest, ArtifactsListedDownloadedAndDrawnAsAVofSlice) {
  const std::string vti =
      "<?xml version=\"1.0\"?>\n<VTKFile type=\"ImageData\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      "<ImageData WholeExtent=\"0 4 0 2 0 0\" Origin=\"0 0 0\" Spacing=\"0.25 0.25 0.25\">\n"
      "<Piece Extent=\"0 4 0 2 0 0\">\n<CellData Scalars=\"volume_fraction\">\n"
      "<DataArray type=\"Float64\" Name=\"volume_fraction\" format=\"ascii\">\n1 1 0 0 1 1 0 0 \n</DataArray>\n"
      "</CellData>\n</Piece>\n</ImageData>\n</VTKFile>\n";
  std::filesystem::create_directories(dir_ / "artifacts" / "syn1");
  { std::ofstream(dir_ / "artifacts" / "syn1" / "fields_0000.vti", std::ios::binary) << vti; }

  auto list = get("/v1/runs/syn1/artifacts");
  ASSERT_TRUE(list);
  ASSERT_EQ(list->status, 200) << list->body;
  EXPECT_NE(list->body.find("\"fields_0000.vti\""), std::string::npos) << list->body;
  EXPECT_NE(list->body.find("\"sizeBytes\":\"" + std::to_string(vti.size()) + "\""), std::string::npos) << list->body;

  auto file = get("/v1/runs/syn1/artifacts/fields_0000.vti");
  ASSERT_TRUE(file);
  ASSERT_EQ(file->status, 200);
  EXPECT_EQ(file->body, vti);
  // A traversal name is refused naming the field (docs/api.md, issue 14), no longer a 404 "no route".
  auto escape = get("/v1/runs/syn1/artifacts/..%2Fruns.db");
  ASSERT_TRUE(escape);
  EXPECT_EQ(escape->status, 400) << escape->body;
  EXPECT_NE(escape->body.find("\"field\":\"name\""), std::string::npos) << escape->body;
  auto dots = get("/v1/runs/syn1/artifacts/..");
  ASSERT_TRUE(dots);
  EXPECT_NE(dots->status, 200) << dots->body;
  auto hidden = get("/v1/runs/syn1/artifacts/..runs.db");
  ASSERT_TRUE(hidden);
  EXPECT_EQ(hidden->status, 400) << hidden->body;
  EXPECT_EQ(get("/v1/runs/nope/artifacts")->status, 404);

  auto png = get("/v1/runs/syn1/plot.png?view=vof&artifact=fields_0000.vti&width=400&height=300");
  ASSERT_TRUE(png);
  ASSERT_EQ(png->status, 200) << png->body;
  testing::PngProbe probe(png->body);
  ASSERT_TRUE(probe.ok());
  EXPECT_EQ(probe.width(), 400);
  auto missing = get("/v1/runs/syn1/plot.png?view=vof");
  ASSERT_TRUE(missing);
  EXPECT_EQ(missing->status, 400);
  EXPECT_NE(missing->body.find("artifact"), std::string::npos);
}

}  // namespace
}  // namespace fsdyn::results
