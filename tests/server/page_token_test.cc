#include "server/page_token.h"

#include <gtest/gtest.h>

namespace fsdyn::server {
namespace {

TEST(PageToken, RoundTripsAndIsBoundToItsQuery) {
  const storage::RunCursor cursor{-3, 1766000000123456, "abc123"};
  const std::string tok = encode_page_token("kind = \"rig\"|", cursor);
  storage::RunCursor back;
  ASSERT_TRUE(decode_page_token(tok, "kind = \"rig\"|", &back));
  EXPECT_EQ(back.priority, -3);
  EXPECT_EQ(back.create_time, 1766000000123456);
  EXPECT_EQ(back.id, "abc123");
  EXPECT_FALSE(decode_page_token(tok, "kind = \"flex\"|", &back));  // other filter
  EXPECT_FALSE(decode_page_token(tok + "0", "kind = \"rig\"|", &back));
  EXPECT_FALSE(decode_page_token("garbage", "", &back));
  EXPECT_FALSE(decode_page_token("", "", &back));
  // Tampering with the cursor breaks the check.
  std::string forged = tok;
  forged[4] = forged[4] == '9' ? '8' : '9';
  EXPECT_FALSE(decode_page_token(forged, "kind = \"rig\"|", &back));
  // The token is URL-safe as it is.
  EXPECT_EQ(tok.find_first_not_of("0123456789abcdefp.-"), std::string::npos) << tok;
}

}  // namespace
}  // namespace fsdyn::server
