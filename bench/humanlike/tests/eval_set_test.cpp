#include "eval_set.h"

#include <gtest/gtest.h>

namespace humanlike {
namespace {

TEST(EvalSet, ComparesWordsNotPunctuationOrCase) {
  EXPECT_EQ(normalised("  Meet me, at 7:45!  "), "meet me at 7 45");
  const std::vector<std::string> texts = {"He said: meet ME at 7:45, then left.", "short"};
  EXPECT_EQ(seen_in({"Meet me at 7:45.", "Something new entirely."}, texts),
            std::vector<std::string>{"Meet me at 7:45."});
  // A whole corpus line inside a sentence counts; a short one ("short") does not.
  EXPECT_EQ(seen_in({"Yes, he said: meet me at 7:45, then left. Fine."}, texts).size(), 1u);
  EXPECT_TRUE(seen_in({"a short walk home tonight"}, texts).empty());
}

}  // namespace
}  // namespace humanlike
