// Integral diagnostics of the sloshing state (docs/reference/sloshing-cfd.md 8.2 item 7), all weighted by the
// cut-cell open volumes so that they hold unchanged for curved tanks.
#include <algorithm>
#include <cmath>

#include "solvers/slosh/slosh_solver.h"

namespace fsdyn::slosh {

double SloshSolver::wall_distance(std::size_t q) const {
  double hmin = grid_.h(0);
  for (int d = 1; d < grid_.dim(); ++d) hmin = std::min(hmin, grid_.h(d));
  return std::max(0.5 * grid_.open(q) * hmin, 0.05 * hmin);
}

Diagnostics SloshSolver::diagnostics() const {
  Diagnostics out;
  const int dim = grid_.dim();
  const double vol = grid_.cell_volume(), rl = params_.liquid.density;
  double v = 0;
  Vec3 first{0, 0, 0};
  std::array<double, 6> second{};  // sums of m x x^T about the origin: xx, yy, zz, xy, xz, yz
  for (int k = 0; k < grid_.n(2); ++k)
    for (int j = 0; j < grid_.n(1); ++j)
      for (int i = 0; i < grid_.n(0); ++i) {
        const std::size_t q = grid_.cell(i, j, k);
        const double lv = c_[q] * grid_.open(q) * vol;
        if (lv == 0) continue;
        v += lv;
        const Vec3 x{grid_.xc(0, i), grid_.xc(1, j), dim == 3 ? grid_.xc(2, k) : 0.0};
        for (int d = 0; d < 3; ++d) first[d] += lv * x[d];
        // Point mass plus the cell's own second moment (h^2 / 12 per direction).
        second[0] += lv * (x[0] * x[0] + grid_.h(0) * grid_.h(0) / 12);
        second[1] += lv * (x[1] * x[1] + grid_.h(1) * grid_.h(1) / 12);
        second[2] += lv * (x[2] * x[2] + (dim == 3 ? grid_.h(2) * grid_.h(2) / 12 : 0.0));
        second[3] += lv * x[0] * x[1];
        second[4] += lv * x[0] * x[2];
        second[5] += lv * x[1] * x[2];
      }
  out.liquid_volume = v;
  out.volume_error = volume0_ > 0 ? (v - volume0_) / volume0_ : 0.0;
  if (v > 0) {
    for (int d = 0; d < 3; ++d) out.mass_centre[d] = first[d] / v;
    const Vec3& m = out.mass_centre;
    // Central second moments S_ab = sum m x_a x_b - M m_a m_b; I = tr(S) 1 - S.
    const double sxx = second[0] - v * m[0] * m[0], syy = second[1] - v * m[1] * m[1], szz = second[2] - v * m[2] * m[2];
    const double sxy = second[3] - v * m[0] * m[1], sxz = second[4] - v * m[0] * m[2], syz = second[5] - v * m[1] * m[2];
    out.inertia = {rl * (syy + szz), rl * (sxx + szz), rl * (sxx + syy), -rl * sxy, -rl * sxz, -rl * syz};
  }
  // Kinetic energy and maximum speed from the face velocities.
  double ke = 0, umax = 0;
  for (int d = 0; d < dim; ++d)
    for (std::size_t f = 0; f < u_[d].size(); ++f) {
      if (!grid_.active_face(d, f)) continue;
      ke += 0.5 * rho_face_[d][f] * u_[d][f] * u_[d][f] * grid_.face_volume(d, f);
      umax = std::max(umax, std::abs(u_[d][f]));
    }
  out.kinetic_energy = ke;
  out.max_speed = umax;

  // Forces on the container walls: pressure p = p_d - rho Phi at the wall point; viscous shear from the
  // tangential velocity half a cell from a no-slip wall.
  const MotionState ms = motion_at(t_);
  std::vector<double> ucell[3];
  for (int d = 0; d < dim; ++d) ucell[d] = cell_velocity(d);
  auto add = [&](Vec3& f, Vec3& mo, const Vec3& x, const Vec3& force) {
    for (int d = 0; d < 3; ++d) f[d] += force[d];
    const Vec3 r = cross(x, force);
    for (int d = 0; d < 3; ++d) mo[d] += r[d];
  };
  for (int e = 0; e < dim; ++e) {
    const double area = grid_.face_area(e);
    for (int side = 0; side < 2; ++side) {
      const Wall& wall = params_.walls[2 * e + side];
      for (int k = 0; k < grid_.n(2); ++k)
        for (int j = 0; j < grid_.n(1); ++j)
          for (int i = 0; i < grid_.n(0); ++i) {
            int id[3] = {i, j, k};
            if (id[e] != (side == 0 ? 0 : grid_.n(e) - 1)) continue;
            const std::size_t q = grid_.cell(i, j, k);
            const double o = grid_.open(q);
            if (o <= 0) continue;
            Vec3 x{grid_.xc(0, i), grid_.xc(1, j), dim == 3 ? grid_.xc(2, k) : 0.0};
            x[e] = side == 0 ? grid_.xf(e, 0) : grid_.xf(e, grid_.n(e));
            const double p = p_[q] - cell_density(q) * body_potential(ms, x, phi_ref_);
            Vec3 fp{0, 0, 0};
            fp[e] = (side == 0 ? -1.0 : 1.0) * p * area * o;
            add(out.pressure_force, out.pressure_moment, x, fp);
            if (!wall.no_slip) continue;
            Vec3 fv{0, 0, 0};
            for (int d = 0; d < dim; ++d) {
              if (d == e) continue;
              fv[d] = cell_viscosity(q) * area * o * (ucell[d][q] - wall.velocity[d]) / (0.5 * grid_.h(e));
            }
            add(out.viscous_force, out.viscous_moment, x, fv);
          }
    }
  }
  // Cut walls inside the grid (curved tanks): pressure on the wall area along its outward normal.
  const auto& geo = grid_.geometry();
  if (!geo.wall_area.empty())
    for (int k = 0; k < grid_.n(2); ++k)
      for (int j = 0; j < grid_.n(1); ++j)
        for (int i = 0; i < grid_.n(0); ++i) {
          const std::size_t q = grid_.cell(i, j, k);
          if (q >= geo.wall_area.size() || geo.wall_area[q] <= 0) continue;
          const Vec3 x{grid_.xc(0, i), grid_.xc(1, j), dim == 3 ? grid_.xc(2, k) : 0.0};
          const double p = p_[q] - cell_density(q) * body_potential(ms, x, phi_ref_);
          Vec3 fp;
          for (int d = 0; d < 3; ++d) fp[d] = p * geo.wall_area[q] * geo.wall_normal[q][d];
          add(out.pressure_force, out.pressure_moment, x, fp);
          // No-slip shear of the embedded wall (as in viscosity.cc): mu A_w v / d on the container.
          Vec3 fv{0, 0, 0};
          const double un = dot({ucell[0][q], ucell[1][q], dim == 3 ? ucell[2][q] : 0.0}, geo.wall_normal[q]);
          for (int d = 0; d < dim; ++d)
            fv[d] = cell_viscosity(q) * geo.wall_area[q] * (ucell[d][q] - un * geo.wall_normal[q][d]) / wall_distance(q);
          add(out.viscous_force, out.viscous_moment, x, fv);
        }
  return out;
}

double SloshSolver::surface_height(double x, double y) const {
  const int vd = vertical_;
  // Column liquid depth at the horizontal cell (i, j3); bilinear interpolation between column centres.
  auto column = [&](int i, int jh) {
    double depth = 0;
    for (int m = 0; m < grid_.n(vd); ++m) {
      const std::size_t q = vd == 1 ? grid_.cell(i, m, 0) : grid_.cell(i, jh, m);
      depth += c_[q] * grid_.open(q) * grid_.h(vd);
    }
    return depth;
  };
  auto locate = [&](int d, double s, int& i0, double& w) {
    const double f = (s - grid_.origin(d)) / grid_.h(d) - 0.5;
    i0 = std::clamp(int(std::floor(f)), 0, std::max(grid_.n(d) - 2, 0));
    w = grid_.n(d) > 1 ? std::clamp(f - i0, 0.0, 1.0) : 0.0;
  };
  int i0;
  double wx;
  locate(0, x, i0, wx);
  const int i1 = std::min(i0 + 1, grid_.n(0) - 1);
  double depth;
  if (vd == 1) {
    depth = (1 - wx) * column(i0, 0) + wx * column(i1, 0);
  } else {
    int j0;
    double wy;
    locate(1, y, j0, wy);
    const int j1 = std::min(j0 + 1, grid_.n(1) - 1);
    depth = (1 - wx) * ((1 - wy) * column(i0, j0) + wy * column(i0, j1)) +
            wx * ((1 - wy) * column(i1, j0) + wy * column(i1, j1));
  }
  return grid_.origin(vd) + depth;
}

}  // namespace fsdyn::slosh
