#include "results/colour_map.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace fsdyn::results {

namespace {

template <std::size_t N>
Rgb interpolate(const std::array<Rgb, N>& stops, double f) {
  if (std::isnan(f)) return {0.6, 0.6, 0.6};
  f = std::clamp(f, 0.0, 1.0) * (N - 1);
  const std::size_t i = std::min<std::size_t>(static_cast<std::size_t>(f), N - 2);
  const double w = f - i;
  const Rgb& a = stops[i];
  const Rgb& b = stops[i + 1];
  return {a.r + w * (b.r - a.r), a.g + w * (b.g - a.g), a.b + w * (b.b - a.b)};
}

}  // namespace

Rgb palette(int i) {
  static const std::array<Rgb, 10> tab10 = {{{0.122, 0.467, 0.706}, {1.000, 0.498, 0.055}, {0.173, 0.627, 0.173},
                                             {0.839, 0.153, 0.157}, {0.580, 0.404, 0.741}, {0.549, 0.337, 0.294},
                                             {0.890, 0.467, 0.761}, {0.498, 0.498, 0.498}, {0.737, 0.741, 0.133},
                                             {0.090, 0.745, 0.812}}};
  return tab10[static_cast<std::size_t>(((i % 10) + 10) % 10)];
}

Rgb viridis(double f) {
  static const std::array<Rgb, 9> stops = {{{0.267, 0.005, 0.329}, {0.279, 0.175, 0.483}, {0.230, 0.322, 0.546},
                                            {0.173, 0.449, 0.558}, {0.128, 0.567, 0.551}, {0.153, 0.683, 0.503},
                                            {0.369, 0.789, 0.383}, {0.678, 0.864, 0.190}, {0.993, 0.906, 0.144}}};
  return interpolate(stops, f);
}

Rgb cool_warm(double f) {
  static const std::array<Rgb, 5> stops = {
      {{0.230, 0.299, 0.754}, {0.552, 0.690, 0.996}, {0.865, 0.865, 0.865}, {0.958, 0.604, 0.482}, {0.706, 0.016, 0.150}}};
  return interpolate(stops, f);
}

Rgb heat_colour(const HeatMap& h, double v) {
  if (std::isnan(v)) return viridis(NAN);
  if (h.map == HeatMap::Map::kDiverging) {
    const double m = std::max(std::abs(h.v_min), std::abs(h.v_max));
    return cool_warm(m > 0 ? 0.5 + 0.5 * v / m : 0.5);
  }
  const double span = h.v_max - h.v_min;
  return viridis(span > 0 ? (v - h.v_min) / span : 0.5);
}

}  // namespace fsdyn::results
