// CutCellGeometry describes a container's walls embedded in the Cartesian grid of the sloshing solver
// (docs/reference/sloshing-cfd.md section 8.2; the cut-cell finite-volume method of embedded boundaries, as in
// Basilisk's embed.h): for every cell the fraction of its volume that lies inside the container, and for
// every face the fraction of its area that is open to flow. A box container that fills the grid has all
// fractions 1. The flow solver weights volumes by cell_open and fluxes by the face apertures, so that mass
// and volume are conserved exactly in a curved tank.
//
// Index order (shared by solver and geometry): cell (i, j, k), 0 <= i < nx, j < ny, k < nz, at
// i + nx * (j + ny * k). The x-face (i, j, k) is the face at x = x0 + i*dx of cell (i, j, k), 0 <= i <= nx,
// stored at i + (nx + 1) * (j + ny * k); y- and z-faces likewise with (ny + 1) and (nz + 1). In 2D runs nz = 1
// and the z apertures are unused.
#pragma once

#include <array>
#include <cstddef>
#include <vector>

namespace fsdyn::slosh {

// The grid box: cell counts, spacing (m) and the position of the lower corner (m), in the container frame.
struct GridBox {
  int nx = 1, ny = 1, nz = 1;
  double dx = 1, dy = 1, dz = 1;
  std::array<double, 3> origin{0, 0, 0};

  std::size_t cell_count() const { return std::size_t(nx) * ny * nz; }
  std::size_t cell_index(int i, int j, int k) const { return std::size_t(i) + std::size_t(nx) * (j + std::size_t(ny) * k); }
  std::size_t x_face_index(int i, int j, int k) const { return std::size_t(i) + std::size_t(nx + 1) * (j + std::size_t(ny) * k); }
  std::size_t y_face_index(int i, int j, int k) const { return std::size_t(i) + std::size_t(nx) * (j + std::size_t(ny + 1) * k); }
  std::size_t z_face_index(int i, int j, int k) const { return std::size_t(i) + std::size_t(nx) * (j + std::size_t(ny) * k); }
};

struct CutCellGeometry {
  GridBox box;
  std::vector<double> cell_open;      // [cell_count], volume fraction inside the container, in [0, 1]
  std::vector<double> x_aperture;     // [(nx+1) ny nz], open fraction of each x-face, in [0, 1]
  std::vector<double> y_aperture;     // [nx (ny+1) nz]
  std::vector<double> z_aperture;     // [nx ny (nz+1)]
  // Optional wall data per cut cell (cell_open > 0 with a wall inside it or on a closed face): outward unit
  // normal of the wall (pointing out of the liquid region, into the solid) and wall area in the cell (m^2).
  // Empty for a box that fills the grid. When present (build_cut_cells in cut_cell_builder.h) both are
  // indexed like cells, [cell_count], and are zero for cells that touch no wall.
  std::vector<std::array<double, 3>> wall_normal;
  std::vector<double> wall_area;
};

}  // namespace fsdyn::slosh
