// Rendering a Figure with cairo (https://www.cairographics.org): PNG through an image surface, SVG and PDF
// through cairo's vector surfaces, all into memory, so the CLI writes files and the HTTP gateway answers with
// the same bytes. Drawing order: background, heat map, grid lines, layers (clipped to the plot rectangle),
// frame, ticks and tick labels, axis titles, title, colour bar, legend (top right inside the plot).
//
// Invariants: a PNG is width x height pixels (ARGB32, opaque white background); SVG and PDF pages are
// width x height points. Layout is PlotFrame's (plot_frame.h), so a sample (x, y) of a layer is drawn at
// canvas (frame.px(x), frame.py(y)).
// Thread safety: render() may run concurrently on different figures (cairo surfaces are per call).
#pragma once

#include <optional>
#include <string>

#include "results/figure.h"

namespace fsdyn::results {

enum class ImageFormat { kPng, kSvg, kPdf };

// "png", "svg", "pdf" (also by file extension: "plot.svg"); nullopt for anything else.
std::optional<ImageFormat> image_format_of(const std::string& name_or_path);
const char* mime_type(ImageFormat f);

// The encoded image. Throws std::runtime_error only when cairo fails (out of memory).
std::string render(const Figure& f, ImageFormat format);

// Where the legend entry of layer k (k-th labelled layer) puts its swatch line: canvas centre of the swatch.
// Tests look for the layer's colour there.
struct Point {
  double x = 0, y = 0;
};
Point legend_swatch(const Figure& f, int k);

}  // namespace fsdyn::results
