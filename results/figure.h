// Figure is the plotting model: what one picture shows, independent of how it is drawn (render.h). A figure
// has one pair of axes with titles (units included by whoever builds it), any number of layers (lines,
// markers or both, several runs overlaid), an optional heat map under them with a colour bar, and a legend
// of the labelled layers.
//
// Invariants: x and y of a layer have the same length; a NaN in x or y lifts the pen (a polyline may be
// several pieces, e.g. the elements of a beam); a heat map's values are ny rows of nx cells, row 0 at y0.
// Thread safety: plain values.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace fsdyn::results {

struct Rgb {
  double r = 0, g = 0, b = 0;  // [0, 1]
  bool operator==(const Rgb&) const = default;
};

// Distinguishable line colours (the "tab10" palette of matplotlib, after Tableau): colour i of a figure.
Rgb palette(int i);

enum class Mark { kLine, kMarkers, kLineAndMarkers };

struct Layer {
  std::string label;  // legend entry; empty = not in the legend
  std::vector<double> x, y;
  Rgb colour;
  Mark mark = Mark::kLine;
  double line_width = 1.5;    // px
  double marker_radius = 3.5; // px, open circles
  bool dashed = false;
};

// Cell-centred values on a regular grid (a stability map, a volume-fraction slice).
struct HeatMap {
  int nx = 0, ny = 0;
  double x0 = 0, x1 = 1, y0 = 0, y1 = 1;  // outer edges of the cell grid
  std::vector<double> values;             // ny * nx, index j * nx + i; NaN = no value (drawn grey)
  std::string value_label;                // colour-bar title with unit
  double v_min = 0, v_max = 1;            // colour range (values outside are clamped)
  enum class Map { kSequential, kDiverging } map = Map::kSequential;  // diverging: centred on 0
};

struct Figure {
  int width = 800, height = 500;  // px (PNG) or pt (SVG, PDF)
  std::string title;
  std::string x_label, y_label;   // axis titles, e.g. "t (s)"
  std::vector<Layer> layers;
  std::optional<HeatMap> heat_map;
  bool equal_aspect = false;      // one unit of x is as long as one unit of y (beam shapes, tank slices)
  std::optional<double> x_min, x_max, y_min, y_max;  // fixed data ranges; unset = from the data
};

}  // namespace fsdyn::results
