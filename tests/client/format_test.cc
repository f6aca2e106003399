// Output formats (client/history_format.h, client/run_format.h). Reference values are worked by hand in
// each test; CSV numbers use 17 significant digits, enough to round-trip any float64 (IEEE 754, 5.12.2).
#include <google/protobuf/util/json_util.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <sstream>

#include "client/history_format.h"
#include "client/run_format.h"

namespace fsdyn::client {
namespace {

fsdyn::v1::TimeHistory two_channels(bool same_time) {
  fsdyn::v1::TimeHistory h;
  auto* a = h.add_series();
  a->set_channel("theta");
  auto* b = h.add_series();
  b->set_channel("omega");
  for (int i = 0; i < 3; ++i) {
    a->add_t(0.1 * i);
    a->add_values(1.0 / 3.0 + i);
    b->add_t(same_time ? 0.1 * i : 0.05 * i);
    b->add_values(-2.0 * i);
  }
  return h;
}

TEST(HistoryFormat, WideCsvWhenTimeBaseIsShared) {
  const std::string csv = history_csv(two_channels(true));
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "t,theta,omega");
  int rows = 0;
  while (std::getline(in, line)) {
    ++rows;
    if (rows == 2) {
      // Row 2 is t = 0.1: theta = 1/3 + 1 must come back bit-exact from its 17-digit text.
      const auto c1 = line.find(','), c2 = line.find(',', c1 + 1);
      EXPECT_EQ(std::strtod(line.substr(c1 + 1, c2 - c1 - 1).c_str(), nullptr), 1.0 / 3.0 + 1);
      EXPECT_EQ(std::strtod(line.substr(c2 + 1).c_str(), nullptr), -2.0);
    }
  }
  EXPECT_EQ(rows, 3);
}

TEST(HistoryFormat, LongCsvWhenTimeBasesDiffer) {
  const auto h = two_channels(false);
  EXPECT_FALSE(shares_time_base(h));
  const std::string csv = history_csv(h);
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "channel,t,value");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 6);
  EXPECT_NE(csv.find("omega,0.050000000000000003,-2\n"), std::string::npos);
}

TEST(HistoryFormat, EmptyHistoryHasAHeader) {
  EXPECT_EQ(history_csv({}), "channel,t,value\n");
}

TEST(RunFormat, Durations) {
  EXPECT_EQ(format_duration(4.24), "4.2s");
  EXPECT_EQ(format_duration(185), "3m05s");
  EXPECT_EQ(format_duration(3720), "1h02m");
  EXPECT_EQ(format_duration(-1), "--");
}

TEST(RunFormat, ProgressBarFillsInProportion) {
  fsdyn::v1::Progress p;
  p.set_fraction(0.5);
  p.set_sim_time(2.5);
  p.mutable_eta()->set_seconds(12);
  const std::string line = format_progress(p, {{"theta", "0.1"}}, 10);
  EXPECT_EQ(line, "[#####-----]  50.0%  t=2.5 s  eta 12.0s  theta=0.1");
}

TEST(RunFormat, TableHasHeaderAndOneRowPerRun) {
  fsdyn::v1::Run r;
  r.set_id("abc");
  r.set_kind("rig");
  r.set_state(fsdyn::v1::Run::SUCCEEDED);
  r.mutable_create_time()->set_seconds(1'800'000'000);  // 2027-01-15T08:00:00Z
  const std::string t = format_run_table({r});
  EXPECT_EQ(t.substr(0, 2), "ID");
  EXPECT_NE(t.find("abc"), std::string::npos);
  EXPECT_NE(t.find("SUCCEEDED"), std::string::npos);
  EXPECT_NE(t.find("2027-01-15T08:00:00Z"), std::string::npos);
  EXPECT_EQ(std::count(t.begin(), t.end(), '\n'), 2);
}

TEST(RunFormat, JsonUsesLowerCamelCase) {
  fsdyn::v1::Run r;
  r.set_last_seq(7);
  EXPECT_NE(to_json(r).find("\"lastSeq\": \"7\""), std::string::npos);
}

// Issue 14 part 5: a summary entry whose value is 0 keeps its number in JSON (proto3 JSON leaves defaults
// out, and main printed {"key": "peak", "unit": "m"}: neither a number nor a text). Parsed back, the entry
// is the same.
TEST(RunFormat, JsonKeepsASummaryValueOfZero) {
  fsdyn::v1::Run r;
  auto* e = r.add_summary();
  e->set_key("peak_beta");
  e->set_number(0);
  e->set_unit("rad");
  const std::string json = to_json(r);
  EXPECT_NE(json.find("\"number\": 0"), std::string::npos) << json;
  EXPECT_NE(json.find("\"text\": \"\""), std::string::npos) << json;
  fsdyn::v1::Run back;
  ASSERT_TRUE(google::protobuf::util::JsonStringToMessage(json, &back).ok());
  ASSERT_EQ(back.summary_size(), 1);
  EXPECT_EQ(back.summary(0).number(), 0);
  EXPECT_EQ(back.summary(0).key(), "peak_beta");
}

}  // namespace
}  // namespace fsdyn::client
