// The ListRuns filter subset (server/run_filter.h): what it accepts, and that every refusal names the part.
#include "server/run_filter.h"

#include <gtest/gtest.h>

namespace fsdyn::server {
namespace {

TEST(RunFilter, EmptyFilterMatchesEverything) {
  storage::RunQuery q;
  EXPECT_TRUE(parse_run_filter("", &q).ok());
  EXPECT_FALSE(q.kind);
  EXPECT_TRUE(q.states.empty());
}

TEST(RunFilter, ConjunctionOfEveryField) {
  storage::RunQuery q;
  ASSERT_TRUE(parse_run_filter(R"(kind = "rig" AND state = succeeded AND state=FAILED AND labels.campaign = "a b")"
                               R"( AND create_time > "2026-01-01T00:00:00Z" AND priority >= 2)",
                               &q)
                  .ok());
  EXPECT_EQ(*q.kind, "rig");
  ASSERT_EQ(q.states.size(), 2u);
  EXPECT_EQ(q.states[0], storage::RunState::kSucceeded);
  EXPECT_EQ(q.states[1], storage::RunState::kFailed);
  EXPECT_EQ(q.labels.at("campaign"), "a b");
  EXPECT_EQ(*q.created_after, 1767225600LL * 1000000);  // 2026-01-01T00:00:00Z, date -d ... +%s
  EXPECT_EQ(*q.min_priority, 2);
}

TEST(RunFilter, RefusalsNameTheOffendingPart) {
  storage::RunQuery q;
  EXPECT_NE(parse_run_filter("colour = red", &q).message.find("colour"), std::string::npos);
  EXPECT_NE(parse_run_filter("kind = rig OR kind = flex", &q).message.find("OR"), std::string::npos);
  EXPECT_NE(parse_run_filter("state = DONE", &q).message.find("DONE"), std::string::npos);
  EXPECT_NE(parse_run_filter("create_time > yesterday", &q).message.find("yesterday"), std::string::npos);
  EXPECT_NE(parse_run_filter("kind =", &q).message.find("incomplete"), std::string::npos);
  EXPECT_NE(parse_run_filter("kind = \"rig", &q).message.find("unterminated"), std::string::npos);
  EXPECT_NE(parse_run_filter("kind = rig AND", &q).message.find("AND"), std::string::npos);
}

TEST(RunFilter, Rfc3339WithOffsetAndFraction) {
  storage::Micros t = 0;
  ASSERT_TRUE(parse_rfc3339("2026-12-13T14:00:00.25+01:00", &t));
  EXPECT_EQ(t, (1797170400LL - 3600) * 1000000 + 250000);  // 2026-12-13T14:00:00Z = 1797170400
  EXPECT_FALSE(parse_rfc3339("2026-12-13 14:00:00", &t));
  EXPECT_FALSE(parse_rfc3339("2026-12-13T14:00:00", &t));  // zone required
}

TEST(RunOrder, KnownOrdersOnly) {
  storage::RunQuery q;
  EXPECT_TRUE(parse_run_order("priority desc", &q).ok());
  EXPECT_EQ(q.order, storage::RunQuery::Order::kPriorityDesc);
  EXPECT_TRUE(parse_run_order("create_time", &q).ok());
  EXPECT_EQ(q.order, storage::RunQuery::Order::kCreateTimeAsc);
  EXPECT_FALSE(parse_run_order("name", &q).ok());
}

}  // namespace
}  // namespace fsdyn::server
