#include "solvers/swim/panel.h"

#include <cassert>
#include <cmath>
#include <numbers>

namespace fsdyn::swim {

namespace {
constexpr double kInvTwoPi = 0.5 / std::numbers::pi;
std::complex<double> to_c(const Vec2& v) { return {v.x(), v.y()}; }
}  // namespace

PanelSystem::PanelSystem(const PanelBody& body, bool keep_pair_cache) : panels_(body.panels) {
  const int p = static_cast<int>(panels_.size());
  a_.resize(p);
  b_.resize(p);
  tau_.resize(p);
  length_.resize(p);
  normal_.resize(p);
  control_.resize(p);
  for (int j = 0; j < p; ++j) {
    a_[j] = to_c(body.nodes[panels_[j].a]);
    b_[j] = to_c(body.nodes[panels_[j].b]);
    length_[j] = std::abs(b_[j] - a_[j]);
    assert(length_[j] > 0);
    tau_[j] = (b_[j] - a_[j]) / length_[j];
    normal_[j] = Vec2(tau_[j].imag(), -tau_[j].real());  // right-hand normal: into the fluid (spec 6.3)
    const C c = 0.5 * (a_[j] + b_[j]);
    control_[j] = Vec2(c.real(), c.imag());
  }
  anm_.resize(p, p);
  cpot_.resize(p, p);
  cached_ = keep_pair_cache;
  if (cached_) {
    log_ratio_.resize(static_cast<std::size_t>(p) * p);
    inv_za_.resize(log_ratio_.size());
    inv_zb_.resize(log_ratio_.size());
    log_abs_zb_.resize(log_ratio_.size());
    rot_anm_x_.resize(log_ratio_.size());
    rot_anm_q_.resize(log_ratio_.size());
    rot_cpot_x_.resize(log_ratio_.size());
    rot_cpot_q_.resize(log_ratio_.size());
  }
  for (int i = 0; i < p; ++i) {
    const C z = 0.5 * (a_[i] + b_[i]);
    const C ni(tau_[i].imag(), -tau_[i].real());
    for (int j = 0; j < p; ++j) {
      if (i == j) {
        anm_(i, j) = 0.5;
        cpot_(i, j) = kInvTwoPi * length_[j] * (std::log(0.5 * length_[j]) - 1.0);
        if (cached_) log_ratio_[static_cast<std::size_t>(i) * p + j] = C(0, std::numbers::pi);
        continue;
      }
      const C za = z - a_[j], zb = z - b_[j];
      // R = Log(za / zb) = ln(r1 / r2) + i beta, beta = arg(za conj(zb)) in (-pi, pi) (spec 6.3). Written
      // out because std::log(complex) is several times slower here.
      const double na = std::norm(za), nb = std::norm(zb);
      const double log_nb = std::log(nb);
      const C w = za * std::conj(zb);
      const C r(0.5 * (std::log(na) - log_nb), std::atan2(w.imag(), w.real()));
      const C ct = std::conj(tau_[j]);
      anm_(i, j) = kInvTwoPi * (ni * ct * r).real();
      cpot_(i, j) = kInvTwoPi * ((ct * za * r).real() + length_[j] * (0.5 * log_nb - 1.0));
      if (cached_) {
        const std::size_t ij = static_cast<std::size_t>(i) * p + j;
        log_ratio_[ij] = r;
        inv_za_[ij] = std::conj(za) / na;
        inv_zb_[ij] = std::conj(zb) / nb;
        log_abs_zb_[ij] = 0.5 * log_nb;
        // Source panel j rotating with unit rate about a pivot J, target i at rest: da = i(A - J),
        // db = i(B - J), dtau = i tau, dL = 0, so dza = -i(A - J), dR = -i (z - J) q with q = 1/za - 1/zb, and
        //   dAnm = (1/2pi) Re[-i n_i conj(tau) (R + (z - J) q)],
        //   dCpot = (1/2pi) Re[(z - J) H],  H = -i [conj(tau) (R + za q) + L / zb].
        // Both are affine in J: Re[X] - Re[Q J] with X, Q stored here (docs/swim.md "Speed").
        const C q = inv_za_[ij] - inv_zb_[ij];
        const C e = C(0, -1) * ni * ct;
        const C h = C(0, -1) * (ct * (r + za * q) + length_[j] * inv_zb_[ij]);
        rot_anm_x_[ij] = (r + z * q) * e;
        rot_anm_q_[ij] = q * e;
        rot_cpot_x_[ij] = z * h;
        rot_cpot_q_[ij] = h;
      }
    }
  }
  lu_.compute(anm_);
}

PanelSystem::Derivative PanelSystem::derivative(const std::vector<Vec2>& dnodes,
                                                const std::vector<int>& panel_motion,
                                                const Vec2* pivot) const {
  assert(cached_);
  const int p = size();
  Derivative d;
  d.danm.resize(p, p);
  d.dcpot.resize(p, p);
  d.dlength.resize(p);
  d.dnormal.resize(p);
  d.dcontrol.resize(p);
  std::vector<C> da(p), db(p), dtau(p), dz(p);
  for (int j = 0; j < p; ++j) {
    da[j] = to_c(dnodes[panels_[j].a]);
    db[j] = to_c(dnodes[panels_[j].b]);
    d.dlength[j] = (std::conj(tau_[j]) * (db[j] - da[j])).real();
    dtau[j] = ((db[j] - da[j]) - tau_[j] * d.dlength[j]) / length_[j];
    d.dnormal[j] = Vec2(dtau[j].imag(), -dtau[j].real());
    dz[j] = 0.5 * (da[j] + db[j]);
    d.dcontrol[j] = Vec2(dz[j].real(), dz[j].imag());
  }
  const bool grouped = !panel_motion.empty();
  assert(!pivot || grouped);
  const double jx = pivot ? pivot->x() : 0.0, jy = pivot ? pivot->y() : 0.0;
  for (int i = 0; i < p; ++i) {
    const C z = 0.5 * (a_[i] + b_[i]);
    const C ni(tau_[i].imag(), -tau_[i].real());
    const C dni(dtau[i].imag(), -dtau[i].real());
    for (int j = 0; j < p; ++j) {
      if (i == j) {
        d.danm(i, j) = 0;
        d.dcpot(i, j) = kInvTwoPi * d.dlength[j] * std::log(0.5 * length_[j]);
        continue;
      }
      if (grouped && panel_motion[i] >= 0 && panel_motion[i] == panel_motion[j]) {
        d.danm(i, j) = 0;
        d.dcpot(i, j) = 0;
        continue;
      }
      const std::size_t ij = static_cast<std::size_t>(i) * p + j;
      if (pivot && panel_motion[i] >= 0 && panel_motion[j] >= 0) {
        // One of the pair at rest (label 0), the other rotating about the pivot (label 1). Rotating both
        // together changes nothing, so a rotating target and a source at rest give minus the value of a
        // rotating source and a target at rest.
        const double sign = panel_motion[j] == 1 ? 1.0 : -1.0;
        d.danm(i, j) = sign * kInvTwoPi *
                       (rot_anm_x_[ij].real() - (rot_anm_q_[ij].real() * jx - rot_anm_q_[ij].imag() * jy));
        d.dcpot(i, j) = sign * kInvTwoPi *
                        (rot_cpot_x_[ij].real() - (rot_cpot_q_[ij].real() * jx - rot_cpot_q_[ij].imag() * jy));
        continue;
      }
      const C r = log_ratio_[ij];
      const C za = z - a_[j];
      const C dza = dz[i] - da[j], dzb = dz[i] - db[j];
      const C dzb_over_zb = dzb * inv_zb_[ij];
      const C dr = dza * inv_za_[ij] - dzb_over_zb;
      const C ct = std::conj(tau_[j]), dct = std::conj(dtau[j]);
      d.danm(i, j) = kInvTwoPi * (dni * ct * r + ni * dct * r + ni * ct * dr).real();
      d.dcpot(i, j) = kInvTwoPi * ((dct * za * r + ct * dza * r + ct * za * dr).real() +
                                   d.dlength[j] * (log_abs_zb_[ij] - 1.0) +
                                   length_[j] * dzb_over_zb.real());
    }
  }
  return d;
}

}  // namespace fsdyn::swim
