#include "ink/ink.h"

#include <gtest/gtest.h>

#include "ink/ink_json.h"
#include "ink/ink_svg.h"

namespace {

ink::Ink sample() {
  ink::Ink i;
  i.text = "hi";
  i.strokes = {{{0, 0, 0}, {1.5, -2, 0.01}}, {{3, 1, 0.2}}};
  return i;
}

TEST(Ink, JsonRoundTripKeepsPointsAndText) {
  ink::Ink back = ink::from_json(ink::to_json(sample()));
  ASSERT_EQ(back.strokes.size(), 2u);
  EXPECT_EQ(back.text, "hi");
  EXPECT_DOUBLE_EQ(back.strokes[0][1].x, 1.5);
  EXPECT_DOUBLE_EQ(back.strokes[0][1].y, -2);
  EXPECT_DOUBLE_EQ(back.strokes[0][1].t, 0.01);
  EXPECT_EQ(back.strokes[1].size(), 1u);
}

TEST(Ink, AcceptsPointsWithoutTime) {
  ink::Ink i = ink::from_json(R"({"units":"mm","strokes":[[[1,2],[3,4]]]})");
  ASSERT_EQ(i.strokes.size(), 1u);
  EXPECT_DOUBLE_EQ(i.strokes[0][1].x, 3);
  EXPECT_DOUBLE_EQ(i.strokes[0][1].t, 0);
}

TEST(Ink, RejectsBrokenFilesWithAReason) {
  for (const char* bad :
       {"", "[]", "{\"strokes\":3}", "{\"units\":\"in\",\"strokes\":[]}", "{\"strokes\":[[[1]]]}",
        "{\"strokes\":[[[1,\"a\"]]]}", "{\"strokes\":[[5]]}", "{\"strokes\":[[[1,2,3,4]]]}"}) {
    EXPECT_THROW(ink::from_json(bad), ink::FormatError) << bad;
  }
}

TEST(Ink, BoundsAndLength) {
  ink::Ink i = sample();
  ink::Box b = ink::bounds(i);
  EXPECT_DOUBLE_EQ(b.min_y, -2);
  EXPECT_DOUBLE_EQ(b.max_x, 3);
  EXPECT_DOUBLE_EQ(ink::pen_down_length(i), 2.5);
  EXPECT_EQ(ink::point_count(i), 3u);
}

TEST(Ink, SvgHasOnePathPerStroke) {
  std::string svg = ink::to_svg(sample());
  size_t paths = 0;
  for (size_t at = svg.find("<path"); at != std::string::npos; at = svg.find("<path", at + 1))
    ++paths;
  EXPECT_EQ(paths, 2u);
  EXPECT_NE(svg.find("viewBox"), std::string::npos);
}

}  // namespace
