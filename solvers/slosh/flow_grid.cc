#include "solvers/slosh/flow_grid.h"

namespace fsdyn::slosh {

FlowGrid::FlowGrid(CutCellGeometry geometry) : geo_(std::move(geometry)) {
  const GridBox& b = geo_.box;
  n_ = {b.nx, b.ny, b.nz};
  h_ = {b.dx, b.dy, b.dz};
  const std::vector<double>* ap[3] = {&geo_.x_aperture, &geo_.y_aperture, &geo_.z_aperture};
  for (int d = 0; d < 3; ++d) {
    const std::size_t nf = face_count(d);
    aperture_[d].assign(nf, 0.0);
    face_volume_[d].assign(nf, 0.0);
    active_[d].assign(nf, 0);
    if (d == 2 && dim() == 2) continue;
    for (int k = 0; k < fn(d, 2); ++k)
      for (int j = 0; j < fn(d, 1); ++j)
        for (int i = 0; i < fn(d, 0); ++i) {
          const int id[3] = {i, j, k};
          const std::size_t f = face(d, i, j, k);
          if (id[d] == 0 || id[d] == n_[d]) continue;  // boundary face: wall
          const double a = ap[d]->empty() ? 1.0 : (*ap[d])[f];
          int lo[3] = {i, j, k};
          lo[d] -= 1;
          const double vo = 0.5 * (geo_.cell_open[cell(lo[0], lo[1], lo[2])] + geo_.cell_open[cell(i, j, k)]);
          aperture_[d][f] = a;
          face_volume_[d][f] = vo * cell_volume();
          active_[d][f] = (a > 0 && vo > 0) ? 1 : 0;
        }
  }
}

CutCellGeometry make_box_geometry(const GridBox& box) {
  CutCellGeometry g;
  g.box = box;
  g.cell_open.assign(box.cell_count(), 1.0);
  g.x_aperture.assign(std::size_t(box.nx + 1) * box.ny * box.nz, 1.0);
  g.y_aperture.assign(std::size_t(box.nx) * (box.ny + 1) * box.nz, 1.0);
  g.z_aperture.assign(std::size_t(box.nx) * box.ny * (box.nz + 1), 1.0);
  return g;
}

}  // namespace fsdyn::slosh
