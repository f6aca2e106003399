// A proto vector message (fsdyn.v1.Vector3, fsdyn.v1.FlexVector: fields x, y, z) as a solver's 3-vector
// (std::array<double, 3> or Eigen::Vector3d): the one conversion the kinds' converters share.
#pragma once

namespace fsdyn::jobs {

template <typename Vec, typename ProtoVector>
Vec to_vec3(const ProtoVector& v) {
  return Vec{v.x(), v.y(), v.z()};
}

}  // namespace fsdyn::jobs
