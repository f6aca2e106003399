// A volume-fraction slice of a slosh field file (issue 9, Build 2): the cell data array (default
// "volume_fraction") of a .vti image as a heat map in the x-y plane (2-D runs; for 3-D runs the layer k of
// cells along z), with the free surface (the 0.5 level, as class boundary of alpha >= 0.5) drawn on it.
//
// Thread safety: pure function.
#pragma once

#include <optional>
#include <string>

#include "results/figure.h"
#include "results/vti_image.h"

namespace fsdyn::results {

struct VofSliceOptions {
  std::string array = "volume_fraction";
  int k = -1;  // z layer of a 3-D image; -1: the middle one
  std::string title;
  int width = 800, height = 600;
};

// Violations: unknown array ("array", listing the arrays), k out of range ("k").
std::optional<Figure> vof_slice(const VtiImage& image, const VofSliceOptions& o, FieldViolations& v);

}  // namespace fsdyn::results
