// VTK XML export (issue 9, Build 4): a ParaView-readable series, one file per sample plus a .pvd collection
// (https://docs.vtk.org/en/latest/design_documents/VTKFileFormats.html, "XML File Formats"), ASCII with 17
// significant digits so values read back exactly. Per kind:
//   swim   beam shapes: PolyData (.vtp) per sample; points are the element ends (2 per element, head first),
//          one line cell per element with cell data theta (rad), d1 and d2 (the element's tangent and normal
//          directors); element length from beam_shapes.h element_length().
//   slosh  free-surface profiles on the probe row: PolyData per sample, one polyline through (x_p, h_p, 0)
//          with point data height (m). The solver's own field files (.vti/.pvd of volume fraction, pressure,
//          velocity) stay in the server's artifact folder; they are not in the store.
//   sweep  the stability map: one ImageData (.vti), point data max_real_part (1/s) and verdict, on the sweep
//          grid (origin = axes' from, spacing = their steps).
//   other kinds have no fields or shapes: a violation says so (export hdf5 or csv instead).
// stride > 1 keeps every stride-th sample (and the last).
//
// Thread safety: writes files; distinct directories may be written concurrently.
#pragma once

#include <string>
#include <vector>

#include "results/run_data.h"

namespace fsdyn::results {

struct VtkExport {
  std::string pvd;                 // path of the collection
  std::vector<std::string> files;  // data files, in time order
};

// Writes into `dir` (created if needed) files named <stem>_<k>.vtp|vti and <stem>.pvd. Violations: kind
// without VTK data ("format"), stride < 1 ("stride"), I/O errors ("output").
std::optional<VtkExport> write_vtk(const RunData& run, const std::string& dir, const std::string& stem, int stride,
                                   FieldViolations& v);

}  // namespace fsdyn::results
