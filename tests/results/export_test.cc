// Exports read back with independent readers (issue 9, Tests "Exports"): HDF5 with h5dump (hdf5-tools) and
// with the HDF5 library's own read calls, VTK XML with Python's xml.etree; stored values match exactly.
#include <gtest/gtest.h>
#include <hdf5.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <sstream>
#include <unistd.h>

#include "results/csv_export.h"
#include "results/hdf5_export.h"
#include "results/vtk_export.h"
#include "synthetic_run.h"

namespace fsdyn::results {
namespace {

using testing::synthetic_run;

std::string run_command(const std::string& cmd) {
  std::unique_ptr<FILE, int (*)(FILE*)> p(popen(cmd.c_str(), "r"), pclose);
  std::string out;
  char buf[4096];
  while (p && fgets(buf, sizeof buf, p.get())) out += buf;
  return out;
}

std::filesystem::path temp_dir(const std::string& name) {
  auto d = std::filesystem::temp_directory_path() / ("fsdyn_results_test_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

// Values that do not survive a short decimal print: thirds, tiny and huge magnitudes, negative zero.
RunData awkward_run() {
  std::vector<double> t, a, b;
  for (int k = 0; k < 50; ++k) {
    t.push_back(k / 3.0);
    a.push_back(std::sin(k * 0.7) / 7.0 + (k == 7 ? 1e-300 : 0));
    b.push_back(k == 3 ? -0.0 : std::exp(k * 0.9) * 1.0e-10);
  }
  fsdyn::v1::RunSpec spec;
  spec.set_title("awkward numbers");
  spec.mutable_rig()->set_end_time(16.5);
  RunData r = synthetic_run("exp1", "rig", t, {{"theta1", "rad", a}, {"motor_torque", "N m", b}}, spec);
  auto* s = r.run.add_summary();
  s->set_key("wall_time"), s->set_number(1.0 / 3), s->set_unit("s");
  auto* s2 = r.run.add_summary();
  s2->set_key("fields"), s2->set_text("slosh.pvd");
  return r;
}

// Numbers of an h5dump DATA block printed with -m %.17g.
std::vector<double> h5dump_values(const std::string& out) {
  std::vector<double> v;
  const auto a = out.find("DATA {");
  if (a == std::string::npos) return v;
  std::string body = out.substr(a + 6, out.find('}', a) - a - 6);
  std::istringstream in(body);
  std::string tok;
  while (in >> tok) {
    if (tok.find("):") != std::string::npos) continue;  // index labels like (0):
    while (!tok.empty() && (tok.back() == ',')) tok.pop_back();
    if (tok.empty()) continue;
    v.push_back(std::strtod(tok.c_str(), nullptr));
  }
  return v;
}

TEST(Hdf5Export, H5dumpReadsBackEveryValueExactly) {
  if (std::string(FSDYN_H5DUMP).empty()) GTEST_SKIP() << "h5dump (hdf5-tools) not installed";
  const RunData r = awkward_run();
  const auto dir = temp_dir("h5");
  const std::string path = (dir / "run.h5").string();
  ASSERT_EQ(write_hdf5(r, path), "");
  for (const auto& [name, values] : {std::pair{"/time", &r.channels[0].t}, std::pair{"/channels/theta1", &r.channels[0].v},
                                     std::pair{"/channels/motor_torque", &r.channels[1].v}}) {
    const auto got = h5dump_values(run_command(std::string(FSDYN_H5DUMP) + " -m %.17g -d " + name + " " + path));
    ASSERT_EQ(got.size(), values->size()) << name;
    for (std::size_t k = 0; k < got.size(); ++k) {
      EXPECT_EQ(got[k], (*values)[k]) << name << "[" << k << "]";
      EXPECT_EQ(std::signbit(got[k]), std::signbit((*values)[k])) << name << "[" << k << "]";
    }
  }
  const std::string attrs = run_command(std::string(FSDYN_H5DUMP) + " -A " + path);
  EXPECT_NE(attrs.find("\"exp1\""), std::string::npos);
  EXPECT_NE(attrs.find("\"N m\""), std::string::npos);  // unit of motor_torque
  EXPECT_NE(attrs.find("\"slosh.pvd\""), std::string::npos);
  EXPECT_NE(attrs.find("end_time"), std::string::npos);
  EXPECT_NE(attrs.find("16.5"), std::string::npos);  // inside spec_json
  std::filesystem::remove_all(dir);
}

TEST(Hdf5Export, LibraryReadBackAndAttributes) {
  const RunData r = awkward_run();
  const auto dir = temp_dir("h5lib");
  const std::string path = (dir / "run.h5").string();
  ASSERT_EQ(write_hdf5(r, path), "");
  const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  const hid_t d = H5Dopen2(f, "/channels/theta1", H5P_DEFAULT);
  ASSERT_GE(d, 0);
  std::vector<double> got(r.channels[0].v.size());
  ASSERT_GE(H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, got.data()), 0);
  EXPECT_EQ(got, r.channels[0].v);
  const hid_t a = H5Aopen(d, "unit", H5P_DEFAULT);
  const hid_t type = H5Aget_type(a);
  std::string unit(H5Tget_size(type), '\0');
  H5Aread(a, type, unit.data());
  EXPECT_EQ(unit, "rad");
  H5Tclose(type), H5Aclose(a), H5Dclose(d);
  const hid_t s = H5Gopen2(f, "/summary", H5P_DEFAULT);
  const hid_t w = H5Aopen(s, "wall_time", H5P_DEFAULT);
  double wall = 0;
  H5Aread(w, H5T_NATIVE_DOUBLE, &wall);
  EXPECT_EQ(wall, 1.0 / 3);
  H5Aclose(w), H5Gclose(s), H5Fclose(f);
  std::string err;
  EXPECT_FALSE(hdf5_bytes(r, &err).empty());
  EXPECT_EQ(err, "");
  EXPECT_NE(write_hdf5(r, (dir / "no" / "such" / "dir.h5").string()), "");
  std::filesystem::remove_all(dir);
}

TEST(CsvExport, WideAndExact) {
  const RunData r = awkward_run();
  const std::string csv = csv_text(r);
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "t,theta1,motor_torque");
  for (std::size_t k = 0; std::getline(in, line); ++k) {
    double t, a, b;
    ASSERT_EQ(std::sscanf(line.c_str(), "%lf,%lf,%lf", &t, &a, &b), 3);
    EXPECT_EQ(t, r.channels[0].t[k]);
    EXPECT_EQ(a, r.channels[0].v[k]);
    EXPECT_EQ(b, r.channels[1].v[k]);
  }
}

// Beam of 3 elements recorded at two times; VTK read back by xml.etree: every point and director exact.
TEST(VtkExport, SwimBeamShapesReadBackByAnXmlParser) {
  if (std::string(FSDYN_PYTHON).empty()) GTEST_SKIP() << "python3 not found";
  std::vector<testing::SyntheticChannel> ch;
  const double dl = 0.25;
  const std::vector<double> th = {0.1, -0.2, 0.3};
  for (int k = 0; k < 3; ++k) {
    ch.push_back({"x_" + std::to_string(k + 1), "m", {}});
    ch.push_back({"y_" + std::to_string(k + 1), "m", {}});
    ch.push_back({"theta_" + std::to_string(k + 1), "rad", {th[k], th[k] + 0.5}});
  }
  for (int n = 0; n < 2; ++n) {
    double px = n * 1.0, py = 0;
    for (int k = 0; k < 3; ++k) {
      const double a = th[k] + 0.5 * n, qx = px + dl * std::cos(a), qy = py + dl * std::sin(a);
      ch[3 * k].v.push_back(0.5 * (px + qx));
      ch[3 * k + 1].v.push_back(0.5 * (py + qy));
      px = qx, py = qy;
    }
  }
  const RunData r = synthetic_run("w", "swim", {0, 0.125}, ch);
  const auto dir = temp_dir("vtk");
  FieldViolations v;
  auto out = write_vtk(r, dir.string(), "beam", 1, v);
  ASSERT_TRUE(out) << v.list().front().description;
  ASSERT_EQ(out->files.size(), 2u);
  const std::string script = dir.string() + "/read.py";
  {
    std::FILE* f = std::fopen(script.c_str(), "w");
    std::fputs(
        "import sys, xml.etree.ElementTree as ET\n"
        "c = ET.parse(sys.argv[1]).getroot()\n"
        "for ds in c.iter('DataSet'):\n"
        "  print('time', repr(float(ds.get('timestep'))))\n"
        "  p = ET.parse(sys.argv[2] + '/' + ds.get('file')).getroot()\n"
        "  for a in p.iter('DataArray'):\n"
        "    if a.get('type') == 'Float64':\n"
        "      print(a.get('Name'), ' '.join(repr(float(x)) for x in a.text.split()))\n",
        f);
    std::fclose(f);
  }
  const std::string text = run_command(std::string(FSDYN_PYTHON) + " " + script + " " + out->pvd + " " + dir.string());
  std::istringstream in(text);
  std::string line;
  int n = -1;
  int checked = 0;
  while (std::getline(in, line)) {
    std::istringstream ls(line);
    std::string name;
    ls >> name;
    std::vector<double> x;
    for (std::string tok; ls >> tok;) x.push_back(std::strtod(tok.c_str(), nullptr));
    if (name == "time") {
      ++n;
      EXPECT_EQ(x.at(0), r.channels[0].t[n]);
    } else if (name == "theta") {
      ASSERT_EQ(x.size(), 3u);
      for (int k = 0; k < 3; ++k) EXPECT_EQ(x[k], r.find("theta_" + std::to_string(k + 1))->v[n]);  // exact
      ++checked;
    } else if (name == "Points") {
      ASSERT_EQ(x.size(), 18u);  // 3 elements x 2 ends x 3 coordinates
      // Element ends against the joints of the independent construction (rounding only).
      double px = n * 1.0, py = 0;
      for (int k = 0; k < 3; ++k) {
        EXPECT_NEAR(x[6 * k], px, 1e-15);
        EXPECT_NEAR(x[6 * k + 1], py, 1e-15);
        px += dl * std::cos(th[k] + 0.5 * n), py += dl * std::sin(th[k] + 0.5 * n);
        EXPECT_NEAR(x[6 * k + 3], px, 1e-15);
        EXPECT_NEAR(x[6 * k + 4], py, 1e-15);
      }
      ++checked;
    } else if (name == "d1") {
      for (int k = 0; k < 3; ++k) EXPECT_EQ(x.at(3 * k), std::cos(r.find("theta_" + std::to_string(k + 1))->v[n]));
      ++checked;
    }
  }
  EXPECT_EQ(n, 1);
  EXPECT_EQ(checked, 6);
  FieldViolations w;
  RunData rig = awkward_run();
  EXPECT_FALSE(write_vtk(rig, dir.string(), "x", 0, w));
  ASSERT_EQ(w.list().size(), 2u);
  EXPECT_EQ(w.list()[0].field, "stride");
  EXPECT_EQ(w.list()[1].field, "format");
  std::filesystem::remove_all(dir);
}

// A 2 x 3 sweep (second axis fastest in the store) as ImageData: x fastest in VTK, origin and spacing from
// the stored parameters; read back by xml.etree.
TEST(VtkExport, SweepMapAsImageData) {
  if (std::string(FSDYN_PYTHON).empty()) GTEST_SKIP() << "python3 not found";
  fsdyn::v1::RunSpec spec;
  for (int n : {2, 3}) {
    auto* a = spec.mutable_sweep()->add_axes();
    a->set_parameter(n == 2 ? "spin.rate" : "pendulum.length"), a->set_from(-99), a->set_to(99), a->set_count(n);
  }
  std::vector<double> t, p1, p2, mrp, verdict;
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 3; ++j)
      t.push_back(double(t.size())), p1.push_back(1.5 + i), p2.push_back(0.1 * (j + 1)), mrp.push_back(i / 3.0 + j),
          verdict.push_back(j == 2 ? 2 : 1);
  const RunData r = synthetic_run("s", "sweep", t,
                                  {{"param1", "1", p1}, {"param2", "1", p2}, {"max_real_part", "1/s", mrp}, {"verdict", "1", verdict}},
                                  spec);
  const auto dir = temp_dir("vti");
  FieldViolations v;
  auto out = write_vtk(r, dir.string(), "map", 1, v);
  ASSERT_TRUE(out) << v.list().front().description;
  const std::string text = run_command(std::string(FSDYN_PYTHON) +
                                       " -c \"import sys, xml.etree.ElementTree as ET\n"
                                       "r = ET.parse(sys.argv[1]).getroot().find('ImageData')\n"
                                       "print(r.get('Origin')); print(r.get('Spacing'))\n"
                                       "for a in r.iter('DataArray'): print(a.get('Name'), ' '.join(repr(float(x)) for x in a.text.split()))\" " +
                                       out->files.at(0));
  std::istringstream in(text);
  std::string origin, spacing, line;
  std::getline(in, origin);
  std::getline(in, spacing);
  EXPECT_EQ(origin, "1.5 0.10000000000000001 0");
  double sx = 0, sy = 0;
  ASSERT_EQ(std::sscanf(spacing.c_str(), "%lf %lf", &sx, &sy), 2);
  EXPECT_EQ(sx, 1.0);
  EXPECT_NEAR(sy, 0.1, 1e-15);
  std::getline(in, line);
  std::istringstream ls(line);
  std::string name;
  ls >> name;
  EXPECT_EQ(name, "max_real_part");
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 2; ++i) {
      std::string tok;
      ls >> tok;
      EXPECT_EQ(std::strtod(tok.c_str(), nullptr), mrp[i * 3 + j]) << i << "," << j;  // exact, transposed
    }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace fsdyn::results
