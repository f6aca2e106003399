#include "solvers/swim/outline.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace fsdyn::swim {

HalfWidth ellipse_taper(double h0, double length) {
  return [h0, length](double s) {
    const double x = 2.0 * s / length - 1.0;
    return h0 * std::sqrt(std::max(0.0, 1.0 - x * x));
  };
}

HalfWidth tabulated_half_width(std::vector<double> s_over_l, std::vector<double> h, double length) {
  return [s_over_l = std::move(s_over_l), h = std::move(h), length](double s) {
    const double x = s / length;
    if (x <= s_over_l.front()) return h.front();
    if (x >= s_over_l.back()) return h.back();
    const auto it = std::upper_bound(s_over_l.begin(), s_over_l.end(), x);
    const std::size_t i = static_cast<std::size_t>(it - s_over_l.begin());
    const double w = (x - s_over_l[i - 1]) / (s_over_l[i] - s_over_l[i - 1]);
    return (1 - w) * h[i - 1] + w * h[i];
  };
}

namespace {

// One station along the centreline: where its lower/upper nodes are and how they move.
struct Station {
  double s = 0;
  int element = 0;     // element whose frame defines an interior station; joint: the fore element
  int kind = 0;        // 0 tip, 1 interior, 2 joint
};

// Stations in increasing s: head tip, interior and joint stations, tail tip.
std::vector<Station> stations(int n, int m, double dl) {
  std::vector<Station> st;
  st.push_back({0.0, 0, 0});
  for (int k = 0; k < n; ++k)
    for (int j = 1; j <= m; ++j) {
      const double s = k * dl + j * dl / m;
      if (j < m) st.push_back({s, k, 1});
      else if (k < n - 1) st.push_back({s, k, 2});
      else st.push_back({s, k, 0});
    }
  return st;
}

// Offset of the upper node from the centreline at a station (the lower node is at minus this).
Vec2 upper_offset(const Station& st, const VecX& q, double h) {
  if (st.kind == 0) return Vec2::Zero();
  const double th = q[Chain::theta_index(st.element)];
  if (st.kind == 1) return h * d1_of(th);
  // Joint: bisector normal nb = d1(thbar), mitre length h / (nb . d1_k) = h / cos(psi / 2) (spec 6.2).
  const double th2 = q[Chain::theta_index(st.element + 1)];
  return h / std::cos(0.5 * (th2 - th)) * d1_of(0.5 * (th + th2));
}

Vec2 centreline_point(const Chain& chain, const std::vector<Vec2>& r, const VecX& q, const Station& st) {
  if (st.kind == 0) return st.s == 0.0 ? chain.head_tip(r, q) : chain.tail_tip(r, q);
  if (st.kind == 2) return chain.joint(r, q, st.element);
  const double sigma = st.s - (st.element + 0.5) * chain.dl();
  return r[st.element] + sigma * d3_of(q[Chain::theta_index(st.element)]);
}

// Node indices: 0 = head tip, lower nodes 1..S-2 (stations 1..S-2), S-1 = tail tip, then upper nodes of
// stations S-2..1. Returns (lower index, upper index) of station i.
std::pair<int, int> node_ids(int i, int n_st) {
  if (i == 0) return {0, 0};
  if (i == n_st - 1) return {n_st - 1, n_st - 1};
  return {i, n_st - 1 + (n_st - 1 - i)};
}

}  // namespace

PanelBody build_outline(const Chain& chain, const VecX& q, const HalfWidth& h, int m) {
  assert(m >= 1);
  const int n = chain.n_elements();
  const double dl = chain.dl();
  const auto r = chain.centres(q);
  const auto st = stations(n, m, dl);
  const int n_st = static_cast<int>(st.size());
  PanelBody body;
  body.n_elements = n;
  body.element_centre = r;
  body.element_angle.resize(n);
  for (int k = 0; k < n; ++k) body.element_angle[k] = q[Chain::theta_index(k)];
  body.nodes.resize(2 * (n_st - 1));
  for (int i = 0; i < n_st; ++i) {
    const Vec2 p = centreline_point(chain, r, q, st[i]);
    const Vec2 off = upper_offset(st[i], q, h(st[i].s));
    const auto [lo, up] = node_ids(i, n_st);
    body.nodes[lo] = p - off;
    body.nodes[up] = p + off;
  }
  // Panels between consecutive stations belong to the element containing that arclength interval.
  const int n_nodes = static_cast<int>(body.nodes.size());
  for (int i = 0; i + 1 < n_st; ++i) {
    const int owner = std::min(n - 1, static_cast<int>(std::floor((st[i].s + 0.5 * dl / m) / dl)));
    body.panels.push_back({node_ids(i, n_st).first, node_ids(i + 1, n_st).first, owner});
  }
  for (int i = n_st - 1; i > 0; --i) {
    const int owner = std::min(n - 1, static_cast<int>(std::floor((st[i - 1].s + 0.5 * dl / m) / dl)));
    const int a = node_ids(i, n_st).second, b = node_ids(i - 1, n_st).second;
    body.panels.push_back({a % n_nodes, b % n_nodes, owner});
  }
  // Panels sorted by owner (the method does not depend on their order): the panels of the elements fore and
  // aft of a joint are then contiguous, which element_added_mass uses to skip the zero blocks of dAnm.
  std::stable_sort(body.panels.begin(), body.panels.end(),
                   [](const Panel& x, const Panel& y) { return x.owner < y.owner; });
  return body;
}

std::vector<ShapeDirection> outline_shape_directions(const Chain& chain, const VecX& q, const HalfWidth& h,
                                                     int m) {
  const int n = chain.n_elements();
  const double dl = chain.dl();
  const auto r = chain.centres(q);
  const auto st = stations(n, m, dl);
  const int n_st = static_cast<int>(st.size());
  const PanelBody body = build_outline(chain, q, h, m);
  std::vector<ShapeDirection> dirs(std::max(n - 1, 0));
  for (int j = 0; j + 1 < n; ++j) {
    ShapeDirection& d = dirs[j];
    const Vec2 pivot = chain.joint(r, q, j);
    d.pivot = pivot;
    d.dnodes.assign(body.nodes.size(), Vec2::Zero());
    d.dcentre.assign(n, Vec2::Zero());
    d.dangle.assign(n, 0.0);
    for (int k = j + 1; k < n; ++k) {
      d.dcentre[k] = perp(r[k] - pivot);
      d.dangle[k] = 1.0;
    }
    for (int i = 1; i < n_st; ++i) {
      const auto [lo, up] = node_ids(i, n_st);
      const bool aft = st[i].kind == 0 ? true : st[i].element > j;  // tail tip rotates with the aft part
      if (aft) {
        d.dnodes[lo] = perp(body.nodes[lo] - pivot);
        d.dnodes[up] = perp(body.nodes[up] - pivot);
      } else if (st[i].kind == 2 && st[i].element == j) {
        // Mitre node J -+ h/cos(psi/2) d1(thbar) with J fixed: thbar moves by 1/2, psi by 1.
        const double th = q[Chain::theta_index(j)], th2 = q[Chain::theta_index(j + 1)];
        const double c = std::cos(0.5 * (th2 - th)), s = std::sin(0.5 * (th2 - th));
        const double hh = h(st[i].s);
        const double tb = 0.5 * (th + th2);
        const Vec2 du = hh * (0.5 * s / (c * c) * d1_of(tb) - 0.5 / c * d3_of(tb));
        d.dnodes[up] = du;
        d.dnodes[lo] = -du;
      }
    }
    // Panels touching the mitre node of joint j deform; the others are fixed (fore) or rotate (aft).
    d.panel_motion.resize(body.panels.size());
    const int mitre = (j + 1) * m;  // station index of joint j
    const auto [mlo, mup] = node_ids(mitre, n_st);
    for (std::size_t i = 0; i < body.panels.size(); ++i) {
      const Panel& pn = body.panels[i];
      if (pn.a == mlo || pn.b == mlo || pn.a == mup || pn.b == mup) d.panel_motion[i] = -1;
      else d.panel_motion[i] = pn.owner > j ? 1 : 0;
    }
  }
  return dirs;
}

}  // namespace fsdyn::swim
