#include "solvers/slosh/geometry/tank_shape.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

namespace fsdyn::slosh {
namespace {
constexpr double kPi = std::numbers::pi;

// Volume of a sphere cap of height h in [0, 2R]: pi h^2 (3R - h) / 3.
double cap_volume(double r, double h) {
  h = std::clamp(h, 0.0, 2 * r);
  return kPi * h * h * (3 * r - h) / 3;
}
// Area of the part of a disc of radius r below the chord at height y (|y| <= r): circular segment.
double disc_area_below(double r, double y) {
  y = std::clamp(y, -r, r);
  return r * r * std::acos(-y / r) + y * std::sqrt(r * r - y * y);
}
}  // namespace

TankShape TankShape::sphere(double radius) {
  TankShape s;
  s.kind_ = TankKind::kSphere;
  s.radius_ = radius;
  return s;
}

TankShape TankShape::cylinder(double radius, double straight_length, CylinderAxis axis, CylinderEnds ends) {
  TankShape s;
  s.kind_ = TankKind::kCylinder;
  s.radius_ = radius;
  s.length_ = straight_length;
  s.axis_ = axis;
  s.ends_ = ends;
  return s;
}

TankShape TankShape::box(double lx, double ly, double lz) {
  TankShape s;
  s.kind_ = TankKind::kBox;
  s.radius_ = 0;
  s.box_ = {lx, ly, lz};
  return s;
}

double TankShape::reference_length() const { return kind_ == TankKind::kBox ? 0.5 * box_[2] : radius_; }

double TankShape::signed_distance(const Point3& x) const {
  switch (kind_) {
    case TankKind::kSphere:
      return std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]) - radius_;
    case TankKind::kBox: {
      double outside = 0, inside = -1e300;
      for (int d = 0; d < 3; ++d) {
        const double q = std::abs(x[d]) - 0.5 * box_[d];
        outside += q > 0 ? q * q : 0;
        inside = std::max(inside, q);
      }
      return std::sqrt(outside) + std::min(inside, 0.0);
    }
    case TankKind::kCylinder: {
      // Axial coordinate a and radial distance rho from the axis.
      const bool vertical = axis_ == CylinderAxis::kVertical;
      const double a = vertical ? x[2] : x[0];
      const double u = vertical ? x[0] : x[1], v = vertical ? x[1] : x[2];
      const double rho = std::sqrt(u * u + v * v);
      const double half = 0.5 * length_;
      if (ends_ == CylinderEnds::kHemispherical) {
        // Capsule: distance to the axis segment [-half, half] minus R.
        const double da = std::max(std::abs(a) - half, 0.0);
        return std::sqrt(rho * rho + da * da) - radius_;
      }
      const double dr = rho - radius_, da = std::abs(a) - half;
      const double out_r = std::max(dr, 0.0), out_a = std::max(da, 0.0);
      return std::min(std::max(dr, da), 0.0) + std::sqrt(out_r * out_r + out_a * out_a);
    }
  }
  return 0;
}

Point3 TankShape::outward_normal(const Point3& x) const {
  const double h = 1e-7 * std::max({half_extent()[0], half_extent()[1], half_extent()[2]});
  Point3 n{};
  double norm = 0;
  for (int d = 0; d < 3; ++d) {
    Point3 p = x, m = x;
    p[d] += h;
    m[d] -= h;
    n[d] = (signed_distance(p) - signed_distance(m)) / (2 * h);
    norm += n[d] * n[d];
  }
  norm = std::sqrt(norm);
  if (norm > 0)
    for (double& c : n) c /= norm;
  return n;
}

Point3 TankShape::half_extent() const {
  switch (kind_) {
    case TankKind::kSphere:
      return {radius_, radius_, radius_};
    case TankKind::kBox:
      return {0.5 * box_[0], 0.5 * box_[1], 0.5 * box_[2]};
    case TankKind::kCylinder: {
      const double half = 0.5 * length_ + (ends_ == CylinderEnds::kHemispherical ? radius_ : 0.0);
      return axis_ == CylinderAxis::kVertical ? Point3{radius_, radius_, half} : Point3{half, radius_, radius_};
    }
  }
  return {0, 0, 0};
}

double TankShape::volume() const {
  switch (kind_) {
    case TankKind::kSphere:
      return 4.0 / 3.0 * kPi * radius_ * radius_ * radius_;
    case TankKind::kBox:
      return box_[0] * box_[1] * box_[2];
    case TankKind::kCylinder:
      return kPi * radius_ * radius_ * length_ +
             (ends_ == CylinderEnds::kHemispherical ? 4.0 / 3.0 * kPi * radius_ * radius_ * radius_ : 0.0);
  }
  return 0;
}

double TankShape::surface_area() const {
  switch (kind_) {
    case TankKind::kSphere:
      return 4 * kPi * radius_ * radius_;
    case TankKind::kBox:
      return 2 * (box_[0] * box_[1] + box_[1] * box_[2] + box_[0] * box_[2]);
    case TankKind::kCylinder:
      return 2 * kPi * radius_ * length_ +
             (ends_ == CylinderEnds::kHemispherical ? 4 * kPi * radius_ * radius_ : 2 * kPi * radius_ * radius_);
  }
  return 0;
}

double TankShape::volume_below(double z) const {
  const double r = radius_;
  switch (kind_) {
    case TankKind::kSphere:
      return cap_volume(r, z + r);
    case TankKind::kBox:
      return box_[0] * box_[1] * std::clamp(z + 0.5 * box_[2], 0.0, box_[2]);
    case TankKind::kCylinder: {
      const double half = 0.5 * length_;
      const bool hemi = ends_ == CylinderEnds::kHemispherical;
      if (axis_ == CylinderAxis::kVertical) {
        // Bottom hemisphere (centre at -half), straight part, top hemisphere (centre at +half).
        double v = kPi * r * r * std::clamp(z + half, 0.0, length_);
        if (hemi) {
          v += std::min(cap_volume(r, z + half + r), cap_volume(r, r));
          if (z > half) v += cap_volume(r, z - half + r) - cap_volume(r, r);
        }
        return v;
      }
      // Horizontal: straight part is a segment area times L; the two hemispheres make one sphere.
      double v = disc_area_below(r, z) * length_;
      if (hemi) v += cap_volume(r, z + r);
      return v;
    }
  }
  return 0;
}

double TankShape::fill_height(double fill_fraction) const {
  // volume_below is monotone in z: bisection to round-off.
  const double target = std::clamp(fill_fraction, 0.0, 1.0) * volume();
  double lo = -half_extent()[2], hi = half_extent()[2];
  for (int it = 0; it < 200 && hi - lo > 1e-15 * (std::abs(lo) + std::abs(hi)); ++it) {
    const double mid = 0.5 * (lo + hi);
    (volume_below(mid) < target ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

std::string TankShape::describe() const {
  char buf[160];
  switch (kind_) {
    case TankKind::kSphere:
      std::snprintf(buf, sizeof buf, "sphere R=%g m", radius_);
      break;
    case TankKind::kBox:
      std::snprintf(buf, sizeof buf, "box %gx%gx%g m", box_[0], box_[1], box_[2]);
      break;
    case TankKind::kCylinder:
      std::snprintf(buf, sizeof buf, "%s cylinder R=%g m L=%g m, %s ends",
                    axis_ == CylinderAxis::kVertical ? "upright" : "horizontal", radius_, length_,
                    ends_ == CylinderEnds::kFlat ? "flat" : "hemispherical");
      break;
  }
  return buf;
}

}  // namespace fsdyn::slosh
