// Dam break of spec 7.3 B4 (column a x 2a in a 4a x 4a box) and its comparison with the Martin & Moyce
// (1952) surge front of tests/validation/data/martin_moyce_1952_surge_front.csv.
#pragma once

#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "solvers/slosh/slosh_solver.h"
#include "tests/validation/ghia.h"
#include "tests/slosh/test_cases.h"

namespace fsdyn::slosh::testing {

// Surge-front position Z = x/a on the bottom wall: liquid length of the bottom cell row.
inline double dam_front(const SloshSolver& s, double a) {
  const FlowGrid& g = s.grid();
  double len = 0;
  for (int i = 0; i < g.n(0); ++i) len += s.volume_fraction()[g.cell(i, 0, 0)] * g.h(0);
  return len / a;
}

// Runs the dam break on n x n cells to T = t sqrt(2 g / a) = t_end; returns (T, Z) at every step.
inline std::vector<std::pair<double, double>> run_dam_break(int n, double t_end, double a = 0.146,
                                                            double* volume_error = nullptr) {
  SloshSolver s(dam_break(a, n));
  const double ts = std::sqrt(2 * 9.81 / a);
  std::vector<std::pair<double, double>> out{{0, dam_front(s, a)}};
  double verr = 0;
  while (s.time() * ts < t_end) {
    if (!s.step(1)) break;
    out.emplace_back(s.time() * ts, dam_front(s, a));
    verr = std::max(verr, std::abs(s.diagnostics().volume_error));
  }
  if (volume_error) *volume_error = verr;
  return out;
}

// First T at which the computed front reaches Z (linear interpolation); -1 when it never does.
inline double time_at_front(const std::vector<std::pair<double, double>>& h, double z) {
  for (std::size_t i = 1; i < h.size(); ++i)
    if (h[i].second >= z && h[i - 1].second < z)
      return h[i - 1].first + (h[i].first - h[i - 1].first) * (z - h[i - 1].second) / (h[i].second - h[i - 1].second);
  return -1;
}

inline double front_at_time(const std::vector<std::pair<double, double>>& h, double t) {
  for (std::size_t i = 1; i < h.size(); ++i)
    if (h[i].first >= t)
      return h[i - 1].second + (h[i].second - h[i - 1].second) * (t - h[i - 1].first) / (h[i].first - h[i - 1].first);
  return h.back().second;
}

// Time lead of the simulation over the experiment at each Martin & Moyce point with 1.2 < Z < 3.8 (before
// the wall at Z = 4): T_exp - T_num(Z_exp).
inline std::vector<double> martin_moyce_leads(const std::vector<std::pair<double, double>>& h) {
  std::vector<double> leads;
  // The CSV's first column is the series (a in inches); columns 1, 2 are T, Z.
  std::ifstream in(FSDYN_VALIDATION_DATA_DIR "/martin_moyce_1952_surge_front.csv");
  std::string line;
  bool header = true;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (header) { header = false; continue; }
    double series, T, Z;
    if (std::sscanf(line.c_str(), "%lf,%lf,%lf", &series, &T, &Z) != 3) continue;
    if (Z <= 1.2 || Z >= 3.8) continue;
    const double tn = time_at_front(h, Z);
    if (tn >= 0) leads.push_back(T - tn);
  }
  return leads;
}

}  // namespace fsdyn::slosh::testing
