// Strict case-file parsing (client/case_file.h). Reference: the protobuf JSON mapping
// (https://protobuf.dev/programming-guides/json/) for what is accepted; issue 2 item 7 for "every violation
// named by its field path, in one answer".
#include "client/case_file.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>

namespace fsdyn::client {
namespace {

bool has_field(const std::vector<FieldViolation>& v, const std::string& field) {
  return std::any_of(v.begin(), v.end(), [&](const FieldViolation& x) { return x.field == field; });
}

TEST(CaseFile, AcceptsProtoAndJsonNames) {
  fsdyn::v1::CreateRunRequest req;
  auto v = parse_strict_json(R"({"request_id": "a", "validateOnly": true, "priority": 3, "labels": {"k": "v"}})",
                             "x.json", req);
  ASSERT_TRUE(v.empty()) << v[0].field << ": " << v[0].description;
  EXPECT_EQ(req.request_id(), "a");
  EXPECT_TRUE(req.validate_only());
  EXPECT_EQ(req.priority(), 3);
  EXPECT_EQ(req.labels().at("k"), "v");
}

TEST(CaseFile, NamesEveryUnknownFieldAtOnce) {
  fsdyn::v1::CreateRunRequest req;
  auto v = parse_strict_json(R"({"bogus": 1, "spec": {"titel": "x", "title": "ok"}, "max_wall_time": "5s"})",
                             "x.json", req);
  ASSERT_EQ(v.size(), 2u);
  EXPECT_TRUE(has_field(v, "bogus"));
  EXPECT_TRUE(has_field(v, "spec.titel"));
}

TEST(CaseFile, NamesEveryWrongTypeAtOnce) {
  fsdyn::v1::CreateRunRequest req;
  auto v = parse_strict_json(R"({"priority": "high?", "validate_only": 1, "request_id": 7, "labels": [1],
                                 "spec": "rig"})",
                             "x.json", req);
  // Numbers may be strings in the JSON mapping, but only strings that hold a number.
  EXPECT_TRUE(has_field(v, "priority"));
  EXPECT_TRUE(has_field(v, "validate_only"));
  EXPECT_TRUE(has_field(v, "request_id"));
  EXPECT_TRUE(has_field(v, "labels"));
  EXPECT_TRUE(has_field(v, "spec"));
  EXPECT_EQ(v.size(), 5u);
}

TEST(CaseFile, NumbersAsStrings) {
  fsdyn::v1::Progress p;
  EXPECT_TRUE(parse_strict_json(R"({"sim_time": "1e3", "fraction": "NaN", "step": "12"})", "p.json", p).empty());
  EXPECT_EQ(p.sim_time(), 1000.0);
  EXPECT_TRUE(std::isnan(p.fraction()));
  EXPECT_EQ(p.step(), 12);
}

TEST(CaseFile, ProtobufParserIsTheFinalWord) {
  // 2^31 fits a JSON number but not an int32: only the protobuf parser knows.
  fsdyn::v1::CreateRunRequest req;
  auto v = parse_strict_json(R"({"priority": 2147483648})", "case.json", req);
  ASSERT_EQ(v.size(), 1u);
  EXPECT_EQ(v[0].field, "case.json");
}

TEST(CaseFile, UnknownEnumValueListsTheValidOnes) {
  fsdyn::v1::Run run;
  auto v = parse_strict_json(R"({"state": "DONE"})", "run.json", run);
  ASSERT_EQ(v.size(), 1u);
  EXPECT_EQ(v[0].field, "state");
  EXPECT_NE(v[0].description.find("SUCCEEDED"), std::string::npos);
}

TEST(CaseFile, RepeatedElementsArePathIndexed) {
  fsdyn::v1::Run run;
  auto v = parse_strict_json(R"({"channels": [{"name": "a"}, {"nme": "b"}], "summary": [{"key": 1}]})", "r.json",
                             run);
  ASSERT_EQ(v.size(), 2u);
  EXPECT_TRUE(has_field(v, "channels[1].nme"));
  EXPECT_TRUE(has_field(v, "summary[0].key"));
}

TEST(CaseFile, MalformedJsonIsNamedByTheFile) {
  fsdyn::v1::RunSpec spec;
  auto v = parse_strict_json(R"({"title": )", "broken.json", spec);
  ASSERT_EQ(v.size(), 1u);
  EXPECT_EQ(v[0].field, "broken.json");
  EXPECT_NE(v[0].description.find("malformed JSON"), std::string::npos);
  v = parse_strict_json("[1, 2]", "array.json", spec);
  ASSERT_EQ(v.size(), 1u);
  EXPECT_EQ(v[0].field, "array.json");
}

TEST(CaseFile, MissingFileAndMissingKind) {
  CaseFile c = load_case_file("does/not/exist.json");
  ASSERT_EQ(c.violations.size(), 1u);
  EXPECT_EQ(c.violations[0].field, "does/not/exist.json");

  const std::string path = ::testing::TempDir() + "/no_kind.json";
  { std::ofstream(path) << R"({"title": "no kind"})"; }
  c = load_case_file(path);
  ASSERT_EQ(c.violations.size(), 1u);
  EXPECT_EQ(c.violations[0].field, "kind");
}

}  // namespace
}  // namespace fsdyn::client
