#include "solvers/flex/assembly.h"

#include <cassert>
#include <functional>
#include <map>
#include <numeric>
#include <stdexcept>

#include "solvers/common/rotation.h"

namespace fsdyn::flex {

Mat3X FrameMotion::translation_at(const Vec3& p) const { return translation - skew(p - point) * rotation; }

int AssembledModel::beam_index(const std::string& name) const {
  for (std::size_t i = 0; i < tips.size(); ++i)
    if (tips[i].name == name) return static_cast<int>(i);
  return -1;
}

int AssembledModel::body_index(const std::string& name) const {
  for (std::size_t i = 0; i < bodies.size(); ++i)
    if (bodies[i].name == name) return static_cast<int>(i);
  return -1;
}

namespace {

// Local axes (columns x, y, z) of a beam: x along the axis, y the hint orthogonalised.
Mat3 beam_axes(const BeamMember& b) {
  const Vec3 x = b.axis.normalized();
  Vec3 y = b.y_axis - b.y_axis.dot(x) * x;
  y.normalize();
  Mat3 c;
  c.col(0) = x;
  c.col(1) = y;
  c.col(2) = x.cross(y);
  return c;
}

// Union-find over full beam DOFs with a "fixed at zero" mark (joint constraints of spec 1.5).
struct DofConstraints {
  std::vector<int> parent;
  std::vector<bool> zero;
  explicit DofConstraints(int n) : parent(n), zero(n, false) { std::iota(parent.begin(), parent.end(), 0); }
  int find(int i) { return parent[i] == i ? i : parent[i] = find(parent[i]); }
  void equal(int a, int b) {
    a = find(a), b = find(b);
    if (a == b) return;
    parent[b] = a;
    zero[a] = zero[a] || zero[b];
  }
  void fix(int a) { zero[find(a)] = true; }
};

class Builder {
 public:
  Builder(const FlexModel& m) : m_(m) {
    for (std::size_t i = 0; i < m.beams.size(); ++i) {
      beam_of_[m.beams[i].name] = static_cast<int>(i);
      offset_.push_back(n_full_);
      n_full_ += 4 * m.beams[i].elements;
      axes_.push_back(beam_axes(m.beams[i]));
    }
    for (std::size_t i = 0; i < m.bodies.size(); ++i) body_of_[m.bodies[i].name] = static_cast<int>(i);
    for (std::size_t j = 0; j < m.joints.size(); ++j) joint_of_[m.joints[j].child] = static_cast<int>(j);
    beam_root_.resize(m.beams.size());
    beam_tip_.resize(m.beams.size());
    beam_own_tr_.resize(m.beams.size());
    beam_own_rot_.resize(m.beams.size());
    body_frame_.resize(m.bodies.size());
    beam_done_.assign(m.beams.size(), false);
    body_done_.assign(m.bodies.size(), false);
  }

  int n_full() const { return n_full_; }
  int dof(int beam, int node, int local) const { return offset_[beam] + 4 * (node - 1) + local; }
  const Mat3& axes(int beam) const { return axes_[beam]; }

  FrameMotion zero_frame(const Vec3& p) const {
    FrameMotion f;
    f.point = p;
    f.translation = Mat3X::Zero(3, n_full_);
    f.rotation = Mat3X::Zero(3, n_full_);
    return f;
  }

  // Motion of the parent frame named `parent`, transported to point p.
  FrameMotion parent_frame(const std::string& parent, const Vec3& p) {
    if (parent == kHub) return zero_frame(p);
    FrameMotion f;
    if (auto it = beam_of_.find(parent); it != beam_of_.end()) {
      f = beam_tip(it->second);
    } else {
      f = body_frame(body_of_.at(parent));
    }
    FrameMotion out;
    out.point = p;
    out.translation = f.translation_at(p);
    out.rotation = f.rotation;
    return out;
  }

  // Carried motion at a beam's root (from its clamp).
  const FrameMotion& beam_root(int i) {
    build_beam(i);
    return beam_root_[i];
  }
  const FrameMotion& beam_tip(int i) {
    build_beam(i);
    return beam_tip_[i];
  }
  const Mat3X& own_tip_translation(int i) {
    build_beam(i);
    return beam_own_tr_[i];
  }
  const Mat3X& own_tip_rotation(int i) {
    build_beam(i);
    return beam_own_rot_[i];
  }

  const FrameMotion& body_frame(int i) {
    if (body_done_[i]) return body_frame_[i];
    const RigidBody& b = m_.bodies[i];
    const Joint& j = m_.joints.at(joint_of_.at(b.name));
    if (j.type == JointType::kClamp) {
      body_frame_[i] = parent_frame(j.parents.at(0), b.centre);
    } else {
      body_frame_[i] = mount_frame(j, b.centre);
    }
    body_done_[i] = true;
    return body_frame_[i];
  }

  std::vector<std::pair<int, int>> equal_pairs;
  std::vector<int> zero_dofs;

 private:
  void build_beam(int i) {
    if (beam_done_[i]) return;
    const BeamMember& b = m_.beams[i];
    const Joint& j = m_.joints.at(joint_of_.at(b.name));
    beam_root_[i] = parent_frame(j.parents.at(0), b.root);
    const Mat3& c = axes_[i];
    const int tip = b.elements;
    Mat3X own_tr = Mat3X::Zero(3, n_full_), own_rot = Mat3X::Zero(3, n_full_);
    // Tip translation C (0, v, w), rotation C (0, -w', v') [spec 7 item 5].
    own_tr.col(dof(i, tip, 0)) += c.col(1);
    own_tr.col(dof(i, tip, 2)) += c.col(2);
    own_rot.col(dof(i, tip, 3)) -= c.col(1);
    own_rot.col(dof(i, tip, 1)) += c.col(2);
    FrameMotion t;
    t.point = b.root + b.length * c.col(0);
    t.translation = beam_root_[i].translation_at(t.point) + own_tr;
    t.rotation = beam_root_[i].rotation + own_rot;
    beam_tip_[i] = t;
    beam_own_tr_[i] = own_tr;
    beam_own_rot_[i] = own_rot;
    beam_done_[i] = true;
  }

  // The seed's tank clamp on two rod tips (App. E eq. 6), generalised to any two parallel beams a, b.
  FrameMotion mount_frame(const Joint& j, const Vec3& centre) {
    const int a = beam_of_.at(j.parents.at(0)), b = beam_of_.at(j.parents.at(1));
    const FrameMotion& ta = beam_tip(a);
    const FrameMotion& tb = beam_tip(b);
    const Mat3& c = axes_[a];
    const Vec3 e = 0.5 * (ta.point + tb.point);
    const double sep = c.col(1).dot(ta.point - tb.point);  // tip separation along local y
    FrameMotion carried;
    carried.point = e;
    carried.translation = beam_root(a).translation_at(e);
    carried.rotation = beam_root(a).rotation;
    FrameMotion f;
    f.point = e;
    f.translation = carried.translation + 0.5 * (own_tip_translation(a) + own_tip_translation(b));
    // Twist about the beam axis from the difference of the w deflections: xi = (w_a - w_b) / sep.
    const Eigen::RowVectorXd xi = (c.col(2).transpose() * (own_tip_translation(a) - own_tip_translation(b))) / sep;
    f.rotation = carried.rotation + 0.5 * (own_tip_rotation(a) + own_tip_rotation(b)) + c.col(0) * xi;
    const int na = m_.beams[a].elements, nb = m_.beams[b].elements;
    equal_pairs.push_back({dof(a, na, 0), dof(b, nb, 0)});  // shared y deflection
    equal_pairs.push_back({dof(a, na, 3), dof(b, nb, 3)});  // shared w' slope (tilt)
    zero_dofs.push_back(dof(a, na, 1));                      // no rotation about local z
    zero_dofs.push_back(dof(b, nb, 1));
    FrameMotion out;
    out.point = centre;
    out.translation = f.translation_at(centre);
    out.rotation = f.rotation;
    return out;
  }

  const FlexModel& m_;
  int n_full_ = 0;
  std::map<std::string, int> beam_of_, body_of_, joint_of_;
  std::vector<int> offset_;
  std::vector<Mat3> axes_;
  std::vector<FrameMotion> beam_root_, beam_tip_, body_frame_;
  std::vector<Mat3X> beam_own_tr_, beam_own_rot_;
  std::vector<bool> beam_done_, body_done_;
};

// Total mass and first moment (sum m r0) carried by each member's subtree, for the axial preload.
struct Subtree {
  double mass = 0;
  Vec3 moment = Vec3::Zero();
};

}  // namespace

AssembledModel assemble(const FlexModel& m, const std::vector<PreloadMass>& preload) {
  Builder bld(m);
  const int nf = bld.n_full();
  // Resolve all frames first so that every joint constraint is known before the reduction.
  for (std::size_t i = 0; i < m.beams.size(); ++i) bld.beam_tip(static_cast<int>(i));
  for (std::size_t i = 0; i < m.bodies.size(); ++i) bld.body_frame(static_cast<int>(i));

  DofConstraints dc(nf);
  for (auto [a, b] : bld.equal_pairs) dc.equal(a, b);
  for (int z : bld.zero_dofs) dc.fix(z);
  std::vector<int> reduced(nf, -1);
  std::map<int, int> root_index;
  int n = 0;
  for (int i = 0; i < nf; ++i) {
    const int r = dc.find(i);
    if (dc.zero[r]) continue;
    auto [it, inserted] = root_index.emplace(r, n);
    if (inserted) ++n;
    reduced[i] = it->second;
  }
  AssembledModel am;
  am.n = n;
  am.n_full = nf;
  am.p = Eigen::MatrixXd::Zero(nf, n);
  for (int i = 0; i < nf; ++i)
    if (reduced[i] >= 0) am.p(i, reduced[i]) = 1.0;
  const Eigen::MatrixXd& P = am.p;
  auto red = [&](const Mat3X& full) -> Mat3X { return full * P; };
  auto red_motion = [&](const FrameMotion& f) {
    FrameMotion o;
    o.point = f.point;
    o.translation = red(f.translation);
    o.rotation = red(f.rotation);
    return o;
  };

  am.lower_shaft_inertia = m.lower_shaft_inertia;
  am.gravity = m.gravity;
  am.geometric_stiffening = m.geometric_stiffening;
  am.stiffness_damping = m.stiffness_damping;
  Eigen::MatrixXd k_full = Eigen::MatrixXd::Zero(nf, nf);

  // Beams: 4 Gauss points per element (spec 2.7) and the element stiffness.
  std::vector<std::vector<int>> beam_point_ranges(m.beams.size());
  for (std::size_t bi = 0; bi < m.beams.size(); ++bi) {
    const BeamMember& b = m.beams[bi];
    const int ib = static_cast<int>(bi);
    const Mat3& c = bld.axes(ib);
    const double le = b.length / b.elements;
    const Mat8 ke = element_stiffness(b.section, le);
    const FrameMotion& root = bld.beam_root(ib);
    const GaussRule g = gauss4(le);
    for (int e = 0; e < b.elements; ++e) {
      int idx[8];
      for (int k = 0; k < 8; ++k) {
        const int node = e + k / 4;
        idx[k] = node == 0 ? -1 : bld.dof(ib, node, k % 4);
      }
      for (int r = 0; r < 8; ++r)
        for (int s = 0; s < 8; ++s)
          if (idx[r] >= 0 && idx[s] >= 0) k_full(idx[r], idx[s]) += ke(r, s);
      for (int gp = 0; gp < 4; ++gp) {
        const double s_loc = g.s[gp];
        const double s_abs = e * le + s_loc;
        MaterialPoint pt;
        pt.mass = b.section.mass_per_length() * g.w[gp];
        pt.r0 = b.root + s_abs * c.col(0);
        Mat3X sf = m.attachment == AttachmentMode::kConsistent ? root.translation_at(pt.r0)
                                                               : Mat3X::Zero(3, nf);
        const Row8 vr = v_row(s_loc, le), wr = w_row(s_loc, le);
        const Row8 vs = v_slope_row(s_loc, le), ws = w_slope_row(s_loc, le);
        Eigen::RowVectorXd vsf = Eigen::RowVectorXd::Zero(nf), wsf = Eigen::RowVectorXd::Zero(nf);
        for (int k = 0; k < 8; ++k) {
          if (idx[k] < 0) continue;
          sf.col(idx[k]) += c.col(1) * vr(k) + c.col(2) * wr(k);
          vsf(idx[k]) += vs(k);
          wsf(idx[k]) += ws(k);
        }
        pt.s = red(sf);
        beam_point_ranges[bi].push_back(static_cast<int>(am.points.size()));
        am.points.push_back(pt);
        TensionPoint tp;
        tp.weight = g.w[gp];
        tp.axis = c.col(0);
        tp.v_slope = vsf * P;
        tp.w_slope = wsf * P;
        // Own material outboard of s_abs; descendants are added below.
        const double rho_a = b.section.mass_per_length();
        tp.outboard_mass = rho_a * (b.length - s_abs);
        tp.outboard_moment = rho_a * ((b.length - s_abs) * b.root +
                                      0.5 * (b.length * b.length - s_abs * s_abs) * c.col(0));
        am.tension_points.push_back(tp);
      }
    }
    BeamTip tip;
    tip.name = b.name;
    tip.axes = c;
    const int tipn = b.elements;
    tip.v = Eigen::RowVectorXd::Zero(nf);
    tip.w = Eigen::RowVectorXd::Zero(nf);
    tip.v(bld.dof(ib, tipn, 0)) = 1;
    tip.w(bld.dof(ib, tipn, 2)) = 1;
    tip.v = tip.v * P;
    tip.w = tip.w * P;
    tip.frame = red_motion(bld.beam_tip(ib));
    am.tips.push_back(tip);
  }

  // Rigid bodies: point mass at the centre plus the rotary inertia.
  for (std::size_t i = 0; i < m.bodies.size(); ++i) {
    const RigidBody& rb = m.bodies[i];
    const FrameMotion f = red_motion(bld.body_frame(static_cast<int>(i)));
    MaterialPoint pt;
    pt.mass = rb.mass;
    pt.r0 = rb.centre;
    pt.s = f.translation;
    am.points.push_back(pt);
    RotaryInertia ri;
    ri.inertia = rb.inertia;
    ri.psi = f.rotation;
    am.rotors.push_back(ri);
    am.bodies.push_back({rb.name, rb.mass, f});
  }

  am.k = P.transpose() * k_full * P;

  // Constant sums (spec 2.7: M = sum L^T m L + sum W^T I W, split into constant tensors).
  am.s1 = Mat3X::Zero(3, n);
  for (auto& f : am.f_cols) f = Mat3X::Zero(3, n);
  for (auto& x : am.pab) x = Eigen::MatrixXd::Zero(n, n);
  for (auto& x : am.fab) x = Eigen::VectorXd::Zero(n);
  am.b0 = Mat3X::Zero(3, n);
  am.rotor_psi = Mat3X::Zero(3, n);
  for (const auto& pt : am.points) {
    am.mass += pt.mass;
    am.c0 += pt.mass * pt.r0;
    am.s1 += pt.mass * pt.s;
    am.r0r0 += pt.mass * pt.r0 * pt.r0.transpose();
    am.b0 += pt.mass * skew(pt.r0) * pt.s;
    for (int a = 0; a < 3; ++a) {
      am.f_cols[a] += pt.mass * pt.r0 * pt.s.row(a);
      for (int b = 0; b < 3; ++b) {
        am.pab[3 * a + b].noalias() += pt.mass * pt.s.row(a).transpose() * pt.s.row(b);
        am.fab[3 * a + b] += pt.mass * pt.r0(b) * pt.s.row(a).transpose();
      }
    }
  }
  am.m_ee = am.pab[0] + am.pab[4] + am.pab[8];
  for (const auto& r : am.rotors) {
    am.rotor_inertia += r.inertia;
    am.rotor_psi += r.inertia * r.psi;
    am.m_ee += r.psi.transpose() * r.inertia * r.psi;
  }
  am.b0 += am.rotor_psi;

  // Axial preload: add every descendant's mass to the tension points of the beams it hangs from.
  if (m.geometric_stiffening) {
    std::map<std::string, Subtree> own;  // member name -> own mass and moment
    for (const auto& b : m.beams) {
      const Vec3 mid = b.root + 0.5 * b.length * b.axis.normalized();
      own[b.name] = {b.section.mass_per_length() * b.length, b.section.mass_per_length() * b.length * mid};
    }
    for (const auto& b : m.bodies) own[b.name] = {b.mass, b.mass * b.centre};
    for (const auto& pm : preload) {
      own[pm.body].mass += pm.mass;
      own[pm.body].moment += pm.mass * pm.centre;
    }
    // Distribute each member's own load up its chain of parents (half to each beam of a two-beam mount).
    std::map<std::string, int> beam_id;
    for (std::size_t i = 0; i < m.beams.size(); ++i) beam_id[m.beams[i].name] = static_cast<int>(i);
    std::map<std::string, const Joint*> joint_of;
    for (const auto& j : m.joints) joint_of[j.child] = &j;
    std::vector<Subtree> carried(m.beams.size());
    std::function<void(const std::string&, double, const Vec3&)> push_up = [&](const std::string& name,
                                                                                double mass, const Vec3& mom) {
      auto it = joint_of.find(name);
      if (it == joint_of.end()) return;
      const Joint& j = *it->second;
      const double share = 1.0 / static_cast<double>(j.parents.size());
      for (const auto& p : j.parents) {
        if (p == kHub) continue;
        if (auto bi = beam_id.find(p); bi != beam_id.end()) {
          carried[bi->second].mass += share * mass;
          carried[bi->second].moment += share * mom;
        }
        push_up(p, share * mass, share * mom);
      }
    };
    for (const auto& [name, st] : own) push_up(name, st.mass, st.moment);
    int tp_index = 0;
    for (std::size_t bi = 0; bi < m.beams.size(); ++bi)
      for (int k = 0; k < 4 * m.beams[bi].elements; ++k, ++tp_index) {
        am.tension_points[tp_index].outboard_mass += carried[bi].mass;
        am.tension_points[tp_index].outboard_moment += carried[bi].moment;
      }
    for (auto& x : am.kg_c) x = Eigen::MatrixXd::Zero(n, n);
    for (auto& x : am.kg_g) x = Eigen::MatrixXd::Zero(n, n);
    for (const auto& tp : am.tension_points) {
      const Eigen::MatrixXd q = tp.weight * (tp.v_slope.transpose() * tp.v_slope + tp.w_slope.transpose() * tp.w_slope);
      for (int a = 0; a < 3; ++a) {
        for (int b = 0; b < 3; ++b) am.kg_c[3 * a + b] += tp.axis(a) * tp.outboard_moment(b) * q;
        am.kg_g[a] -= m.gravity * tp.outboard_mass * tp.axis(a) * q;
      }
    }
  }
  return am;
}

}  // namespace fsdyn::flex
