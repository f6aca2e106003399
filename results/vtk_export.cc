#include "results/vtk_export.h"

#include <cmath>
#include <filesystem>
#include <fstream>

#include "results/beam_shapes.h"
#include "results/csv_export.h"

namespace fsdyn::results {

namespace {

std::string join(const std::vector<double>& v) {
  std::string s;
  for (double x : v) {
    if (!s.empty()) s += ' ';
    s += format_exact(x);
  }
  return s;
}

std::string data_array(const std::string& name, int components, const std::vector<double>& v) {
  return "<DataArray type=\"Float64\" Name=\"" + name + "\" NumberOfComponents=\"" + std::to_string(components) +
         "\" format=\"ascii\">\n" + join(v) + "\n</DataArray>\n";
}

std::string polydata(const std::vector<double>& points, const std::vector<std::vector<int>>& lines,
                     const std::string& point_data, const std::string& cell_data) {
  std::string conn, offsets;
  int off = 0;
  for (const auto& l : lines) {
    for (int p : l) conn += std::to_string(p) + " ";
    off += static_cast<int>(l.size());
    offsets += std::to_string(off) + " ";
  }
  std::string s = "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\">\n<PolyData>\n";
  s += "<Piece NumberOfPoints=\"" + std::to_string(points.size() / 3) + "\" NumberOfVerts=\"0\" NumberOfLines=\"" +
       std::to_string(lines.size()) + "\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n";
  s += "<Points>\n" + data_array("Points", 3, points) + "</Points>\n";
  s += "<Lines>\n<DataArray type=\"Int32\" Name=\"connectivity\" format=\"ascii\">\n" + conn +
       "\n</DataArray>\n<DataArray type=\"Int32\" Name=\"offsets\" format=\"ascii\">\n" + offsets + "\n</DataArray>\n</Lines>\n";
  if (!point_data.empty()) s += "<PointData>\n" + point_data + "</PointData>\n";
  if (!cell_data.empty()) s += "<CellData>\n" + cell_data + "</CellData>\n";
  s += "</Piece>\n</PolyData>\n</VTKFile>\n";
  return s;
}

std::vector<std::size_t> kept_samples(std::size_t n, int stride) {
  std::vector<std::size_t> k;
  for (std::size_t i = 0; i < n; i += static_cast<std::size_t>(stride)) k.push_back(i);
  if (n > 0 && k.back() != n - 1) k.push_back(n - 1);
  return k;
}

}  // namespace

std::optional<VtkExport> write_vtk(const RunData& r, const std::string& dir, const std::string& stem, int stride,
                                   FieldViolations& v) {
  if (stride < 1) v.add("stride", "must be >= 1, got " + std::to_string(stride));
  const std::string& kind = r.run.kind();
  if (kind != "swim" && kind != "slosh" && kind != "sweep")
    v.add("format", "a " + kind + " run has no fields or shapes to export as VTK; use hdf5 or csv");
  if (!v.empty()) return std::nullopt;
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  VtkExport out;
  std::vector<std::pair<double, std::string>> entries;
  auto write = [&](const std::string& name, const std::string& text) {
    const auto path = (std::filesystem::path(dir) / name).string();
    std::ofstream f(path, std::ios::binary);
    f << text;
    if (!f) {
      v.add("output", "cannot write " + path);
      return false;
    }
    out.files.push_back(path);
    return true;
  };

  if (kind == "swim") {
    const int n = element_count(r);
    if (n < 2) {
      v.add("history", "the run has no element channels x_k, y_k, theta_k");
      return std::nullopt;
    }
    const auto& t = r.find("x_1")->t;
    for (std::size_t i : kept_samples(t.size(), stride)) {
      const BeamShape s = shape_at(r, t[i]);
      const double dl = element_length(s);
      std::vector<double> pts, theta, d1, d2;
      std::vector<std::vector<int>> lines;
      for (int e = 0; e < n; ++e) {
        const double c = std::cos(s.theta[e]), sn = std::sin(s.theta[e]);
        pts.insert(pts.end(), {s.x[e] - 0.5 * dl * c, s.y[e] - 0.5 * dl * sn, 0, s.x[e] + 0.5 * dl * c, s.y[e] + 0.5 * dl * sn, 0});
        lines.push_back({2 * e, 2 * e + 1});
        theta.push_back(s.theta[e]);
        d1.insert(d1.end(), {c, sn, 0});
        d2.insert(d2.end(), {-sn, c, 0});
      }
      const std::string name = stem + "_" + std::to_string(entries.size()) + ".vtp";
      if (!write(name, polydata(pts, lines, "", data_array("theta", 1, theta) + data_array("d1", 3, d1) + data_array("d2", 3, d2))))
        return std::nullopt;
      entries.emplace_back(t[i], name);
    }
  } else if (kind == "slosh") {
    const auto probes = probes_by_x(r.run);
    std::vector<const ChannelData*> cols;
    for (const auto& p : probes)
      if (const ChannelData* c = r.find(p.second)) cols.push_back(c);
    if (cols.size() < 2 || cols.size() != probes.size()) {
      v.add("format", "VTK free-surface profiles need at least 2 probes with samples (slosh.probes)");
      return std::nullopt;
    }
    const auto& t = cols.front()->t;
    for (std::size_t i : kept_samples(t.size(), stride)) {
      std::vector<double> pts, h;
      std::vector<int> line;
      for (std::size_t p = 0; p < cols.size(); ++p) {
        pts.insert(pts.end(), {probes[p].first, cols[p]->v[i], 0});
        h.push_back(cols[p]->v[i]);
        line.push_back(static_cast<int>(p));
      }
      const std::string name = stem + "_" + std::to_string(entries.size()) + ".vtp";
      if (!write(name, polydata(pts, {line}, data_array("height", 1, h), ""))) return std::nullopt;
      entries.emplace_back(t[i], name);
    }
  } else {
    const auto& axes = r.run.spec().sweep().axes();
    const ChannelData* mrp = r.find("max_real_part");
    const ChannelData* verdict = r.find("verdict");
    const int n1 = axes.empty() ? 0 : std::max(axes[0].count(), 1), n2 = axes.size() > 1 ? std::max(axes[1].count(), 1) : 1;
    if (!mrp || !verdict || axes.empty() || mrp->v.size() != static_cast<std::size_t>(n1) * n2) {
      v.add("history", "the sweep's stored points do not match its axes");
      return std::nullopt;
    }
    // VTK point order is x fastest; the sweep stores the second axis fastest: transpose.
    std::vector<double> m, vd;
    for (int j = 0; j < n2; ++j)
      for (int i = 0; i < n1; ++i) m.push_back(mrp->v[i * n2 + j]), vd.push_back(verdict->v[i * n2 + j]);
    // Origin and spacing from the stored (SI) parameter values; the spec's from/to may be in the case's units.
    const ChannelData* p1 = r.find("param1");
    const ChannelData* p2 = r.find("param2");
    const double x0 = p1 ? p1->v.front() : 0, y0 = p2 ? p2->v.front() : 0;
    const double dx = p1 && n1 > 1 ? (p1->v[static_cast<std::size_t>(n1 - 1) * n2] - x0) / (n1 - 1) : 1.0;
    const double dy = p2 && n2 > 1 ? (p2->v[static_cast<std::size_t>(n2 - 1)] - y0) / (n2 - 1) : 1.0;
    const std::string s = "<?xml version=\"1.0\"?>\n<VTKFile type=\"ImageData\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
                          "<ImageData WholeExtent=\"0 " + std::to_string(n1 - 1) + " 0 " + std::to_string(n2 - 1) +
                          " 0 0\" Origin=\"" + format_exact(x0) + " " + format_exact(y0) + " 0\" Spacing=\"" +
                          format_exact(dx) + " " + format_exact(dy) + " 1\">\n<Piece Extent=\"0 " +
                          std::to_string(n1 - 1) + " 0 " + std::to_string(n2 - 1) + " 0 0\">\n<PointData Scalars=\"max_real_part\">\n" +
                          data_array("max_real_part", 1, m) + data_array("verdict", 1, vd) +
                          "</PointData>\n</Piece>\n</ImageData>\n</VTKFile>\n";
    const std::string name = stem + "_0.vti";
    if (!write(name, s)) return std::nullopt;
    entries.emplace_back(0.0, name);
  }
  std::string pvd = "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n<Collection>\n";
  for (const auto& [t, f] : entries)
    pvd += "<DataSet timestep=\"" + format_exact(t) + "\" group=\"\" part=\"0\" file=\"" + f + "\"/>\n";
  pvd += "</Collection>\n</VTKFile>\n";
  out.pvd = (std::filesystem::path(dir) / (stem + ".pvd")).string();
  std::ofstream f(out.pvd, std::ios::binary);
  f << pvd;
  if (!f) {
    v.add("output", "cannot write " + out.pvd);
    return std::nullopt;
  }
  return out;
}

}  // namespace fsdyn::results
