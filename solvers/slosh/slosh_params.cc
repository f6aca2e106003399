#include <algorithm>
#include <cmath>
#include <regex>

#include "solvers/slosh/slosh_params.h"
#include "solvers/slosh/surface_tension.h"

namespace fsdyn::slosh {
namespace {

void validate_profile(FieldViolations& v, const std::string& path, const ScalarProfile& p) {
  switch (p.kind) {
    case ScalarProfile::Kind::kConstant: v.require_finite(path + ".constant", p.value); break;
    case ScalarProfile::Kind::kSine:
      v.require_finite(path + ".sine.amplitude", p.amplitude);
      v.require_finite(path + ".sine.omega", p.omega);
      v.require_finite(path + ".sine.phase", p.phase);
      break;
    case ScalarProfile::Kind::kRamp:
      v.require_non_negative(path + ".ramp.start", p.start);
      v.require_positive(path + ".ramp.duration", p.duration);
      v.require_finite(path + ".ramp.final_value", p.final_value);
      break;
    case ScalarProfile::Kind::kTable: {
      if (p.times.size() < 2) v.add(path + ".table.times", "needs at least 2 entries, got " + std::to_string(p.times.size()));
      if (p.values.size() != p.times.size())
        v.add(path + ".table.values", "must have as many entries as times (" + std::to_string(p.times.size()) + "), got " +
                                          std::to_string(p.values.size()));
      for (std::size_t i = 0; i < p.times.size(); ++i) {
        const std::string ti = path + ".table.times[" + std::to_string(i) + "]";
        if (!v.require_finite(ti, p.times[i])) continue;
        if (i > 0 && std::isfinite(p.times[i - 1]) && !(p.times[i] > p.times[i - 1]))
          v.add(ti, "times must be strictly increasing, got " + FieldViolations::format(p.times[i]) + " after " +
                        FieldViolations::format(p.times[i - 1]));
      }
      for (std::size_t i = 0; i < p.values.size(); ++i)
        v.require_finite(path + ".table.values[" + std::to_string(i) + "]", p.values[i]);
      break;
    }
  }
}

}  // namespace

void SloshParams::validate(FieldViolations& v) const {
  const bool three_d = box.nz > 1;
  const char* cn[3] = {"grid.nx", "grid.ny", "grid.nz"};
  const char* ln[3] = {"box.length", "box.height", "box.width"};
  if (three_d) ln[1] = "box.width", ln[2] = "box.height";
  const int n[3] = {box.nx, box.ny, box.nz};
  const double h[3] = {box.dx, box.dy, box.dz};
  bool grid_ok = true;
  for (int d = 0; d < 3; ++d) {
    if (n[d] < (d == 2 ? 1 : 2) || n[d] > 100000) {
      v.add(cn[d], std::string("must be in [") + (d == 2 ? "1" : "2") + ", 100000], got " + std::to_string(n[d]));
      grid_ok = false;
    }
    if (!v.require_positive(ln[d], h[d])) grid_ok = false;
    else if (n[d] * h[d] > kMaxContainerSize) {
      v.add(ln[d], "must be <= " + FieldViolations::format(kMaxContainerSize) + " m (a larger container is a unit mistake; docs/slosh.md \"Ranges\"), got " +
                       FieldViolations::format(n[d] * h[d]));
      grid_ok = false;
    }
  }
  if (grid_ok && double(n[0]) * n[1] * n[2] > double(kMaxCells))
    v.add("grid", "at most " + std::to_string(kMaxCells) + " cells, got " + FieldViolations::format(double(n[0]) * n[1] * n[2]));
  if (grid_ok && geometry) {
    const auto& g = *geometry;
    if (g.box.nx != box.nx || g.box.ny != box.ny || g.box.nz != box.nz || g.cell_open.size() != box.cell_count())
      v.add("grid", "cut-cell geometry does not match the grid");
  }
  v.require_positive("liquid.density", liquid.density);
  v.require_non_negative("liquid.viscosity", liquid.viscosity);
  v.require_positive("gas.density", gas.density);
  v.require_non_negative("gas.viscosity", gas.viscosity);
  if (std::isfinite(liquid.density) && std::isfinite(gas.density) && gas.density > liquid.density)
    v.add("gas.density", "must not exceed liquid.density (" + FieldViolations::format(liquid.density) + "), got " +
                             FieldViolations::format(gas.density));
  if (v.require_non_negative("surface_tension", surface_tension) && surface_tension > 0 && grid_ok &&
      std::isfinite(liquid.density) && std::isfinite(gas.density) && std::isfinite(min_dt)) {
    // The capillary limit (Brackbill et al. 1992) on the finest spacing must leave room above min_dt.
    const double hmin = three_d ? std::min({h[0], h[1], h[2]}) : std::min(h[0], h[1]);
    const double dt_cap = capillary_dt(hmin, liquid.density, gas.density, surface_tension);
    if (dt_cap < min_dt)
      v.add("surface_tension", "the capillary time-step limit " + FieldViolations::format(dt_cap) +
                                   " s on this grid is below numerics.min_dt (" + FieldViolations::format(min_dt) +
                                   "); got " + FieldViolations::format(surface_tension) + " N/m");
  }

  if (!initial_volume_fraction.empty() && grid_ok && initial_volume_fraction.size() != box.cell_count())
    v.add("fill", "initial volume fraction has " + std::to_string(initial_volume_fraction.size()) +
                      " entries, the grid " + std::to_string(box.cell_count()));
  // Fill.
  const int vd = three_d ? 2 : 1;
  const double lo_v = box.origin[vd], hi_v = box.origin[vd] + n[vd] * h[vd];
  switch (fill.kind) {
    case Fill::Kind::kFull: break;
    case Fill::Kind::kLevel:
      if (v.require_finite("fill.depth", fill.level - lo_v) && grid_ok && (fill.level <= lo_v || fill.level >= hi_v))
        v.add("fill.depth", "must be in (0, " + FieldViolations::format(hi_v - lo_v) + ") (the container height), got " +
                                FieldViolations::format(fill.level - lo_v));
      v.require_finite("fill.wave_amplitude", fill.wave_amplitude);
      if (fill.wave_mode < 1) v.add("fill.wave_mode", "must be >= 1, got " + std::to_string(fill.wave_mode));
      if (std::isfinite(fill.wave_amplitude) && std::isfinite(fill.level) && grid_ok &&
          (fill.level - std::abs(fill.wave_amplitude) <= lo_v || fill.level + std::abs(fill.wave_amplitude) >= hi_v))
        v.add("fill.wave_amplitude", "the perturbed surface must stay inside the container");
      break;
    case Fill::Kind::kBlocks:
      if (fill.blocks.empty()) v.add("fill.blocks", "needs at least one block");
      for (std::size_t b = 0; b < fill.blocks.size(); ++b) {
        const std::string p = "fill.blocks[" + std::to_string(b) + "]";
        for (int d = 0; d < (three_d ? 3 : 2); ++d) {
          const char* ax[3] = {"x", "y", "z"};
          const bool a = v.require_finite(p + ".lo." + ax[d], fill.blocks[b].lo[d]);
          const bool c = v.require_finite(p + ".hi." + ax[d], fill.blocks[b].hi[d]);
          if (a && c && !(fill.blocks[b].hi[d] > fill.blocks[b].lo[d]))
            v.add(p + ".hi." + ax[d], "must be greater than lo." + std::string(ax[d]));
        }
      }
      break;
  }

  // Motion.
  for (int d = 0; d < 3; ++d) v.require_finite(std::string("motion.gravity.") + "xyz"[d], motion.gravity[d]);
  const char* tn[3] = {"motion.translation.x", "motion.translation.y", "motion.translation.z"};
  for (int d = 0; d < 3; ++d) validate_profile(v, tn[d], motion.acceleration[d]);
  if (motion.rotation == MotionSpec::Rotation::kSpin) {
    const double n2 = motion.spin_axis[0] * motion.spin_axis[0] + motion.spin_axis[1] * motion.spin_axis[1] +
                      motion.spin_axis[2] * motion.spin_axis[2];
    if (!(n2 > 0) || !std::isfinite(n2)) v.add("motion.spin.axis", "must be a finite non-zero vector");
    if (!three_d && (motion.spin_axis[0] != 0 || motion.spin_axis[1] != 0))
      v.add("motion.spin.axis", "a 2D run can only spin about z");
    for (int d = 0; d < 3; ++d) v.require_finite(std::string("motion.spin.axis_point.") + "xyz"[d], motion.axis_point[d]);
    validate_profile(v, "motion.spin.rate", motion.spin_rate);
  } else if (motion.rotation == MotionSpec::Rotation::kEuler) {
    if (!three_d) v.add("motion.euler", "Euler-angle motion needs a 3D grid (grid.nz > 1)");
    const char* en[3] = {"motion.euler.phi1", "motion.euler.phi2", "motion.euler.phi3"};
    for (int d = 0; d < 3; ++d) validate_profile(v, en[d], motion.euler[d]);
    for (int d = 0; d < 3; ++d) v.require_finite(std::string("motion.euler.origin.") + "xyz"[d], motion.axis_point[d]);
  }

  // Numerics and outputs.
  v.require_positive("end_time", end_time);
  if (v.require_finite("numerics.cfl", cfl) && !(cfl > 0 && cfl <= 0.5))
    v.add("numerics.cfl", "must be in (0, 0.5] (split VOF advection), got " + FieldViolations::format(cfl));
  v.require_positive("numerics.max_dt", max_dt);
  if (v.require_finite("numerics.pressure_tolerance", pressure_tolerance) &&
      !(pressure_tolerance > 0 && pressure_tolerance <= 1e-3))
    v.add("numerics.pressure_tolerance", "must be in (0, 1e-3], got " + FieldViolations::format(pressure_tolerance));
  if (max_pressure_iterations < 1 || max_pressure_iterations > 100000)
    v.add("numerics.max_pressure_iterations", "must be in [1, 100000], got " + std::to_string(max_pressure_iterations));
  if (max_steps < 1 || max_steps > 100'000'000)
    v.add("numerics.max_steps", "must be in [1, 100000000], got " + std::to_string(max_steps));
  if (threads < 0 || threads > 256) v.add("numerics.threads", "must be in [0, 256], got " + std::to_string(threads));
  v.require_non_negative("numerics.steady_tolerance", steady_tolerance);
  v.require_non_negative("output.sample_interval", sample_interval);
  v.require_non_negative("output.field_interval", field_interval);
  if (std::isfinite(end_time) && std::isfinite(field_interval) && field_interval > 0 && end_time / field_interval > 10000)
    v.add("output.field_interval", "would write more than 10000 field files");
  static const std::regex name_re("[a-z0-9_]+");
  for (std::size_t i = 0; i < probes.size(); ++i) {
    const std::string p = "probes[" + std::to_string(i) + "]";
    if (!std::regex_match(probes[i].name, name_re)) v.add(p + ".name", "must match [a-z0-9_]+, got \"" + probes[i].name + "\"");
    for (std::size_t j = 0; j < i; ++j)
      if (probes[j].name == probes[i].name) v.add(p + ".name", "duplicate probe name \"" + probes[i].name + "\"");
    if (v.require_finite(p + ".x", probes[i].x) && grid_ok &&
        (probes[i].x < box.origin[0] || probes[i].x > box.origin[0] + n[0] * h[0]))
      v.add(p + ".x", "must lie inside the container, got " + FieldViolations::format(probes[i].x));
    if (three_d && v.require_finite(p + ".y", probes[i].y) && grid_ok &&
        (probes[i].y < box.origin[1] || probes[i].y > box.origin[1] + n[1] * h[1]))
      v.add(p + ".y", "must lie inside the container, got " + FieldViolations::format(probes[i].y));
  }
}

}  // namespace fsdyn::slosh
