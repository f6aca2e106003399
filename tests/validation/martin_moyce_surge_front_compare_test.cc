// `compare` on a real slosh run (issue 9, "What must be true"): the dam break of Martin and Moyce (1952),
// column a x 2a (a = 0.146 m, n^2 = 2) in a long tank (martin_moyce_probe_row.json beside this file: 96 x 29
// cells, a probe at every cell centre), run through the slosh job into a MemoryContext, its surge front
// derived from the probe row (results/run_data.h surge_front), scaled to T = t sqrt(2 g / a), Z = x / a and
// compared with tests/validation/data/martin_moyce_1952_surge_front.csv, series a = 2.25 in (15 points, 9
// inside the run's T <= 5.6), after one fitted time shift.
//
// Reference (tests/validation/data/README.md): simulations lead the experiment by a near-constant 0.2-0.3 in
// T (gate release); compare after one fitted time shift (docs/slosh.md B4: fsdyn leads by 0.136-0.261 on
// 48^2; interFoam by ~0.21 on 160^2). So the shift must lie in [0.2, 0.35] (0.05 of grid allowance on the
// README's range) and, after it, the front must match to an RMS of at most 0.15 in Z (2 % of the 8 covered).
// Measured: shift 0.304, RMS 0.094. Label validation (about 3 s of CPU).
#include <gtest/gtest.h>

#include <google/protobuf/util/json_util.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "jobs/kinds.h"
#include "results/compare.h"
#include "results/csv_table.h"
#include "results/run_data.h"
#include "solvers/common/memory_context.h"

namespace fsdyn::results {
namespace {

std::string read(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(SurgeFrontValidation, MartinMoyceShiftAndError) {
  fsdyn::v1::RunSpec spec;
  ASSERT_TRUE(google::protobuf::util::JsonStringToMessage(read(FSDYN_VALIDATION_DIR "/martin_moyce_probe_row.json"), &spec).ok());
  const jobs::JobKind* kind = jobs::find_job_kind(spec.kind_case());
  ASSERT_NE(kind, nullptr);
  FieldViolations bad;
  kind->validate(spec, bad);
  ASSERT_TRUE(bad.empty()) << bad.list().front().field << ": " << bad.list().front().description;
  MemoryContext ctx;
  const SolverOutcome outcome = kind->run(spec, ctx);
  ASSERT_EQ(outcome.status, SolverStatus::kCompleted) << outcome.message;

  // The run as the server would return it (GetRun + ReadTimeHistory).
  fsdyn::v1::Run run;
  run.set_id("dam");
  run.set_kind("slosh");
  *run.mutable_spec() = spec;
  fsdyn::v1::TimeHistory h;
  for (const auto& c : ctx.channels()) {
    auto* meta = run.add_channels();
    meta->set_name(c.name);
    meta->set_unit(c.unit);
    auto* s = h.add_series();
    s->set_channel(c.name);
    s->set_unit(c.unit);
    for (double t : ctx.times()) s->add_t(t);
    for (double v : ctx.series(c.name)) s->add_values(v);
  }
  const RunData data = make_run_data(run, h);
  FieldViolations v;
  auto front = data.find_or_derive("surge_front", "--channel", v);
  ASSERT_TRUE(front) << v.list().front().description;

  const double a = 0.146, t_scale = std::sqrt(2 * 9.81 / a);
  std::vector<double> mt, mz;
  for (std::size_t k = 0; k < front->t.size(); ++k)
    if (std::isfinite(front->v[k])) mt.push_back(front->t[k] * t_scale), mz.push_back(front->v[k] / a);
  auto table = parse_csv(read(std::string(FSDYN_VALIDATION_DATA_DIR) + "/martin_moyce_1952_surge_front.csv"), "ref", v);
  ASSERT_TRUE(table);
  auto ref = select_curve(*table, {"", "", "series_a_in=2.25"}, "ref", v);
  ASSERT_TRUE(ref);
  CompareOptions o;
  o.max_shift = 1.0;
  auto c = compare(mt, mz, ref->x, ref->y, o, v);
  ASSERT_TRUE(c) << v.list().front().description;
  std::printf("surge front vs Martin & Moyce a = 2.25 in: as recorded rms %.4f max %.4f bias %.4f; shift %.4f; "
              "after shift rms %.4f max %.4f bias %.4f deviation %.4f (%d points)\n",
              c->unshifted.rms, c->unshifted.max_abs, c->unshifted.bias, c->shift, c->shifted.rms, c->shifted.max_abs,
              c->shifted.bias, c->shifted.deviation, c->shifted.points);
  EXPECT_GE(c->shift, 0.2);
  EXPECT_LE(c->shift, 0.35);
  EXPECT_LE(c->shifted.rms, 0.15);
  EXPECT_GE(c->shifted.points, 8);
  EXPECT_LT(c->shifted.rms, c->unshifted.rms);
}

}  // namespace
}  // namespace fsdyn::results
