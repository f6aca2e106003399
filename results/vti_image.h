// Reading the VTK XML ImageData files (.vti, ASCII Float64 cell data) that the slosh solver writes for its
// fields (solvers/slosh/vtk_writer.cc; the run's summary entry "fields" names the .pvd next to them, in the
// server's artifact folder). Only what that writer produces is read: one Piece, cell data, format="ascii".
//
// Invariants: a read image has nx * ny * nz values per scalar array (x fastest, then y, then z).
// Thread safety: pure functions.
#pragma once

#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "solvers/common/field_violations.h"

namespace fsdyn::results {

struct VtiImage {
  std::array<int, 3> n{0, 0, 0};  // cells per axis (nz = 1 in 2-D)
  std::array<double, 3> origin{0, 0, 0}, spacing{1, 1, 1};
  std::map<std::string, std::vector<double>> cell_data;  // scalar arrays by Name
};

// Violations are named `field` (the file option) and say what is malformed.
std::optional<VtiImage> parse_vti(const std::string& xml, const std::string& field, FieldViolations& v);

}  // namespace fsdyn::results
