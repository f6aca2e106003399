// TokenTable (server/token_file.h): the token-file rules of docs/operations.md "Authentication", every
// problem reported at once with file and line, the permission warning, and authenticate()'s answers.
#include "server/token_file.h"

#include <sys/stat.h>

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

namespace fsdyn::server {
namespace {

const char* kGood = R"(# fsdyn tokens
tok_alice_0123456789abcdef alice user
tok_bob_0123456789abcdef00 bob   user   # trailing comment
tok_root_0123456789abcdef0 ops@site admin

)";

TEST(TokenFile, ParsesUsersRolesAndComments) {
  TokenTable t;
  std::vector<std::string> errors;
  ASSERT_TRUE(t.parse(kGood, "tokens", &errors)) << (errors.empty() ? "" : errors[0]);
  EXPECT_EQ(t.size(), 3u);
  auto a = t.authenticate("Bearer tok_alice_0123456789abcdef");
  ASSERT_TRUE(a);
  EXPECT_EQ(a->user, "alice");
  EXPECT_FALSE(a->admin);
  EXPECT_EQ(a->client, "alice");  // per-client limits count per user when authenticated
  auto root = t.authenticate("Bearer tok_root_0123456789abcdef0");
  ASSERT_TRUE(root);
  EXPECT_EQ(root->user, "ops@site");
  EXPECT_TRUE(root->admin);
}

TEST(TokenFile, RefusesUnknownPrefixesAndOtherSchemes) {
  TokenTable t;
  std::vector<std::string> errors;
  ASSERT_TRUE(t.parse(kGood, "tokens", &errors));
  EXPECT_FALSE(t.authenticate(""));
  EXPECT_FALSE(t.authenticate("Bearer "));
  EXPECT_FALSE(t.authenticate("Bearer tok_alice_0123456789abcde"));    // one character short
  EXPECT_FALSE(t.authenticate("Bearer tok_alice_0123456789abcdefX"));  // one character long
  EXPECT_FALSE(t.authenticate("Basic tok_alice_0123456789abcdef"));
  EXPECT_FALSE(t.authenticate("bearer tok_alice_0123456789abcdef"));  // the scheme is case-sensitive here
}

TEST(TokenFile, ReportsEveryBadLineAtOnceWithItsLineNumber) {
  const char* bad = R"(tok_alice_0123456789abcdef alice user
short alice user
tok_x_0123456789abcdef0000 al!ce user
tok_y_0123456789abcdef0000 carol superuser
tok_alice_0123456789abcdef dave user
only two
)";
  TokenTable t;
  std::vector<std::string> errors;
  EXPECT_FALSE(t.parse(bad, "f", &errors));
  ASSERT_EQ(errors.size(), 5u);
  EXPECT_NE(errors[0].find("f:2: token"), std::string::npos) << errors[0];
  EXPECT_NE(errors[1].find("f:3: user 'al!ce'"), std::string::npos) << errors[1];
  EXPECT_NE(errors[2].find("f:4: role 'superuser'"), std::string::npos) << errors[2];
  EXPECT_NE(errors[3].find("f:5: token: repeats"), std::string::npos) << errors[3];
  EXPECT_NE(errors[4].find("f:6: expected 3 fields"), std::string::npos) << errors[4];
  EXPECT_TRUE(t.empty());  // nothing of a bad file is taken
}

TEST(TokenFile, WarnsWhenOthersMayReadTheFile) {
  const auto dir = std::filesystem::path(::testing::TempDir()) / ("fsdyn_tok_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "tokens").string();
  std::ofstream(path) << kGood;
  ::chmod(path.c_str(), 0644);
  TokenTable t;
  std::vector<std::string> errors, warnings;
  EXPECT_TRUE(t.load_file(path, &errors, &warnings));
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("mode 0644"), std::string::npos) << warnings[0];
  ::chmod(path.c_str(), 0600);
  TokenTable t2;
  warnings.clear();
  EXPECT_TRUE(t2.load_file(path, &errors, &warnings));
  EXPECT_TRUE(warnings.empty());
  // A missing or empty file is an error: a server that would refuse every call must not start.
  EXPECT_FALSE(TokenTable().load_file((dir / "missing").string(), &errors, &warnings));
  std::ofstream((dir / "empty").string()) << "# no tokens\n";
  errors.clear();
  EXPECT_FALSE(TokenTable().load_file((dir / "empty").string(), &errors, &warnings));
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_NE(errors[0].find("holds no token"), std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST(TokenFile, SingleAdminTokenKeepsWorking) {
  TokenTable t;
  t.add_admin_token("s3cret");
  auto c = t.authenticate("Bearer s3cret");
  ASSERT_TRUE(c);
  EXPECT_TRUE(c->admin);
  EXPECT_EQ(c->user, "admin");
}

}  // namespace
}  // namespace fsdyn::server
