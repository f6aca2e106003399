#include "solvers/slosh/vtk_writer.h"

#include <cstdio>
#include <fstream>

namespace fsdyn::slosh {

bool write_vti(const std::string& path, const FlowGrid& g, const CellFieldSet& f) {
  std::ofstream os(path);
  if (!os) return false;
  os.precision(9);
  os << "<?xml version=\"1.0\"?>\n<VTKFile type=\"ImageData\" version=\"0.1\" byte_order=\"LittleEndian\">\n";
  os << "<ImageData WholeExtent=\"0 " << g.n(0) << " 0 " << g.n(1) << " 0 " << (g.dim() == 3 ? g.n(2) : 0)
     << "\" Origin=\"" << g.origin(0) << " " << g.origin(1) << " " << (g.dim() == 3 ? g.origin(2) : 0.0)
     << "\" Spacing=\"" << g.h(0) << " " << g.h(1) << " " << g.h(2) << "\">\n";
  os << "<Piece Extent=\"0 " << g.n(0) << " 0 " << g.n(1) << " 0 " << (g.dim() == 3 ? g.n(2) : 0) << "\">\n";
  os << "<CellData Scalars=\"volume_fraction\" Vectors=\"velocity\">\n";
  auto scalar = [&](const char* name, const std::vector<double>* v) {
    if (!v) return;
    os << "<DataArray type=\"Float64\" Name=\"" << name << "\" format=\"ascii\">\n";
    for (double x : *v) os << x << ' ';
    os << "\n</DataArray>\n";
  };
  scalar("volume_fraction", f.volume_fraction);
  scalar("pressure", f.pressure);
  if (f.velocity[0]) {
    os << "<DataArray type=\"Float64\" Name=\"velocity\" NumberOfComponents=\"3\" format=\"ascii\">\n";
    for (std::size_t q = 0; q < g.cell_count(); ++q)
      for (int d = 0; d < 3; ++d) os << (f.velocity[d] ? (*f.velocity[d])[q] : 0.0) << ' ';
    os << "\n</DataArray>\n";
  }
  os << "</CellData>\n</Piece>\n</ImageData>\n</VTKFile>\n";
  return bool(os);
}

bool write_pvd(const std::string& path, const std::vector<std::pair<double, std::string>>& entries) {
  std::ofstream os(path);
  if (!os) return false;
  os.precision(12);
  os << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
     << "<Collection>\n";
  for (const auto& [t, file] : entries)
    os << "<DataSet timestep=\"" << t << "\" group=\"\" part=\"0\" file=\"" << file << "\"/>\n";
  os << "</Collection>\n</VTKFile>\n";
  return bool(os);
}

}  // namespace fsdyn::slosh
