// Parameter sets shared by the sloshing tests: the rectangular tank of spec 6.3 / 7.2 (A8, A9), the dam
// break of spec 7.3 (B4, column a x 2a in a 4a x 4a box) and the lid-driven cavity (B1).
#pragma once

#include "solvers/slosh/slosh_params.h"

namespace fsdyn::slosh::testing {

// Water/air tank of length L, height H, filled to depth h, on nx x ny cells over [0, L] x [0, H].
inline SloshParams water_tank(double L, double H, double h, int nx, int ny) {
  SloshParams p;
  p.box.nx = nx;
  p.box.ny = ny;
  p.box.nz = 1;
  p.box.dx = L / nx;
  p.box.dy = H / ny;
  p.box.dz = 1;
  p.liquid = {998, 1.0e-3};
  p.gas = {1.2, 1.8e-5};
  p.fill.kind = Fill::Kind::kLevel;
  p.fill.level = h;
  p.motion.gravity = {0, -9.81, 0};
  p.threads = 1;  // tests share 2 cores with other tests; threading is measured in bench/slosh
  return p;
}

// Unit lid-driven cavity at Reynolds number re (lid speed 1, rho 1), single phase.
inline SloshParams cavity(int n, double re) {
  SloshParams p;
  p.box.nx = p.box.ny = n;
  p.box.nz = 1;
  p.box.dx = p.box.dy = 1.0 / n;
  p.box.dz = 1;
  p.liquid = {1, 1 / re};
  p.gas = {1, 1 / re};
  p.fill.kind = Fill::Kind::kFull;
  p.motion.gravity = {0, 0, 0};
  p.walls[3].velocity = {1, 0, 0};  // y+ lid
  p.max_dt = 1;
  p.threads = 1;
  return p;
}

// Dam break: column a wide, 2a high, at the left of a 4a x 4a box, water/air, n x n cells.
inline SloshParams dam_break(double a, int n) {
  SloshParams p = water_tank(4 * a, 4 * a, a, n, n);
  p.fill.kind = Fill::Kind::kBlocks;
  p.fill.blocks = {LiquidBlock{{0, 0, -1}, {a, 2 * a, 1}}};
  return p;
}

}  // namespace fsdyn::slosh::testing
