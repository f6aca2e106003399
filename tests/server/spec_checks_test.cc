// Non-finite numbers anywhere in a spec are named by path, whatever the job kind (server/spec_checks.h).
#include "server/spec_checks.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "google/rpc/error_details.pb.h"
#include "fsdyn/v1/runs.pb.h"

namespace fsdyn::server {
namespace {

TEST(SpecChecks, NamesEveryNonFiniteDoubleByPath) {
  // Any message works; RetryInfo has a nested message, QuotaFailure a repeated one. Use the Run message: it
  // has doubles in nested (progress) and repeated (summary) fields.
  fsdyn::v1::Run run;
  run.mutable_progress()->set_sim_time(std::numeric_limits<double>::quiet_NaN());
  run.add_summary()->set_number(1.0);
  run.add_summary()->set_number(std::numeric_limits<double>::infinity());
  FieldViolations out;
  check_all_numbers_finite(run, out);
  ASSERT_EQ(out.list().size(), 2u);
  EXPECT_EQ(out.list()[0].field, "progress.sim_time");
  EXPECT_EQ(out.list()[1].field, "summary[1].number");
}

}  // namespace
}  // namespace fsdyn::server
