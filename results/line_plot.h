// Line plots of time histories (issue 9, Build 1): chosen channels of one or more runs against time or
// against another channel, overlaid in one figure with a legend, and optionally a reference curve (measured
// or published points) drawn as open-circle markers. Axis titles carry units: "t (s)", "theta1 (rad)";
// channels of different units share the y axis and the title lists each with its unit.
//
// Scaling lets a run be drawn in the reference's variables: the model's x (time or x channel) is multiplied
// by x_scale and its values by y_scale (e.g. Martin and Moyce: T = t sqrt(2 g / a), Z = x / a).
//
// Invariants: colours follow palette() in layer order (run-major, then channel); the reference is drawn last.
// Thread safety: pure function.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "results/csv_table.h"
#include "results/figure.h"
#include "results/run_data.h"

namespace fsdyn::results {

struct LinePlotOptions {
  std::vector<std::string> channels;  // y channels (stored or derived)
  std::string x_channel;              // empty: time
  double x_scale = 1, y_scale = 1;
  std::optional<Curve> reference;
  std::string reference_label;        // legend entry of the reference (default: its file's y column)
  std::string title, x_label, y_label;  // empty: built from runs and channels
  int width = 800, height = 500;
};

// Violations: no channels (field "channels"), unknown channels ("channels"), x channel of a different
// length ("x"), sizes out of [64, 8192] ("width", "height"), non-finite or zero scales.
std::optional<Figure> line_plot(const std::vector<RunData>& runs, const LinePlotOptions& o, FieldViolations& v);

// "name (unit)"; "name" when the unit is empty or "1".
std::string axis_title(const std::string& name, const std::string& unit);

// Shared checks of figure options (width, height in [64, 8192]).
void check_size(int width, int height, FieldViolations& v);

}  // namespace fsdyn::results
