#include "results/vti_image.h"

#include <cmath>
#include <sstream>

namespace fsdyn::results {

namespace {

// Value of attribute `name` in the first tag starting with `<tag` at or after `from`.
std::optional<std::string> attribute(const std::string& xml, const std::string& tag, const std::string& name,
                                     std::size_t from = 0, std::size_t* tag_end = nullptr) {
  const std::size_t a = xml.find("<" + tag, from);
  if (a == std::string::npos) return std::nullopt;
  const std::size_t e = xml.find('>', a);
  if (e == std::string::npos) return std::nullopt;
  if (tag_end) *tag_end = e + 1;
  const std::string t = xml.substr(a, e - a);
  const std::size_t p = t.find(" " + name + "=\"");
  if (p == std::string::npos) return std::nullopt;
  const std::size_t q = p + name.size() + 3;
  const std::size_t r = t.find('"', q);
  return r == std::string::npos ? std::nullopt : std::optional<std::string>(t.substr(q, r - q));
}

}  // namespace

std::optional<VtiImage> parse_vti(const std::string& xml, const std::string& field, FieldViolations& v) {
  VtiImage img;
  const auto extent = attribute(xml, "ImageData", "WholeExtent");
  const auto origin = attribute(xml, "ImageData", "Origin");
  const auto spacing = attribute(xml, "ImageData", "Spacing");
  if (!extent || !origin || !spacing) {
    v.add(field, "not a VTK ImageData file (no ImageData element with WholeExtent, Origin and Spacing)");
    return std::nullopt;
  }
  int e[6];
  std::istringstream es(*extent), os(*origin), ss(*spacing);
  for (int& x : e) es >> x;
  for (double& x : img.origin) os >> x;
  for (double& x : img.spacing) ss >> x;
  if (!es || !os || !ss) {
    v.add(field, "malformed WholeExtent, Origin or Spacing");
    return std::nullopt;
  }
  for (int d = 0; d < 3; ++d) img.n[d] = std::max(e[2 * d + 1] - e[2 * d], 1);
  const std::size_t cells = static_cast<std::size_t>(img.n[0]) * img.n[1] * img.n[2];
  std::size_t pos = 0;
  while (true) {
    std::size_t body = 0;
    const std::size_t at = xml.find("<DataArray", pos);
    if (at == std::string::npos) break;
    const auto name = attribute(xml, "DataArray", "Name", at, &body);
    const auto format = attribute(xml, "DataArray", "format", at);
    const auto comps = attribute(xml, "DataArray", "NumberOfComponents", at);
    const std::size_t end = xml.find("</DataArray>", body);
    if (!name || end == std::string::npos) {
      v.add(field, "malformed DataArray");
      return std::nullopt;
    }
    pos = end;
    if (comps && *comps != "1") continue;  // vectors (velocity) are not read
    if (!format || *format != "ascii") {
      v.add(field, "DataArray " + *name + " is not format=\"ascii\"");
      return std::nullopt;
    }
    std::vector<double> values;
    values.reserve(cells);
    std::istringstream in(xml.substr(body, end - body));
    double x;
    while (in >> x) values.push_back(x);
    if (values.size() != cells) {
      v.add(field, "DataArray " + *name + " has " + std::to_string(values.size()) + " values for " + std::to_string(cells) + " cells");
      return std::nullopt;
    }
    img.cell_data[*name] = std::move(values);
  }
  return img;
}

}  // namespace fsdyn::results
