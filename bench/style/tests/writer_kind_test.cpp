#include "writer_kind.h"

#include <gtest/gtest.h>

namespace style_bench {
namespace {

Union hand(double slant, double lifts, double extent, double width) {
  Union u{};
  u[0] = slant, u[1] = width, u[2] = extent, u[3] = lifts;
  return u;
}

TEST(WriterKind, FromLiftsSlantAndSize) {
  const Union median = hand(5, 0.8, 2.0, 1.0), spread = hand(5, 0.3, 0.5, 0.2);
  const WriterKind print = writer_kind(hand(2, 1.2, 1.8, 0.9), median, spread);
  EXPECT_FALSE(print.cursive);
  EXPECT_FALSE(print.slanted);
  EXPECT_FALSE(print.large);
  EXPECT_EQ(print.name(), "print, upright, small");
  const WriterKind cursive = writer_kind(hand(18, 0.3, 2.5, 1.1), median, spread);
  EXPECT_TRUE(cursive.cursive);
  EXPECT_TRUE(cursive.slanted);
  EXPECT_TRUE(cursive.large);
  EXPECT_EQ(cursive.name(), "cursive, slanted, large");
  // A backhand counts as slanted too; a large extent outweighs a slightly narrow width.
  const WriterKind back = writer_kind(hand(-14, 1.0, 3.0, 0.95), median, spread);
  EXPECT_TRUE(back.slanted);
  EXPECT_TRUE(back.large);
}

TEST(WriterKind, ChoosesDifferentHandsFirst) {
  auto kind = [](bool c, bool s, bool l) {
    WriterKind k;
    k.cursive = c, k.slanted = s, k.large = l;
    return k;
  };
  // Three print, upright, small writers with many lines, and two others with fewer.
  const std::vector<Candidate> c = {{1, kind(false, false, false), 40},
                                    {2, kind(false, false, false), 50},
                                    {3, kind(true, true, true), 12},
                                    {4, kind(false, false, false), 45},
                                    {5, kind(true, false, false), 20}};
  const std::vector<size_t> two = choose_writers(c, 2);
  ASSERT_EQ(two.size(), 2u);
  // Both add three kinds; 2 has the most lines. Then 3 covers cursive, slanted, large.
  EXPECT_EQ(c[two[0]].id, 2);
  EXPECT_EQ(c[two[1]].id, 3);
  // Then a combination not yet chosen (5) before more of the same (4, then 1).
  const std::vector<size_t> all = choose_writers(c, 10);
  ASSERT_EQ(all.size(), 5u);
  EXPECT_EQ(c[all[2]].id, 5);
  EXPECT_EQ(c[all[3]].id, 4);
  EXPECT_EQ(c[all[4]].id, 1);
}

}  // namespace
}  // namespace style_bench
