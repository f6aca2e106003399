// Proto converters of the tank messages (jobs/slosh/tank_convert.h): every violation named by its field
// path, all at once; conversions to the solver structs field by field; every example case file of the
// seed (examples/slosh/*.json) parses strictly and validates clean. Reference: the rules stated in
// proto/fsdyn/v1/slosh_tank.proto and docs/slosh_tanks.md ("Validation decisions").
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <google/protobuf/util/json_util.h>

#include "fsdyn/v1/runs.pb.h"
#include "jobs/slosh/tank_convert.h"

namespace fsdyn::jobs::slosh_tank {
namespace {

std::vector<std::string> fields(const FieldViolations& v) {
  std::vector<std::string> out;
  for (const auto& f : v.list()) out.push_back(f.field);
  return out;
}
bool has(const std::vector<std::string>& v, const std::string& f) { return std::find(v.begin(), v.end(), f) != v.end(); }

TEST(TankConvert, SphereAndCylinderViolationsAllAtOnce) {
  fsdyn::v1::SphereTank s;
  s.set_radius(-1);
  s.set_fill_fraction(1.5);
  FieldViolations out;
  auto scoped = out.scoped("sphere");
  validate_sphere(s, scoped);
  const auto f = fields(out);
  EXPECT_TRUE(has(f, "sphere.radius"));
  EXPECT_TRUE(has(f, "sphere.fill_fraction"));
  EXPECT_EQ(f.size(), 2u);

  fsdyn::v1::CylinderTank c;
  c.set_radius(0.05);
  c.set_length(0);  // flat ends need a length
  c.set_fill_fraction(0.5);
  FieldViolations cv;
  validate_cylinder(c, cv);
  EXPECT_TRUE(has(fields(cv), "length"));
  c.set_ends(fsdyn::v1::CylinderTank::HEMISPHERICAL);  // a sphere-like capsule of length 0 is fine
  FieldViolations ok;
  validate_cylinder(c, ok);
  EXPECT_TRUE(ok.empty());
}

TEST(TankConvert, SpinUpAndSensors) {
  fsdyn::v1::SpinUpMotion m;
  m.set_kind(fsdyn::v1::SpinUpMotion::RAMP);
  m.set_final_rpm(60);
  m.set_arm(0.25);
  m.set_ramp_start(1);
  m.set_ramp_duration(0);
  m.mutable_nutation()->set_pitch_amplitude_deg(120);
  FieldViolations out;
  validate_spin_up(m, 0.0741, out);
  EXPECT_TRUE(has(fields(out), "ramp_duration"));
  EXPECT_TRUE(has(fields(out), "nutation.pitch_amplitude_deg"));
  EXPECT_EQ(out.list().size(), 2u);
  const auto s = to_spin_up(m, 9.81);
  EXPECT_EQ(s.kind, fsdyn::slosh::SpinUpSpec::Kind::kRamp);
  EXPECT_EQ(s.arm, 0.25);
  EXPECT_EQ(s.gravity, 9.81);

  google::protobuf::RepeatedPtrField<fsdyn::v1::WallSensor> sensors;
  auto* a = sensors.Add(); a->set_name("inboard"); a->set_azimuth_deg(0);
  auto* b = sensors.Add(); b->set_name("inboard"); b->set_azimuth_deg(360);
  auto* c = sensors.Add(); c->set_name("Bad Name"); c->set_azimuth_deg(90);
  FieldViolations sv;
  validate_wall_sensors(sensors, sv);
  const auto f = fields(sv);
  EXPECT_TRUE(has(f, "[1].name"));
  EXPECT_TRUE(has(f, "[1].azimuth_deg"));
  EXPECT_TRUE(has(f, "[2].name"));
  EXPECT_EQ(f.size(), 3u);
  EXPECT_NEAR(to_wall_sensors(sensors)[2].azimuth_rad, 3.14159265358979 / 2, 1e-12);
}

TEST(TankConvert, SeedCaseFilesParseAndValidate) {
  const std::filesystem::path dir = std::filesystem::path(FSDYN_SLOSH_TANK_SOURCE_ROOT) / "examples" / "slosh";
  int checked = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    if (!(name.starts_with("seed_") || name.starts_with("sphere_") || name.starts_with("cylinder_"))) continue;
    std::ifstream in(entry.path());
    std::stringstream text;
    text << in.rdbuf();
    fsdyn::v1::RunSpec spec;
    ASSERT_TRUE(google::protobuf::util::JsonStringToMessage(text.str(), &spec).ok()) << name;
    const auto& slosh = spec.slosh();
    FieldViolations out;
    double radius = 0;
    if (slosh.has_sphere()) { auto sc = out.scoped("slosh.sphere"); validate_sphere(slosh.sphere(), sc); radius = slosh.sphere().radius(); }
    if (slosh.has_cylinder()) { auto sc = out.scoped("slosh.cylinder"); validate_cylinder(slosh.cylinder(), sc); radius = slosh.cylinder().radius(); }
    auto su = out.scoped("slosh.motion.spin_up");
    validate_spin_up(slosh.motion().spin_up(), radius, su);
    auto ws = out.scoped("slosh.wall_sensors");
    validate_wall_sensors(slosh.wall_sensors(), ws);
    EXPECT_TRUE(out.empty()) << name << ": " << (out.empty() ? "" : out.list()[0].field + " " + out.list()[0].description);
    ++checked;
  }
  EXPECT_GE(checked, 10);
}

}  // namespace
}  // namespace fsdyn::jobs::slosh_tank
