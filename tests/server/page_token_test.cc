#include "server/page_token.h"

#include <gtest/gtest.h>

namespace fsdyn::server {
namespace {

TEST(PageToken, RoundTripsAndIsBoundToItsQuery) {
  const std::string tok = encode_page_token("kind = \"rig\"|", 150);
  int64_t off = 0;
  ASSERT_TRUE(decode_page_token(tok, "kind = \"rig\"|", &off));
  EXPECT_EQ(off, 150);
  EXPECT_FALSE(decode_page_token(tok, "kind = \"flex\"|", &off));  // other filter
  EXPECT_FALSE(decode_page_token(tok + "0", "kind = \"rig\"|", &off));
  EXPECT_FALSE(decode_page_token("garbage", "", &off));
  // Tampering with the offset breaks the check.
  std::string forged = tok;
  forged[3] = forged[3] == '9' ? '8' : '9';
  EXPECT_FALSE(decode_page_token(forged, "kind = \"rig\"|", &off));
}

}  // namespace
}  // namespace fsdyn::server
