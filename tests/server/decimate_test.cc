// Min-max decimation (server/decimate.h) keeps the extremes of every bucket, so a single spike survives.
#include "server/decimate.h"

#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

namespace fsdyn::server {
namespace {

TEST(Decimate, KeepsPeaksEndsAndOrder) {
  const size_t n = 1000000;
  std::vector<double> t(n), v(n);
  for (size_t i = 0; i < n; ++i) {
    t[i] = i * 1e-3;
    v[i] = std::sin(t[i]);
  }
  v[123457] = 50.0;   // one-sample spike
  v[876543] = -40.0;  // and a dip
  ASSERT_TRUE(decimate_min_max(&t, &v, 1000));
  EXPECT_LE(t.size(), 1000u);
  EXPECT_GE(t.size(), 990u);
  EXPECT_EQ(*std::max_element(v.begin(), v.end()), 50.0);
  EXPECT_EQ(*std::min_element(v.begin(), v.end()), -40.0);
  EXPECT_EQ(t.front(), 0.0);
  EXPECT_DOUBLE_EQ(t.back(), (n - 1) * 1e-3);
  EXPECT_TRUE(std::is_sorted(t.begin(), t.end()));
}

TEST(Decimate, SmallSeriesUntouched) {
  std::vector<double> t{0, 1, 2}, v{3, 4, 5};
  EXPECT_FALSE(decimate_min_max(&t, &v, 10));
  EXPECT_EQ(t.size(), 3u);
}

}  // namespace
}  // namespace fsdyn::server
