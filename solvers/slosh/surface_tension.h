// Surface tension of the sloshing solver (issue 5; docs/reference/sloshing-cfd.md 8.2 item 4): interface
// curvature, the balanced-force continuum surface force at faces and the capillary time-step limit.
//
// Curvature (kappa = div n, n the unit normal pointing out of the liquid: kappa = 1/R for a 2D drop, 2/R for
// a 3D one) is taken, per interface cell, from the first source that works:
//   1. height functions (Cummins, Francois & Kothe, Comput. Struct. 83 (2005) 425; Popinet, J. Comput. Phys.
//      228 (2009) 5838): 3 (2D) or 3 x 3 (3D) columns of 9 cells along the direction of the largest normal
//      component (then the others), each column consistent (full at its liquid end, empty at its gas end);
//      kappa from the second-order differences of the column heights;
//   2. the mean of the height-function curvatures of the neighbouring interface cells (as in Popinet 2009);
//   3. div n of normals at cell vertices of the once-smoothed (1-2-1) volume fraction (Brackbill, Kothe &
//      Zemach, J. Comput. Phys. 100 (1992) 335, with smoothing): first order, the last resort (thin
//      filaments, under-resolved tips).
// Interface cells: 0 < c < 1, and pure cells with a face neighbour of the other phase.
//
// Force: f_f = sigma kappa_f (c_hi - c_lo) / h_d on each active d-face, the same two-point difference as the
// pressure gradient and the potential term Phi grad(rho) (balanced force: Francois et al., J. Comput. Phys.
// 213 (2006) 141), kappa_f the mean of the two cells' curvatures (or the one that has a curvature). With a
// constant kappa the force is the gradient of sigma kappa c and the projection cancels it exactly.
//
// All functions are pure; the loops are OpenMP-parallel.
#pragma once

#include <array>
#include <functional>
#include <vector>

#include "solvers/slosh/flow_grid.h"
#include "solvers/slosh/plic.h"

namespace fsdyn::slosh {

enum class CurvatureSource : unsigned char { kNone, kHeight, kNeighbours, kSmoothedNormal, kPrescribed };

struct CurvatureField {
  std::vector<double> kappa;            // 1/m per cell; 0 where source is kNone
  std::vector<CurvatureSource> source;  // per cell
};

// Curvature of the interface cells of c. With `prescribed` set, kappa = prescribed(cell centre) in every
// interface cell instead (verification: the exact curvature of a known shape); it may be called from several
// threads at once (grid_loops.h).
CurvatureField interface_curvature(const FlowGrid& grid, const std::vector<double>& c,
                                   const std::function<double(const Vec3&)>& prescribed = {});

// Surface-tension force per unit volume (N/m^3) on the faces of each component (size face_count(d); zero
// on inactive faces and for components >= dim).
std::array<std::vector<double>, 3> surface_tension_force(const FlowGrid& grid, const std::vector<double>& c,
                                                         const CurvatureField& curvature, double sigma);

// Capillary time-step limit (Brackbill, Kothe & Zemach 1992): dt < sqrt(rho_mean h^3 / (2 pi sigma)),
// rho_mean = (rho_liquid + rho_gas) / 2, h the smallest spacing; +infinity for sigma = 0.
double capillary_dt(const FlowGrid& grid, double rho_liquid, double rho_gas, double sigma);
// The same limit from the grid spacing alone (validation, before a FlowGrid exists).
double capillary_dt(double h_min, double rho_liquid, double rho_gas, double sigma);

}  // namespace fsdyn::slosh
