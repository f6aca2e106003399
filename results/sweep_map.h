// The stability map of a `sweep` run (issue 9, Build 2): the largest real part of the linearised eigenvalues
// over the swept parameters as a heat map (two axes) or a curve (one axis), with the stability boundary drawn
// where the verdict changes between unstable (2) and not unstable (0 asymptotically, 1 marginally stable).
//
// Data layout (solvers/rig/sweep.cc, docs/rig.md): one row per point, t = point index, the second axis
// varying fastest; channels param1[, param2], max_real_part (1/s), verdict. Points with verdict -1 (invalid
// rig) are drawn grey and count as not unstable. Axis titles are the spec's parameter paths with their SI
// units (the sweep stores its parameters in SI with unit "1"; the unit table is sweep_parameter_unit()). The
// grid comes from the stored parameter values, not the spec's from/to, which may be in the case's units.
//
// Thread safety: pure functions.
#pragma once

#include <optional>
#include <string>

#include "results/figure.h"
#include "results/run_data.h"

namespace fsdyn::results {

struct SweepMapOptions {
  std::string title;
  int width = 800, height = 600;
};

// Violations: the run is not a sweep ("kind"), channels missing, point count different from the axes'
// product ("history").
std::optional<Figure> sweep_map(const RunData& run, const SweepMapOptions& o, FieldViolations& v);

// SI unit of a RigSweepAxis.parameter path (rig.proto), "" when unknown.
std::string sweep_parameter_unit(const std::string& parameter);

}  // namespace fsdyn::results
