// The per-launch secret's helpers and the JSON nesting limit, without a server.
#include <gtest/gtest.h>

#include <set>

#include "server/access_token.h"
#include "server/json_limits.h"

namespace {

TEST(AccessToken, IsLongRandomHexAndNewEachTime) {
  std::set<std::string> seen;
  for (int i = 0; i < 20; ++i) {
    const std::string t = server::make_access_token();
    EXPECT_EQ(t.size(), 64u);
    EXPECT_EQ(t.find_first_not_of("0123456789abcdef"), std::string::npos) << t;
    seen.insert(t);
  }
  EXPECT_EQ(seen.size(), 20u);
}

TEST(AccessToken, ComparedWhole) {
  EXPECT_TRUE(server::same_secret("abc", "abc"));
  EXPECT_FALSE(server::same_secret("abd", "abc"));
  EXPECT_FALSE(server::same_secret("ab", "abc"));
  EXPECT_FALSE(server::same_secret("abcd", "abc"));
  EXPECT_FALSE(server::same_secret("", ""));  // a server without a secret lets nobody in
}

TEST(AccessToken, CookieValueIsFoundByItsWholeName) {
  const std::string name = server::token_cookie_name(8080);
  EXPECT_EQ(name, "penscript_token_8080");
  EXPECT_EQ(server::cookie_value("penscript_token_8080=s3; other=1", name), "s3");
  EXPECT_EQ(server::cookie_value("a=1; penscript_token_8080=s3", name), "s3");
  EXPECT_EQ(server::cookie_value("xpenscript_token_8080=no; penscript_token_80800=no", name), "");
  EXPECT_EQ(server::cookie_value("", name), "");
}

TEST(JsonLimits, DepthCountsBracketsOutsideStrings) {
  EXPECT_EQ(server::json_nesting_depth("{}"), 1u);
  EXPECT_EQ(server::json_nesting_depth("[[1],[[2]]]"), 3u);
  EXPECT_EQ(server::json_nesting_depth(R"({"a":"[[[[\"[[["})"), 1u);
  EXPECT_EQ(server::json_nesting_depth("12"), 0u);
}

TEST(JsonLimits, DeepInputIsRefusedBeforeParsing) {
  const std::string deep = std::string(200000, '[') + std::string(200000, ']');
  EXPECT_THROW(server::parse_untrusted_json(deep), server::JsonTooDeep);
  const std::string at_limit =
      std::string(server::kMaxJsonDepth, '[') + std::string(server::kMaxJsonDepth, ']');
  EXPECT_TRUE(server::parse_untrusted_json(at_limit).is_array());
  EXPECT_TRUE(server::parse_untrusted_json("{not json").is_discarded());
}

}  // namespace
