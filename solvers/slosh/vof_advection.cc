// Geometric VOF advection (docs/reference/sloshing-cfd.md 8.2 item 3): PLIC reconstruction with Youngs normals
// and direction-split flux polygons, made conservative by Weymouth & Yue (2010): each 1D sweep adds
// c_c dt d(u_d)/dx_d with c_c = H(c^n - 1/2) frozen over the step, so the sweeps sum to c_c div(u) = 0.
//
// Cut cells (issues 5 and 6). c is the fraction of a cell's open volume o V. The split
// sweeps with plain clipping lost up to 1.5e-3 of the liquid where the surface crosses cut cells (R-I1):
// the 1D divergence of a cut cell is not bounded by the sweep's Courant number (a small cell with a full
// face can receive or lose several times its open volume in one sweep), so c left [0, 1] by far. Two
// things keep the liquid volume exact there:
//  1. A cut donor never gives more liquid, nor more gas, than its open volume holds: a face's flux volume
//     Q = a U dt A is split into liquid F and gas Q - F with F <= w c o V and Q - F <= w (1 - c) o V, w the
//     face's share of the donor's outflow in this sweep. (In a full cell the PLIC sub-box already obeys
//     this for sweep Courant numbers <= 1/2, so boxes are unchanged.)
//  2. What still falls outside [0, 1] (a receiver with less room than its inflow) is not clipped away but
//     moved to connected neighbours (open faces), interface cells first, proportional to their room
//     (excess liquid) or content (missing liquid), up to kRings face rings: the flux-redistribution idea of
//     cut-cell methods (Colella et al., J. Comput. Phys. 211, 2006). Only a remainder that finds no room
//     there is clipped and returned.
// The volume then changes per step by sum over cells of c_c div(u) dt, the projection residual in the
// liquid (R-I1 at 8 cells per radius: at most 2.2e-12 of the volume per step, 1e-11 over 0.6 s), and by
// round-off. Measurements and the rejected variants: tests/slosh/tank/vof_cut_cell_conservation_test.cc.
#include <algorithm>
#include <cmath>
#include <vector>

#include "solvers/slosh/grid_loops.h"
#include "solvers/slosh/plic.h"
#include "solvers/slosh/slosh_solver.h"

namespace fsdyn::slosh {
namespace {
constexpr double kPure = 1e-12;  // |c| or |1 - c| below this: a pure cell, no reconstruction
constexpr int kRings = 3;        // face rings searched for room when redistributing an excess

// Moves the excess volume e (m^3; > 0: liquid above the open volume, < 0: missing liquid) of cell q, whose c
// is already clamped to [0, 1], into connected neighbours. Returns what found no room. The vectors are work
// buffers, reused between calls.
double redistribute(const FlowGrid& g, std::vector<double>& c, std::size_t q, double e,
                    std::vector<std::size_t>& ring, std::vector<std::size_t>& next, std::vector<std::size_t>& seen,
                    std::vector<std::size_t>& fresh) {
  const int dim = g.dim();
  const int nx = g.n(0), ny = g.n(1);
  const double vol = g.cell_volume();
  ring.assign(1, q);
  seen.assign(1, q);
  auto capacity = [&](std::size_t n) {
    const double room = e > 0 ? 1 - c[n] : c[n];
    return std::max(room, 0.0) * g.open(n) * vol;
  };
  for (int r = 0; r < kRings && e != 0; ++r) {
    next.clear();
    for (std::size_t p : ring) {
      const int i = int(p % nx), j = int((p / nx) % ny), k = int(p / (std::size_t(nx) * ny));
      const int id[3] = {i, j, k};
      for (int d = 0; d < dim; ++d) {
        const std::size_t flo = g.face(d, i, j, k), fhi = flo + g.face_stride(d, d);
        const std::size_t cs = g.cell_stride(d);
        if (id[d] > 0 && g.aperture(d, flo) > 0 && g.open(p - cs) > 0) next.push_back(p - cs);
        if (id[d] + 1 < g.n(d) && g.aperture(d, fhi) > 0 && g.open(p + cs) > 0) next.push_back(p + cs);
      }
    }
    std::sort(next.begin(), next.end());
    next.erase(std::unique(next.begin(), next.end()), next.end());
    fresh.clear();
    for (std::size_t n : next)
      if (std::find(seen.begin(), seen.end(), n) == seen.end()) fresh.push_back(n);
    seen.insert(seen.end(), fresh.begin(), fresh.end());
    // Interface cells of the ring first (no new flotsam), then any cell of the ring.
    for (int pass = 0; pass < 2 && e != 0; ++pass) {
      double total = 0;
      for (std::size_t n : fresh)
        if (pass == 1 || (c[n] > kPure && c[n] < 1 - kPure)) total += capacity(n);
      if (total <= 0) continue;
      const double take = std::min(std::abs(e), total), share = take / total;
      for (std::size_t n : fresh) {
        if (pass == 0 && !(c[n] > kPure && c[n] < 1 - kPure)) continue;
        const double dv = share * capacity(n);
        c[n] = std::clamp(c[n] + (e > 0 ? dv : -dv) / (g.open(n) * vol), 0.0, 1.0);
      }
      e = e > 0 ? e - take : e + take;
      if (std::abs(e) <= 1e-300) e = 0;
    }
    ring.swap(fresh);
  }
  return std::abs(e);
}

}  // namespace

Vec3 youngs_normal(const FlowGrid& g, const std::vector<double>& c, int i, int j, int k) {
  const int nx = g.n(0), ny = g.n(1), nz = g.n(2);
  const std::size_t centre = g.cell(i, j, k);
  auto val = [&](int a, int b, int cc) {
    if (a < 0 || a >= nx || b < 0 || b >= ny || cc < 0 || cc >= nz) return c[centre];
    const std::size_t q = g.cell(a, b, cc);
    return g.open(q) > 0 ? c[q] : c[centre];
  };
  Vec3 m{0, 0, 0};
  if (g.dim() == 2) {
    // 3x3 Youngs stencil: weights 1-2-1 across the difference direction.
    for (int s = -1; s <= 1; ++s) {
      const double w = s == 0 ? 2.0 : 1.0;
      m[0] -= w * (val(i + 1, j + s, k) - val(i - 1, j + s, k));
      m[1] -= w * (val(i + s, j + 1, k) - val(i + s, j - 1, k));
    }
  } else {
    for (int s = -1; s <= 1; ++s)
      for (int q = -1; q <= 1; ++q) {
        const double w = (s == 0 ? 2.0 : 1.0) * (q == 0 ? 2.0 : 1.0);
        m[0] -= w * (val(i + 1, j + s, k + q) - val(i - 1, j + s, k + q));
        m[1] -= w * (val(i + s, j + 1, k + q) - val(i + s, j - 1, k + q));
        m[2] -= w * (val(i + s, j + q, k + 1) - val(i + s, j + q, k - 1));
      }
  }
  return m;
}

namespace {

// The PLIC planes of the interface cells: normal (cell units, |m|_1 = 1, zero when undefined) and the plane
// constant alpha of plic.h.
struct Reconstruction {
  std::vector<Vec3> normal;
  std::vector<double> alpha;
};

void reconstruct_interfaces(const FlowGrid& g, const std::vector<double>& c, Reconstruction& rec) {
  const int dim = g.dim();
  for_each_cell(g, [&](int i, int j, int k, std::size_t q) {
    if (c[q] <= kPure || c[q] >= 1 - kPure) return;
    Vec3 m = youngs_normal(g, c, i, j, k);
    const double s = std::abs(m[0]) + std::abs(m[1]) + std::abs(m[2]);
    if (s < 1e-12) { rec.normal[q] = {0, 0, 0}; return; }
    // Cell-unit normal scaled to physical aspect: m . x in cell units with x_d in [0, 1].
    for (int e = 0; e < 3; ++e) m[e] = m[e] / g.h(e) * g.h(e);
    for (double& x : m) x /= s;
    rec.normal[q] = m;
    rec.alpha[q] = plic_alpha(m, c[q], dim);
  });
}

// Liquid volume (m^3, signed) through each active d-face in this sweep: the PLIC sub-box of the donor that
// leaves in dt, bounded in cut donors by what the donor holds (item 1 of the file comment).
void sweep_fluxes(const FlowGrid& g, const std::vector<double>& c, const std::vector<double>& ud, int d, double dt,
                  const Reconstruction& rec, std::vector<double>& flux) {
  const int dim = g.dim();
  const double hd = g.h(d), area = g.face_area(d), vol = g.cell_volume();
  const std::size_t fs = g.face_stride(d, d), cs = g.cell_stride(d);
  for_each_face(g, d, [&](int i, int j, int k, std::size_t f) {
    flux[f] = 0;
    if (!g.active_face(d, f)) return;
    const double U = ud[f];
    if (U == 0) return;
    const std::size_t hi = g.cell(i, j, k), lo = hi - cs;
    const std::size_t donor = U > 0 ? lo : hi;
    const double s = std::min(std::abs(U) * dt / hd, 1.0);
    const double cd = c[donor];
    double frac;
    if (cd <= kPure) frac = 0;
    else if (cd >= 1 - kPure) frac = 1;
    else {
      const Vec3& m = rec.normal[donor];
      if (m[0] == 0 && m[1] == 0 && m[2] == 0) frac = cd;
      else frac = U > 0 ? plic_sub_volume(m, rec.alpha[donor], dim, d, 1 - s, 1)
                        : plic_sub_volume(m, rec.alpha[donor], dim, d, 0, s);
    }
    const double Q = g.aperture(d, f) * U * dt * area;  // signed flux volume
    double F = Q * frac;
    const double od = g.open(donor);
    if (od < 1) {
      // Item 1: the donor's liquid and gas bound its liquid outflow, shared between its outflow faces.
      const std::size_t dlo = U > 0 ? f - fs : f, dhi = U > 0 ? f : f + fs;  // donor's two d-faces
      const double out_lo = std::max(-g.aperture(d, dlo) * ud[dlo], 0.0);
      const double out_hi = std::max(g.aperture(d, dhi) * ud[dhi], 0.0);
      const double aq = std::abs(Q), w = aq / ((out_lo + out_hi) * dt * area);
      const double liquid = w * cd * od * vol, gas = w * (1 - cd) * od * vol;
      double af = std::abs(F);
      if (aq > liquid + gas) af = aq * cd;  // more than the cell leaves: the mixture flows out
      else af = std::clamp(af, aq - gas, liquid);
      F = std::copysign(af, Q);
    }
    flux[f] = F;
  });
}

// Conservative update of one sweep with the Weymouth-Yue divergence term (indicator cc); c is clamped to
// [0, 1] and what fell outside is left in excess (item 2). Returns whether any cell has an excess.
bool sweep_update(const FlowGrid& g, std::vector<double>& c, const std::vector<double>& ud, int d, double dt,
                  const std::vector<unsigned char>& cc, const std::vector<double>& flux, std::vector<double>& excess) {
  const double area = g.face_area(d), vol = g.cell_volume();
  const std::size_t fs = g.face_stride(d, d);
  std::vector<unsigned char> clipped(g.n(1) * std::size_t(g.n(2)), 0);  // per row: no reduction needed
  for_each_cell(g, [&](int i, int j, int k, std::size_t q) {
    const double o = g.open(q);
    if (o <= 0) return;
    const std::size_t flo = g.face(d, i, j, k), fhi = flo + fs;
    const double div = (g.aperture(d, fhi) * ud[fhi] - g.aperture(d, flo) * ud[flo]) * dt * area;
    const double v = c[q] * o * vol - (flux[fhi] - flux[flo]) + cc[q] * div;
    const double cn = v / (o * vol);
    if (cn < 0 || cn > 1) {
      const double cl = std::clamp(cn, 0.0, 1.0);
      excess[q] = v - cl * o * vol;
      c[q] = cl;
      clipped[j + std::size_t(g.n(1)) * k] = 1;
    } else {
      c[q] = cn;
    }
  });
  return std::find(clipped.begin(), clipped.end(), 1) != clipped.end();
}

}  // namespace

double advect_volume_fraction(const FlowGrid& g, std::vector<double>& c, const std::array<std::vector<double>, 3>& u,
                              double dt, int sweep_offset) {
  const int dim = g.dim();
  const std::size_t ncell = g.cell_count();
  std::vector<unsigned char> cc(ncell);  // Weymouth-Yue indicator H(c^n - 1/2), frozen over the step
  for_each_index(ncell, [&](std::size_t q) { cc[q] = c[q] > 0.5 ? 1 : 0; });
  Reconstruction rec{std::vector<Vec3>(ncell), std::vector<double>(ncell)};
  std::vector<double> excess(ncell, 0.0), flux;
  std::vector<std::size_t> ring, next, seen, fresh;  // work buffers of redistribute()
  double clipped = 0;
  for (int sweep = 0; sweep < dim; ++sweep) {
    const int d = (sweep + sweep_offset) % dim;
    reconstruct_interfaces(g, c, rec);
    flux.resize(g.face_count(d));
    sweep_fluxes(g, c, u[d], d, dt, rec, flux);
    if (!sweep_update(g, c, u[d], d, dt, cc, flux, excess)) continue;
    // Item 2, serial and in cell order (deterministic): rare, a few cells per sweep.
    for (std::size_t q = 0; q < ncell; ++q) {
      if (excess[q] == 0) continue;
      clipped += redistribute(g, c, q, excess[q], ring, next, seen, fresh);
      excess[q] = 0;
    }
  }
  return clipped;
}

}  // namespace fsdyn::slosh
