// Reference CSV reading against tests/validation/data/martin_moyce_1952_surge_front.csv (Martin and Moyce
// 1952, Fig. 3, digitised: 10 points for a = 1.125 in, 9 for 2.25 in, columns series_a_in, T, Z).
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "results/csv_table.h"

namespace fsdyn::results {
namespace {

std::string read(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(CsvTable, MartinMoyceSurgeFront) {
  const std::string text = read(std::string(FSDYN_VALIDATION_DATA_DIR) + "/martin_moyce_1952_surge_front.csv");
  ASSERT_FALSE(text.empty());
  FieldViolations v;
  auto t = parse_csv(text, "--reference", v);
  ASSERT_TRUE(t) << v.list().front().description;
  EXPECT_EQ(t->columns, (std::vector<std::string>{"series_a_in", "T", "Z"}));
  EXPECT_EQ(t->comments.size(), 3u);
  auto c = select_curve(*t, {}, "--ref", v);  // defaults: x = T, y = Z (last column)
  ASSERT_TRUE(c);
  EXPECT_EQ(c->x_name, "T");
  EXPECT_EQ(c->y_name, "Z");
  EXPECT_EQ(c->x.size(), t->rows.size());
  auto big = select_curve(*t, {"", "", "series_a_in=2.25"}, "--ref", v);
  ASSERT_TRUE(big);
  EXPECT_EQ(big->x.front(), 0.832);  // first 2.25 in row of the file
  EXPECT_EQ(big->y.front(), 1.217);
  EXPECT_EQ(big->x.size() + select_curve(*t, {"", "", "series_a_in=1.125"}, "--ref", v)->x.size(), t->rows.size());
}

TEST(CsvTable, EveryBadLineIsNamed) {
  FieldViolations v;
  EXPECT_FALSE(parse_csv("# c\nt,x\n1,2\n3\n4,abc\n5,nan\n", "--reference", v));
  ASSERT_EQ(v.list().size(), 3u);
  EXPECT_EQ(v.list()[0].field, "--reference");
  EXPECT_NE(v.list()[0].description.find("line 4"), std::string::npos);
  EXPECT_NE(v.list()[1].description.find("line 5: column x: \"abc\""), std::string::npos) << v.list()[1].description;
  EXPECT_NE(v.list()[2].description.find("line 6"), std::string::npos);
  FieldViolations w;
  auto t = parse_csv("t,x\n1,2\n", "--reference", w);
  ASSERT_TRUE(t);
  EXPECT_FALSE(select_curve(*t, {"time", "y", "q"}, "--ref", w));
  ASSERT_EQ(w.list().size(), 3u);
  EXPECT_EQ(w.list()[0].field, "--ref.x");
  EXPECT_EQ(w.list()[1].field, "--ref.y");
  EXPECT_EQ(w.list()[2].field, "--ref.where");
}

}  // namespace
}  // namespace fsdyn::results
