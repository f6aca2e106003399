// One entry point for every picture of stored runs, shared by `fsdyn plot` and GET /v1/runs/{id}/plot.*:
// a ViewRequest names the view and its options; make_view picks the default view of the run's kind and
// builds the Figure (line_plot.h, sweep_map.h, beam_shapes.h, surface_profiles.h).
//
// Views: "line" (channels against time or an x channel, several runs overlaid, optional reference), "map"
// (sweep), "shapes" (swim), "surface" (slosh probes), "auto" (line when channels are named, else the kind's
// picture: sweep map, swim shapes, slosh surface; rig and flex need channels).
// Thread safety: pure function.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "results/csv_table.h"
#include "results/figure.h"
#include "results/run_data.h"

namespace fsdyn::results {

struct ViewRequest {
  std::string view = "auto";
  std::vector<std::string> channels;
  std::string x_channel;
  std::vector<double> times;
  double x_scale = 1, y_scale = 1;
  std::optional<Curve> reference;
  std::string reference_label, title, x_label, y_label;
  int width = 0, height = 0;  // 0: the view's default
};

// The view actually drawn for `runs` ("line", "map", "shapes", "surface"), or "" with a violation.
std::string resolve_view(const std::vector<RunData>& runs, const ViewRequest& r, FieldViolations& v);

// Violations use the library's field names ("channels", "times[1]", "kind", "view", ...).
std::optional<Figure> make_view(const std::vector<RunData>& runs, const ViewRequest& r, FieldViolations& v);

}  // namespace fsdyn::results
