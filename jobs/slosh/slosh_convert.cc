#include "jobs/slosh/slosh_convert.h"

#include <algorithm>
#include <cmath>

#include "jobs/proto_vector.h"
#include "solvers/common/physical_constants.h"
#include "solvers/common/unset.h"

namespace fsdyn::slosh {

ScalarProfile to_profile(const fsdyn::v1::Profile& p) {
  switch (p.kind_case()) {
    case fsdyn::v1::Profile::kConstant: return ScalarProfile::constant(p.constant());
    case fsdyn::v1::Profile::kSine:
      return ScalarProfile::sine(p.sine().amplitude(), p.sine().omega(), p.sine().phase(), p.sine().offset());
    case fsdyn::v1::Profile::kRamp:
      return ScalarProfile::ramp(p.ramp().start(), p.ramp().duration(), p.ramp().final_value());
    case fsdyn::v1::Profile::kTable: {
      ScalarProfile t;  // validated before use; the table's slopes are built only when it is well formed
      t.kind = ScalarProfile::Kind::kTable;
      t.times.assign(p.table().times().begin(), p.table().times().end());
      t.values.assign(p.table().values().begin(), p.table().values().end());
      bool ok = t.times.size() >= 2 && t.times.size() == t.values.size();
      for (std::size_t i = 0; ok && i < t.times.size(); ++i)
        ok = std::isfinite(t.times[i]) && std::isfinite(t.values[i]) && (i == 0 || t.times[i] > t.times[i - 1]);
      return ok ? ScalarProfile::table(t.times, t.values) : t;
    }
    case fsdyn::v1::Profile::KIND_NOT_SET: break;
  }
  return ScalarProfile::constant(0);
}

namespace {
fsdyn::slosh::Vec3 vec(const fsdyn::v1::Vector3& v) { return jobs::to_vec3<fsdyn::slosh::Vec3>(v); }
}  // namespace

fsdyn::slosh::SloshParams to_params(const fsdyn::v1::SloshSpec& spec) {
  using namespace fsdyn::slosh;
  SloshParams p;
  const auto& box = spec.box();
  const auto& g = spec.grid();
  const bool three_d = g.nz() > 1;
  p.box.nx = g.nx();
  p.box.ny = g.ny();
  p.box.nz = three_d ? g.nz() : 1;
  const double width = box.width() > 0 || three_d ? box.width() : 1.0;
  p.box.dx = g.nx() > 0 ? box.length() / g.nx() : box.length();
  if (three_d) {
    p.box.dy = g.ny() > 0 ? width / g.ny() : width;
    p.box.dz = box.height() / g.nz();
  } else {
    p.box.dy = g.ny() > 0 ? box.height() / g.ny() : box.height();
    p.box.dz = width;
  }
  if (spec.has_liquid()) p.liquid = {spec.liquid().density(), spec.liquid().viscosity()};
  if (spec.has_gas()) p.gas = {spec.gas().density(), spec.gas().viscosity()};
  p.surface_tension = spec.surface_tension();

  const auto& f = spec.fill();
  if (f.full()) {
    p.fill.kind = Fill::Kind::kFull;
  } else if (f.blocks_size() > 0) {
    p.fill.kind = Fill::Kind::kBlocks;
    for (const auto& b : f.blocks()) p.fill.blocks.push_back({vec(b.lo()), vec(b.hi())});
    if (!three_d)
      for (auto& b : p.fill.blocks) { b.lo[2] = -1; b.hi[2] = 1; }
  } else {
    p.fill.kind = Fill::Kind::kLevel;
    p.fill.level = f.depth();
    p.fill.wave_amplitude = f.wave_amplitude();
    p.fill.wave_mode = unset_or(f.wave_mode(), p.fill.wave_mode);
  }

  const auto& m = spec.motion();
  p.motion.gravity = m.has_gravity() ? vec(m.gravity()) : (three_d ? Vec3{0, 0, -kStandardGravity} : Vec3{0, -kStandardGravity, 0});
  p.motion.acceleration = {to_profile(m.translation().x()), to_profile(m.translation().y()),
                           to_profile(m.translation().z())};
  if (m.has_spin()) {
    p.motion.rotation = MotionSpec::Rotation::kSpin;
    p.motion.spin_axis = m.spin().has_axis() ? vec(m.spin().axis()) : Vec3{0, 0, 1};
    p.motion.axis_point = vec(m.spin().axis_point());
    p.motion.spin_rate = to_profile(m.spin().rate());
  } else if (m.has_euler()) {
    p.motion.rotation = MotionSpec::Rotation::kEuler;
    p.motion.euler = {to_profile(m.euler().phi1()), to_profile(m.euler().phi2()), to_profile(m.euler().phi3())};
    p.motion.axis_point = vec(m.euler().origin());
  }

  for (const auto& pr : spec.probes()) p.probes.push_back({pr.name(), pr.x(), pr.y()});
  const fsdyn::v1::WallSpec* walls[6] = {&spec.walls().x_min(), &spec.walls().x_max(), &spec.walls().y_min(),
                                         &spec.walls().y_max(), &spec.walls().z_min(), &spec.walls().z_max()};
  for (int w = 0; w < 6; ++w) p.walls[w] = {!walls[w]->free_slip(), vec(walls[w]->velocity())};

  const auto& n = spec.numerics();
  p.end_time = spec.end_time();
  // Unset: the defaults of SloshParams (solvers/slosh/slosh_params.h).
  p.cfl = unset_or(n.cfl(), p.cfl);
  p.max_dt = unset_or(n.max_dt(), p.max_dt);
  p.pressure_tolerance = unset_or(n.pressure_tolerance(), p.pressure_tolerance);
  p.max_pressure_iterations = unset_or(n.max_pressure_iterations(), p.max_pressure_iterations);
  p.max_steps = unset_or(n.max_steps(), p.max_steps);
  p.threads = std::max(n.threads(), 0);  // 0: automatic (solvers/slosh/thread_policy.h)
  p.steady_tolerance = n.steady_tolerance();
  p.sample_interval = spec.output().sample_interval();
  p.field_interval = spec.output().field_interval();
  return p;
}

}  // namespace fsdyn::slosh
