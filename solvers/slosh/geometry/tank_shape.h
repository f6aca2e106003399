// A TankShape is the rigid container of the sloshing solver, in the container frame: origin at the container
// centre, z up along the container's symmetry axis (upright shapes), lengths in m. Its walls are the zero
// level of an exact signed distance function (negative inside), which the cut-cell integration
// (cut_cell_builder.h) reads. Spec: docs/reference/sloshing-cfd.md sections 5 (the seed's spheres), 8.2 item 2.
//
// Shapes:
//   sphere     radius R.
//   cylinder   radius R, straight length L of the cylindrical part, axis along z (upright) or x (horizontal),
//              ends flat (total length L) or hemispherical (a capsule, total length L + 2R).
//   box        full edge lengths (Lx, Ly, Lz), axis-aligned.
//
// Invariants: signed_distance is the exact Euclidean signed distance (|grad| = 1 away from the medial axis),
// so |phi(x)| >= half-diagonal proves a cell lies entirely inside or outside. The shape is symmetric about
// the three coordinate planes.
// Thread safety: immutable value type.
#pragma once

#include <array>
#include <string>

namespace fsdyn::slosh {

using Point3 = std::array<double, 3>;

enum class TankKind { kSphere, kCylinder, kBox };
enum class CylinderAxis { kVertical, kHorizontal };  // axis along z, or along x
enum class CylinderEnds { kFlat, kHemispherical };

class TankShape {
 public:
  static TankShape sphere(double radius);
  static TankShape cylinder(double radius, double straight_length, CylinderAxis axis, CylinderEnds ends);
  static TankShape box(double lx, double ly, double lz);

  TankKind kind() const { return kind_; }
  double radius() const { return radius_; }                  // sphere, cylinder; 0 for a box
  double straight_length() const { return length_; }         // cylinder only
  CylinderAxis axis() const { return axis_; }
  CylinderEnds ends() const { return ends_; }
  const Point3& box_size() const { return box_; }              // box only
  // The length that sensor heights are divided by: R for a sphere or cylinder, Lz/2 for a box.
  double reference_length() const;

  // Exact signed distance to the wall (m), negative inside.
  double signed_distance(const Point3& x) const;
  // Outward unit normal of the nearest wall point (central differences of signed_distance).
  Point3 outward_normal(const Point3& x) const;
  // Half extents of the axis-aligned bounding box (m).
  Point3 half_extent() const;

  // Exact interior volume (m^3) and wall area (m^2).
  double volume() const;
  double surface_area() const;
  // Exact interior volume below the horizontal plane z (m^3), for fill levels; 0 below, volume() above.
  double volume_below(double z) const;
  // The height z (m) of a flat free surface enclosing the fraction f in [0, 1] of the volume.
  double fill_height(double fill_fraction) const;

  std::string describe() const;

 private:
  TankKind kind_ = TankKind::kSphere;
  double radius_ = 1, length_ = 0;
  CylinderAxis axis_ = CylinderAxis::kVertical;
  CylinderEnds ends_ = CylinderEnds::kFlat;
  Point3 box_{1, 1, 1};
};

}  // namespace fsdyn::slosh
