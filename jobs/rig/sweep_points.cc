#include "jobs/rig/sweep_points.h"

#include <cstring>

#include "jobs/rig/spec_convert.h"
#include "solvers/rig/sweep.h"

namespace fsdyn::jobs {
namespace {

constexpr int kRowNumbers = 7;  // values[2], max_real_part, verdict, hessian_index, max_abs_lambda, contact time

fsdyn::rig::SweepParams params_of(const fsdyn::v1::RunSpec& spec) {
  FieldViolations v;
  fsdyn::rig::SweepParams s;
  rig_spec::to_sweep_params(spec.sweep(), v, &s);
  return s;
}

std::string encode(const fsdyn::rig::SweepPoint& p) {
  const double n[kRowNumbers] = {p.values[0], p.values[1], p.max_real_part, static_cast<double>(p.verdict),
                                 static_cast<double>(p.hessian_index), p.max_abs_lambda, p.collar_contact_time};
  return std::string(reinterpret_cast<const char*>(n), sizeof n);
}

bool decode(const std::string& row, fsdyn::rig::SweepPoint* p) {
  double n[kRowNumbers];
  if (row.size() != sizeof n) return false;
  std::memcpy(n, row.data(), sizeof n);
  p->values[0] = n[0];
  p->values[1] = n[1];
  p->max_real_part = n[2];
  p->verdict = static_cast<int>(n[3]);
  p->hessian_index = static_cast<int>(n[4]);
  p->max_abs_lambda = n[5];
  p->collar_contact_time = n[6];
  return p->verdict >= -1 && p->verdict <= 2;
}

}  // namespace

int64_t sweep_point_count(const fsdyn::v1::RunSpec& spec) { return fsdyn::rig::sweep_point_count(params_of(spec)); }

std::string evaluate_sweep_point(const fsdyn::v1::RunSpec& spec, int64_t index) {
  return encode(fsdyn::rig::evaluate_sweep_point(params_of(spec), index));
}

SolverOutcome gather_sweep(const fsdyn::v1::RunSpec& spec, const std::vector<std::pair<int64_t, std::string>>& rows,
                           double wall_seconds, SolverContext& ctx) {
  const fsdyn::rig::SweepParams s = params_of(spec);
  const int64_t n = fsdyn::rig::sweep_point_count(s);
  std::vector<fsdyn::rig::SweepPoint> points(static_cast<std::size_t>(n));
  std::vector<bool> seen(static_cast<std::size_t>(n), false);
  for (const auto& [index, row] : rows) {
    if (index < 0 || index >= n || !decode(row, &points[static_cast<std::size_t>(index)]))
      return SolverOutcome::failed("INTERNAL", "sweep point " + std::to_string(index) + " is malformed", 0, 0);
    seen[static_cast<std::size_t>(index)] = true;
  }
  for (int64_t i = 0; i < n; ++i)
    if (!seen[static_cast<std::size_t>(i)])
      return SolverOutcome::failed("INTERNAL", "sweep point " + std::to_string(i) + " was never stored", 0, 0);
  return fsdyn::rig::record_sweep(s, points, wall_seconds, false, ctx);
}

}  // namespace fsdyn::jobs
