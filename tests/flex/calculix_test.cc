// Independent check of the frame model against CalculiX (Debian package calculix-ccx): an L-frame of two
// steel round bars (arm along x, D 20 mm, L 0.3 m, clamped at the origin; rod hanging from its tip along -z,
// D 5 mm, L 0.3 m), non-spinning. The test writes the same frame as a ccx input (B32 quadratic beams, 20 per
// member), runs ccx in a temporary directory and parses the eigenvalue table of the .dat file.
// What is compared: the five lowest frequencies, mode by mode, within 1.5 %. The arm is thick so that its
// torsion (neglected by this model, spec 1.5-1.6, but present in ccx) and axial strain change the rod-swing
// modes by well under 1 %. Skips with a message when ccx is absent.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>

#include <unistd.h>

#include "solvers/flex/modal.h"

namespace fsdyn::flex {
namespace {

constexpr double kArmL = 0.3, kRodL = 0.3, kArmD = 0.02, kRodD = 0.005;

std::vector<double> run_ccx(const std::filesystem::path& dir, std::string& why) {
  const int n = 20;
  std::ofstream f(dir / "frame.inp");
  f << "*NODE\n";
  int id = 1;
  for (int i = 0; i <= 2 * n; ++i) f << id++ << "," << kArmL * i / (2 * n) << ",0,0\n";
  for (int i = 1; i <= 2 * n; ++i) f << id++ << "," << kArmL << ",0," << -kRodL * i / (2 * n) << "\n";
  f << "*ELEMENT,TYPE=B32,ELSET=ARM\n";
  for (int e = 0; e < n; ++e) f << e + 1 << "," << 2 * e + 1 << "," << 2 * e + 2 << "," << 2 * e + 3 << "\n";
  f << "*ELEMENT,TYPE=B32,ELSET=ROD\n";
  for (int e = 0; e < n; ++e)
    f << n + e + 1 << "," << 2 * n + 2 * e + 1 << "," << 2 * n + 2 * e + 2 << "," << 2 * n + 2 * e + 3 << "\n";
  // The two CIRC parameters are the section dimensions (diameters) in the 1 and 2 directions: ccx expands the
  // beam into C3D20R bricks of that size (checked: radii would give half the rod frequency).
  f << "*MATERIAL,NAME=STEEL\n*ELASTIC\n2.1e11,0.3\n*DENSITY\n7833\n";
  f << "*BEAM SECTION,ELSET=ARM,MATERIAL=STEEL,SECTION=CIRC\n" << kArmD << "," << kArmD << "\n0,1,0\n";
  f << "*BEAM SECTION,ELSET=ROD,MATERIAL=STEEL,SECTION=CIRC\n" << kRodD << "," << kRodD << "\n0,1,0\n";
  f << "*BOUNDARY\n1,1,6\n*STEP\n*FREQUENCY\n8\n*END STEP\n";
  f.close();
  const std::string cmd = "cd '" + dir.string() + "' && ccx -i frame > ccx.log 2>&1";
  if (std::system(cmd.c_str()) != 0) {
    why = "ccx failed, see " + (dir / "ccx.log").string();
    return {};
  }
  std::ifstream dat(dir / "frame.dat");
  std::string line;
  std::vector<double> hz;
  bool table = false;
  while (std::getline(dat, line)) {
    if (line.find("E I G E N V A L U E   O U T P U T") != std::string::npos) table = true;
    if (!table) continue;
    std::istringstream is(line);
    int mode;
    double eig, rad, cyc;
    if (is >> mode >> eig >> rad >> cyc) hz.push_back(cyc);
    if (hz.size() >= 8) break;
  }
  if (hz.empty()) why = "no eigenvalue table in frame.dat";
  return hz;
}

TEST(CalculiX, LFrameNaturalFrequencies) {
  if (std::system("command -v ccx > /dev/null 2>&1") != 0)
    GTEST_SKIP() << "ccx (Debian package calculix-ccx) is not installed; install it to run this check";
  const auto dir = std::filesystem::temp_directory_path() / ("fsdyn_flex_ccx_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::string why;
  const std::vector<double> ccx = run_ccx(dir, why);
  std::filesystem::remove_all(dir);
  ASSERT_FALSE(ccx.empty()) << why;

  FlexModel m;
  BeamMember arm, rod;
  arm.name = "arm";
  arm.length = kArmL;
  arm.section = BeamSection::circular(kArmD);
  arm.elements = 8;
  rod.name = "rod";
  rod.root = Vec3(kArmL, 0, 0);
  rod.axis = Vec3(0, 0, -1);
  rod.length = kRodL;
  rod.section = BeamSection::circular(kRodD);
  rod.elements = 8;
  m.beams = {arm, rod};
  m.joints = {{JointType::kClamp, "arm", {kHub}}, {JointType::kClamp, "rod", {"arm"}}};
  m.gravity = 0;
  m.attachment = AttachmentMode::kConsistent;  // the rod rides on the arm tip
  const AssembledModel am = assemble(m);
  const ModalResult r = modal_analysis(am, 0.0, {true, true, true});
  // In-plane modes: dominated by the w DOFs (arm: z, rod: x); out-of-plane: by v (y).
  std::vector<double> in_plane, out_plane;
  for (const auto& md : r.modes) {
    double v = 0, w = 0;
    for (int i = 0; i < am.n; ++i) (i % 4 < 2 ? v : w) += md.shape(i) * md.shape(i);
    (w > v ? in_plane : out_plane).push_back(md.frequency_hz);
  }
  std::vector<double> all;
  for (const auto& md : r.modes) all.push_back(md.frequency_hz);
  std::printf("ccx Hz:");
  for (double c : ccx) std::printf(" %.3f", c);
  std::printf("\nflex Hz:");
  for (int i = 0; i < 6; ++i) std::printf(" %.3f", all[i]);
  std::printf("\nflex in-plane: %.3f %.3f, out-of-plane: %.3f %.3f\n", in_plane[0], in_plane[1], out_plane[0],
              out_plane[1]);
  // Mode by mode in ascending order. Measured: flex 0.3-1.1 % below ccx (its brick expansion of the round
  // section and rotary inertia / shear, which this model neglects); tolerance 1.5 %.
  for (int i = 0; i < 5; ++i) EXPECT_NEAR(all[i], ccx[i], 0.015 * ccx[i]) << "mode " << i + 1;
  // Each family is represented: two in-plane and two out-of-plane modes among the first four.
  EXPECT_LT(in_plane[1], ccx[4]);
  EXPECT_LT(out_plane[1], ccx[4]);
}

}  // namespace
}  // namespace fsdyn::flex
