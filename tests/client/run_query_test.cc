// Labels, states and the ListRuns filter (client/run_query.h). Reference: AIP-160 filter grammar (string
// literals in double quotes, conjunction with AND) and runs.proto ListRunsRequest.filter.
#include "client/run_query.h"

#include <gtest/gtest.h>

namespace fsdyn::client {
namespace {

TEST(RunQuery, ParsesLabelsAndReportsEveryBadOne) {
  std::vector<FieldViolation> v;
  auto labels = parse_labels({"campaign=a", "eq=x=y", "=nokey", "novalue", "bad key=1"}, v);
  EXPECT_EQ(labels.size(), 2u);
  EXPECT_EQ(labels.at("campaign"), "a");
  EXPECT_EQ(labels.at("eq"), "x=y");
  ASSERT_EQ(v.size(), 3u);
  for (const auto& x : v) EXPECT_EQ(x.field, "--label");
}

TEST(RunQuery, NormalizesStates) {
  EXPECT_EQ(normalize_state("succeeded").value(), "SUCCEEDED");
  EXPECT_EQ(normalize_state("Running").value(), "RUNNING");
  EXPECT_FALSE(normalize_state("done").has_value());
  EXPECT_FALSE(normalize_state("STATE_UNSPECIFIED").has_value());
}

TEST(RunQuery, BuildsConjunctionWithQuotedValues) {
  EXPECT_EQ(build_filter(std::nullopt, std::nullopt, {}), "");
  EXPECT_EQ(build_filter(std::string("FAILED"), std::string("rig"), {{"a", "x\"y"}, {"b", "2"}}),
            R"(state = FAILED AND kind = "rig" AND labels.a = "x\"y" AND labels.b = "2")");
  EXPECT_EQ(quote(R"(a\b)"), R"("a\\b")");
}

}  // namespace
}  // namespace fsdyn::client
