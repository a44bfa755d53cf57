// Which preview supersedes which (preview_supersession.h), without a server: numbers per page,
// arrival numbers without one, stale numbers refused, the oldest page forgotten past the limit.
#include "server/preview_supersession.h"

#include <gtest/gtest.h>

namespace {

using server::PreviewSupersession;

TEST(PreviewSupersession, ANewerNumberCancelsTheOlderAndAStaleOneIsRefused) {
  PreviewSupersession previews;
  auto first = previews.begin("page", 1);
  ASSERT_TRUE(first);
  EXPECT_FALSE(first->cancelled());
  auto second = previews.begin("page", 5);
  ASSERT_TRUE(second);
  EXPECT_TRUE(first->cancelled());
  EXPECT_FALSE(second->cancelled());
  EXPECT_FALSE(previews.begin("page", 5));  // the same number again
  EXPECT_FALSE(previews.begin("page", 3));  // an older one, late
  EXPECT_FALSE(second->cancelled());        // a stale request cancels nothing
  // Another page's numbers are its own.
  auto other = previews.begin("other", 1);
  ASSERT_TRUE(other);
  EXPECT_FALSE(second->cancelled());
}

TEST(PreviewSupersession, WithoutANumberEachArrivalIsTheNewest) {
  PreviewSupersession previews;
  auto a = previews.begin("", 0);
  auto b = previews.begin("", 0);
  ASSERT_TRUE(a && b);
  EXPECT_TRUE(a->cancelled());
  EXPECT_FALSE(b->cancelled());
}

TEST(PreviewSupersession, PastTheLimitTheLongestUnusedPageIsForgotten) {
  PreviewSupersession previews(2);
  ASSERT_TRUE(previews.begin("a", 7));
  auto b = previews.begin("b", 1);
  ASSERT_TRUE(b);
  ASSERT_TRUE(previews.begin("a", 8));   // "a" used again: "b" is now the longest unused
  ASSERT_TRUE(previews.begin("c", 1));   // a third page: "b" is forgotten
  EXPECT_FALSE(previews.begin("a", 8));  // "a" is remembered: 8 is still stale
  // "b" starts again from nothing: 1 is new, and its old preview is not cancelled by it (it can
  // no longer be superseded; it finishes).
  auto b_again = previews.begin("b", 1);
  ASSERT_TRUE(b_again);
  EXPECT_FALSE(b->cancelled());
}

}  // namespace
