// Reading a rendered PNG back with cairo's own PNG reader (cairo_image_surface_create_from_png_stream) to
// look at single pixels: the tests' independent check of where the renderer put things.
#pragma once

#include <cairo.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>

#include "results/figure.h"

namespace fsdyn::results::testing {

class PngProbe {
 public:
  explicit PngProbe(const std::string& png) : data_(png) {
    surface_ = cairo_image_surface_create_from_png_stream(&PngProbe::read, this);
  }
  ~PngProbe() { cairo_surface_destroy(surface_); }
  bool ok() const { return cairo_surface_status(surface_) == CAIRO_STATUS_SUCCESS; }
  int width() const { return cairo_image_surface_get_width(surface_); }
  int height() const { return cairo_image_surface_get_height(surface_); }

  Rgb pixel(int x, int y) const {
    cairo_surface_flush(surface_);
    const unsigned char* row = cairo_image_surface_get_data(surface_) + y * cairo_image_surface_get_stride(surface_);
    uint32_t p;
    std::memcpy(&p, row + 4 * x, 4);  // ARGB32 (or RGB24), native endian, opaque here
    return {((p >> 16) & 0xff) / 255.0, ((p >> 8) & 0xff) / 255.0, (p & 0xff) / 255.0};
  }
  // Smallest colour distance (max over channels) to `c` in the (2r+1)^2 block around canvas point (x, y).
  double nearest(double x, double y, const Rgb& c, int r = 1) const {
    double best = 1;
    const int cx = static_cast<int>(std::floor(x)), cy = static_cast<int>(std::floor(y));
    for (int j = cy - r; j <= cy + r; ++j)
      for (int i = cx - r; i <= cx + r; ++i) {
        if (i < 0 || j < 0 || i >= width() || j >= height()) continue;
        const Rgb p = pixel(i, j);
        best = std::min(best, std::max({std::abs(p.r - c.r), std::abs(p.g - c.g), std::abs(p.b - c.b)}));
      }
    return best;
  }

 private:
  static cairo_status_t read(void* closure, unsigned char* out, unsigned int length) {
    auto* self = static_cast<PngProbe*>(closure);
    if (self->pos_ + length > self->data_.size()) return CAIRO_STATUS_READ_ERROR;
    std::memcpy(out, self->data_.data() + self->pos_, length);
    self->pos_ += length;
    return CAIRO_STATUS_SUCCESS;
  }
  std::string data_;
  std::size_t pos_ = 0;
  cairo_surface_t* surface_ = nullptr;
};

}  // namespace fsdyn::results::testing
