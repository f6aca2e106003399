// Reads the Ghia, Ghia & Shin (1982) centreline tables of tests/validation/data/ and samples a computed
// centreline profile at their points (linear interpolation between cell centres).
#pragma once

#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "solvers/slosh/slosh_solver.h"

namespace fsdyn::slosh::testing {

// (y, u) pairs of column `column` (1: Re 100, 2: Re 400, 3: Re 1000) of the u-centreline file.
inline std::vector<std::pair<double, double>> read_csv_columns(const std::string& path, int column) {
  std::vector<std::pair<double, double>> out;
  std::ifstream in(path);
  std::string line;
  bool header = true;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (header) { header = false; continue; }
    std::stringstream ss(line);
    std::string cell;
    std::vector<double> v;
    while (std::getline(ss, cell, ',')) v.push_back(std::stod(cell));
    if (int(v.size()) > column) out.emplace_back(v[0], v[column]);
  }
  return out;
}

// u(x = 0.5, y) of a unit cavity on n x n cells (n even): faces at x = 0.5 carry u directly.
inline double cavity_u_centreline(const SloshSolver& s, double y) {
  const FlowGrid& g = s.grid();
  const int n = g.n(1), i = g.n(0) / 2;
  const double f = y * n - 0.5;
  if (f <= 0) return s.velocity(0)[g.face(0, i, 0, 0)] * (y * n / 0.5);  // towards the wall u = 0
  if (f >= n - 1) {
    const double ut = s.velocity(0)[g.face(0, i, n - 1, 0)], w = (y * n - (n - 0.5)) / 0.5;
    return (1 - w) * ut + w * 1.0;  // towards the lid u = 1
  }
  const int j = int(f);
  const double w = f - j;
  return (1 - w) * s.velocity(0)[g.face(0, i, j, 0)] + w * s.velocity(0)[g.face(0, i, j + 1, 0)];
}

inline double cavity_v_centreline(const SloshSolver& s, double x) {
  const FlowGrid& g = s.grid();
  const int n = g.n(0), j = g.n(1) / 2;
  const double f = x * n - 0.5;
  if (f <= 0) return s.velocity(1)[g.face(1, 0, j, 0)] * (x * n / 0.5);
  if (f >= n - 1) return s.velocity(1)[g.face(1, n - 1, j, 0)] * (1 - (x * n - (n - 0.5)) / 0.5);
  const int i = int(f);
  const double w = f - i;
  return (1 - w) * s.velocity(1)[g.face(1, i, j, 0)] + w * s.velocity(1)[g.face(1, i + 1, j, 0)];
}

}  // namespace fsdyn::slosh::testing
