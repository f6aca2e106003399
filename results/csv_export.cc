#include "results/csv_export.h"

#include <cstdio>
#include <sstream>

namespace fsdyn::results {

std::string format_exact(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

std::string csv_text(const RunData& r) {
  std::ostringstream out;
  bool shared = !r.channels.empty();
  for (const auto& c : r.channels) shared = shared && c.t == r.channels.front().t;
  if (shared) {
    out << 't';
    for (const auto& c : r.channels) out << ',' << c.name;
    out << '\n';
    for (std::size_t k = 0; k < r.channels.front().t.size(); ++k) {
      out << format_exact(r.channels.front().t[k]);
      for (const auto& c : r.channels) out << ',' << format_exact(c.v[k]);
      out << '\n';
    }
    return out.str();
  }
  out << "channel,t,value\n";
  for (const auto& c : r.channels)
    for (std::size_t k = 0; k < c.t.size(); ++k) out << c.name << ',' << format_exact(c.t[k]) << ',' << format_exact(c.v[k]) << '\n';
  return out.str();
}

}  // namespace fsdyn::results
