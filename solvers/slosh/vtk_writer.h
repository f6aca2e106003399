// VTK output of the sloshing fields: one XML ImageData file (.vti) per snapshot with cell data
// volume_fraction, pressure and velocity, and a ParaView collection (.pvd) listing the snapshots with their
// times (VTK file formats, Kitware, "VTK XML formats"). ASCII, so the files diff and load anywhere.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "solvers/slosh/flow_grid.h"

namespace fsdyn::slosh {

struct CellFieldSet {
  const std::vector<double>* volume_fraction = nullptr;
  const std::vector<double>* pressure = nullptr;
  const std::vector<double>* velocity[3] = {nullptr, nullptr, nullptr};
};

// Writes `path` (a .vti file). Returns false when the file cannot be written.
bool write_vti(const std::string& path, const FlowGrid& grid, const CellFieldSet& fields);

// Writes the .pvd collection of (time, file name relative to the .pvd) entries.
bool write_pvd(const std::string& path, const std::vector<std::pair<double, std::string>>& entries);

}  // namespace fsdyn::slosh
