// FlowGrid is the staggered (MAC) grid of the sloshing solver: cell-centred volume fraction and pressure,
// face-normal velocities, and the container's cut-cell geometry (solvers/slosh/geometry/cut_cells.h) that
// weights every volume and flux (docs/reference/sloshing-cfd.md 8.2 items 2 and 6).
//
// Index order follows GridBox: cell (i, j, k) at i + nx (j + ny k); the d-faces of component d live on a
// grid with n_d + 1 points along d. A 2D run has nz = 1 and no z-velocity; its depth dz only scales volumes.
// Faces on the grid boundary are walls (zero normal velocity) whatever their aperture says.
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include "solvers/slosh/geometry/cut_cells.h"

namespace fsdyn::slosh {

class FlowGrid {
 public:
  // REQUIRES: geometry arrays sized as documented in cut_cells.h.
  explicit FlowGrid(CutCellGeometry geometry);

  const CutCellGeometry& geometry() const { return geo_; }
  int dim() const { return n_[2] > 1 ? 3 : 2; }
  int n(int d) const { return n_[d]; }
  double h(int d) const { return h_[d]; }
  double origin(int d) const { return geo_.box.origin[d]; }
  double cell_volume() const { return h_[0] * h_[1] * h_[2]; }
  // Area of a full face normal to d.
  double face_area(int d) const { return cell_volume() / h_[d]; }
  std::size_t cell_count() const { return std::size_t(n_[0]) * n_[1] * n_[2]; }

  std::size_t cell(int i, int j, int k) const { return std::size_t(i) + std::size_t(n_[0]) * (j + std::size_t(n_[1]) * k); }
  // Point counts of the face grid of component d along e.
  int fn(int d, int e) const { return n_[e] + (d == e ? 1 : 0); }
  std::size_t face_count(int d) const { return std::size_t(fn(d, 0)) * fn(d, 1) * fn(d, 2); }
  std::size_t face(int d, int i, int j, int k) const {
    return std::size_t(i) + std::size_t(fn(d, 0)) * (j + std::size_t(fn(d, 1)) * k);
  }
  // Strides of a cell index and of a d-face index along e.
  std::size_t cell_stride(int e) const { return e == 0 ? 1 : e == 1 ? std::size_t(n_[0]) : std::size_t(n_[0]) * n_[1]; }
  std::size_t face_stride(int d, int e) const {
    return e == 0 ? 1 : e == 1 ? std::size_t(fn(d, 0)) : std::size_t(fn(d, 0)) * fn(d, 1);
  }

  // Cell-centre and face-centre coordinates (container frame, m).
  double xc(int d, int i) const { return geo_.box.origin[d] + (i + 0.5) * h_[d]; }
  double xf(int d, int i) const { return geo_.box.origin[d] + i * h_[d]; }

  double open(std::size_t c) const { return geo_.cell_open[c]; }
  // Aperture of d-face f; zero on the grid boundary (walls).
  double aperture(int d, std::size_t f) const { return aperture_[d][f]; }
  const std::vector<double>& apertures(int d) const { return aperture_[d]; }
  // Open volume of the staggered control volume around d-face f (half of each neighbouring cell).
  double face_volume(int d, std::size_t f) const { return face_volume_[d][f]; }

  // True when the d-face f carries a velocity unknown (interior, aperture > 0, some open volume).
  bool active_face(int d, std::size_t f) const { return active_[d][f] != 0; }

 private:
  CutCellGeometry geo_;
  std::array<int, 3> n_;
  std::array<double, 3> h_;
  std::array<std::vector<double>, 3> aperture_;
  std::array<std::vector<double>, 3> face_volume_;
  std::array<std::vector<unsigned char>, 3> active_;
};

// The geometry of a rectangular box that fills the grid: every cell and face fully open.
CutCellGeometry make_box_geometry(const GridBox& box);

}  // namespace fsdyn::slosh
