#include "client/history_format.h"

#include <fmt/format.h>

#include <algorithm>

#include "client/run_format.h"

namespace fsdyn::client {

bool shares_time_base(const fsdyn::v1::TimeHistory& h) {
  if (h.series_size() == 0) return false;
  const auto& t0 = h.series(0).t();
  for (const auto& s : h.series()) {
    if (s.t_size() != t0.size() || s.values_size() != s.t_size()) return false;
    if (!std::equal(s.t().begin(), s.t().end(), t0.begin())) return false;
  }
  return true;
}

std::string history_csv(const fsdyn::v1::TimeHistory& h) {
  std::string out;
  if (shares_time_base(h)) {
    out += "t";
    for (const auto& s : h.series()) out += "," + s.channel();
    out += "\n";
    const int n = h.series(0).t_size();
    for (int i = 0; i < n; ++i) {
      out += fmt::format("{:.17g}", h.series(0).t(i));
      for (const auto& s : h.series()) out += fmt::format(",{:.17g}", s.values(i));
      out += "\n";
    }
    return out;
  }
  out += "channel,t,value\n";
  for (const auto& s : h.series()) {
    const int n = std::min(s.t_size(), s.values_size());
    for (int i = 0; i < n; ++i) out += fmt::format("{},{:.17g},{:.17g}\n", s.channel(), s.t(i), s.values(i));
  }
  return out;
}

std::string history_json(const fsdyn::v1::TimeHistory& h) { return to_json(h); }

}  // namespace fsdyn::client
