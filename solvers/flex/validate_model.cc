#include <functional>
#include <map>
#include <set>

#include <Eigen/Eigenvalues>

#include "solvers/flex/flex_model.h"

namespace fsdyn::flex {

namespace {
std::string idx(const std::string& list, std::size_t i) { return list + "[" + std::to_string(i) + "]"; }

bool finite_vec(const Vec3& v) { return v.allFinite(); }
}  // namespace

void validate_model(const FlexModel& m, FieldViolations& out) {
  std::map<std::string, std::string> kind;  // name -> "beam" | "body"
  auto check_name = [&](const std::string& path, const std::string& name, const char* what) {
    if (name.empty()) {
      out.add(path, "must not be empty");
      return;
    }
    if (name == kHub) {
      out.add(path, "'hub' is reserved for the hub frame");
      return;
    }
    if (!kind.emplace(name, what).second) out.add(path, "duplicate member name '" + name + "'");
  };
  if (m.beams.empty() && m.bodies.empty()) out.add("beams", "the model needs at least one beam or rigid body");
  for (std::size_t i = 0; i < m.beams.size(); ++i) {
    const auto& b = m.beams[i];
    const std::string p = idx("beams", i);
    check_name(p + ".name", b.name, "beam");
    out.require_positive(p + ".length", b.length);
    if (b.elements < 1 || b.elements > 64) out.add(p + ".elements", "must be in [1, 64], got " + std::to_string(b.elements));
    if (!finite_vec(b.root)) out.add(p + ".root", "must be finite");
    if (!finite_vec(b.axis) || b.axis.norm() < 1e-12) out.add(p + ".axis", "must be a non-zero finite vector");
    else if (!finite_vec(b.y_axis) || b.y_axis.cross(b.axis.normalized()).norm() < 1e-6 * b.y_axis.norm() ||
             b.y_axis.norm() < 1e-12)
      out.add(p + ".y_axis", "must be finite and not parallel to axis");
    out.require_positive(p + ".section.youngs_modulus", b.section.youngs_modulus);
    out.require_positive(p + ".section.density", b.section.density);
    out.require_positive(p + ".section.area", b.section.area);
    out.require_positive(p + ".section.iyy", b.section.iyy);
    out.require_positive(p + ".section.izz", b.section.izz);
  }
  for (std::size_t i = 0; i < m.bodies.size(); ++i) {
    const auto& b = m.bodies[i];
    const std::string p = idx("bodies", i);
    check_name(p + ".name", b.name, "body");
    out.require_positive(p + ".mass", b.mass);
    if (!finite_vec(b.centre)) out.add(p + ".centre", "must be finite");
    if (!b.inertia.allFinite()) {
      out.add(p + ".inertia", "must be finite");
    } else {
      const Mat3 s = 0.5 * (b.inertia + b.inertia.transpose());
      Eigen::SelfAdjointEigenSolver<Mat3> es(s);
      const auto ev = es.eigenvalues();
      if ((b.inertia - b.inertia.transpose()).norm() > 1e-9 * (1 + b.inertia.norm()))
        out.add(p + ".inertia", "must be symmetric");
      else if (ev.minCoeff() < -1e-12 * (1 + ev.maxCoeff()))
        out.add(p + ".inertia", "must be positive semi-definite");
      else if (ev(0) + ev(1) < ev(2) * (1 - 1e-9) - 1e-15)
        out.add(p + ".inertia", "principal moments violate the triangle inequality");
    }
  }
  out.require_non_negative("lower_shaft_inertia", m.lower_shaft_inertia);
  out.require_non_negative("gravity", m.gravity);
  out.require_non_negative("stiffness_damping", m.stiffness_damping);

  // Joints: each member is the child of exactly one joint; parents exist; no cycles; all reach the hub.
  std::map<std::string, std::size_t> joint_of;
  for (std::size_t j = 0; j < m.joints.size(); ++j) {
    const auto& jt = m.joints[j];
    const std::string p = idx("joints", j);
    auto it = kind.find(jt.child);
    if (it == kind.end()) {
      out.add(p + ".child", "no beam or body named '" + jt.child + "'");
      continue;
    }
    if (!joint_of.emplace(jt.child, j).second) {
      out.add(p + ".child", "'" + jt.child + "' is already attached by joints[" +
                                std::to_string(joint_of[jt.child]) + "]");
      continue;
    }
    if (jt.type == JointType::kClamp) {
      if (jt.parents.size() != 1) {
        out.add(p + ".parents", "a clamp has exactly one parent, got " + std::to_string(jt.parents.size()));
        continue;
      }
      if (jt.parents[0] != kHub && !kind.count(jt.parents[0]))
        out.add(p + ".parents[0]", "no beam, body or 'hub' named '" + jt.parents[0] + "'");
      if (jt.parents[0] == jt.child) out.add(p + ".parents[0]", "a member cannot be its own parent");
    } else {
      if (it->second != "body") out.add(p + ".child", "a two-beam mount carries a rigid body");
      if (jt.parents.size() != 2) {
        out.add(p + ".parents", "a two-beam mount has exactly two beam parents, got " +
                                    std::to_string(jt.parents.size()));
        continue;
      }
      const BeamMember* pb[2] = {nullptr, nullptr};
      for (int k = 0; k < 2; ++k) {
        for (const auto& b : m.beams)
          if (b.name == jt.parents[k]) pb[k] = &b;
        if (!pb[k]) out.add(p + ".parents[" + std::to_string(k) + "]", "no beam named '" + jt.parents[k] + "'");
      }
      if (pb[0] && pb[1]) {
        if (pb[0] == pb[1]) {
          out.add(p + ".parents", "the two beams must differ");
        } else if (pb[0]->axis.normalized().cross(pb[1]->axis.normalized()).norm() > 1e-9 ||
                   pb[0]->y_axis.normalized().cross(pb[1]->y_axis.normalized()).norm() > 1e-9 ||
                   pb[0]->axis.dot(pb[1]->axis) < 0) {
          out.add(p + ".parents", "the two beams must have the same axis and y_axis directions");
        } else {
          const Vec3 x = pb[0]->axis.normalized();
          Vec3 y = pb[0]->y_axis - pb[0]->y_axis.dot(x) * x;
          y.normalize();
          const Vec3 ta = pb[0]->root + pb[0]->length * x, tb = pb[1]->root + pb[1]->length * x;
          if (std::abs(y.dot(ta - tb)) < 1e-6) out.add(p + ".parents", "the beam tips must be apart along y_axis");
          else if ((ta - tb - y.dot(ta - tb) * y).norm() > 1e-6)
            out.add(p + ".parents", "the beam tips must differ only along y_axis");
        }
        auto jp = [&](const BeamMember* b) -> std::string {
          for (const auto& jt2 : m.joints)
            if (jt2.child == b->name && jt2.type == JointType::kClamp && jt2.parents.size() == 1) return jt2.parents[0];
          return "?";
        };
        if (pb[0] != pb[1] && jp(pb[0]) != jp(pb[1]))
          out.add(p + ".parents", "both beams must be clamped to the same parent");
      }
    }
  }
  for (const auto& [name, what] : kind)
    if (!joint_of.count(name)) {
      std::size_t i = 0;
      std::string path;
      if (what == "beam") {
        for (i = 0; i < m.beams.size(); ++i)
          if (m.beams[i].name == name) break;
        path = idx("beams", i);
      } else {
        for (i = 0; i < m.bodies.size(); ++i)
          if (m.bodies[i].name == name) break;
        path = idx("bodies", i);
      }
      out.add(path + ".name", "'" + name + "' is not attached by any joint");
    }
  // Cycle / connectivity: follow parents to the hub.
  for (const auto& [name, j] : joint_of) {
    // Depth-first along the parents, with the chain so far (a mount's two beams may share ancestors).
    std::function<bool(const std::string&, std::set<std::string>)> reaches =
        [&](const std::string& n, std::set<std::string> chain) -> bool {
      if (!chain.insert(n).second || chain.size() > kind.size() + 1) return false;
      auto it = joint_of.find(n);
      if (it == joint_of.end()) return false;
      for (const auto& p : m.joints[it->second].parents) {
        if (p == kHub) continue;
        if (!reaches(p, chain)) return false;
      }
      return true;
    };
    if (!reaches(name, {}))
      out.add(idx("joints", j) + ".parents", "'" + name + "' is not connected to the hub without a cycle");
  }
}

}  // namespace fsdyn::flex
