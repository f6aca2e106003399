// observed_order(): the order of accuracy p that errors e_i at resolutions h_i show, e ~ C h^p, from the
// least-squares line through (log h_i, log e_i) (slope p). With two points it is the usual log ratio
// log(e_1 / e_2) / log(h_1 / h_2); with more it averages out the noise of any single pair. pairwise_orders()
// gives the ratio of each neighbouring pair, to print next to the fit (a fit over a pre-asymptotic coarse
// grid shows as a rising sequence).
//
// Bad input (fewer than two points, different lengths, a size or error that is not finite and > 0, all h
// equal) throws std::invalid_argument naming the argument and the rule.
#pragma once

#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace fsdyn::validation {

namespace detail {
inline void check_order_input(const std::vector<double>& h, const std::vector<double>& error) {
  if (h.size() != error.size())
    throw std::invalid_argument("observed_order: h and error must have the same length (" + std::to_string(h.size()) +
                                " and " + std::to_string(error.size()) + ")");
  if (h.size() < 2) throw std::invalid_argument("observed_order: h must hold at least 2 resolutions");
  for (std::size_t i = 0; i < h.size(); ++i) {
    if (!(std::isfinite(h[i]) && h[i] > 0))
      throw std::invalid_argument("observed_order: h[" + std::to_string(i) + "] must be finite and > 0");
    if (!(std::isfinite(error[i]) && error[i] > 0))
      throw std::invalid_argument("observed_order: error[" + std::to_string(i) + "] must be finite and > 0");
  }
}
}  // namespace detail

// Least-squares slope of log(error) against log(h).
inline double observed_order(const std::vector<double>& h, const std::vector<double>& error) {
  detail::check_order_input(h, error);
  const double n = double(h.size());
  double sx = 0, sy = 0;
  for (std::size_t i = 0; i < h.size(); ++i) sx += std::log(h[i]), sy += std::log(error[i]);
  const double mx = sx / n, my = sy / n;
  double sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < h.size(); ++i) {
    const double dx = std::log(h[i]) - mx;
    sxx += dx * dx;
    sxy += dx * (std::log(error[i]) - my);
  }
  if (!(sxx > 0)) throw std::invalid_argument("observed_order: h must hold at least 2 different resolutions");
  return sxy / sxx;
}

// log(e_i / e_{i+1}) / log(h_i / h_{i+1}) for each neighbouring pair.
inline std::vector<double> pairwise_orders(const std::vector<double>& h, const std::vector<double>& error) {
  detail::check_order_input(h, error);
  std::vector<double> p;
  for (std::size_t i = 0; i + 1 < h.size(); ++i) {
    if (h[i] == h[i + 1]) throw std::invalid_argument("observed_order: neighbouring h must differ");
    p.push_back(std::log(error[i] / error[i + 1]) / std::log(h[i] / h[i + 1]));
  }
  return p;
}

}  // namespace fsdyn::validation
