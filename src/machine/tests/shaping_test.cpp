#include "machine/shaping.h"

#include <gtest/gtest.h>

namespace {

ink::Stroke dash(double x, double y) {
  ink::Stroke s;
  for (int i = 0; i <= 10; ++i) s.push_back({x + 0.1 * i, y, 0});  // collinear: 2 points needed
  return s;
}

TEST(Shaping, SimplifiesAtTheProfilesResolution) {
  const machine::Profile p = machine::default_profile();
  const machine::ShapeOptions o = machine::shape_options(p);
  const double step = 1 / p.axes[0].steps_per_mm();
  EXPECT_DOUBLE_EQ(o.simplify_options.tolerance_mm, 0.5 * step);
  EXPECT_DOUBLE_EQ(o.simplify_options.min_segment_mm, 2 * step);
  ink::Ink page;
  page.strokes = {dash(10, 10)};
  const ink::Ink shaped = machine::shape_page(page, o, 8);
  ASSERT_EQ(shaped.strokes.size(), 1u);
  EXPECT_EQ(shaped.strokes[0].size(), 2u) << "the collinear points add nothing";
}

TEST(Shaping, OrdersStrokesWithinALineOnlyAndKeepsEveryStroke) {
  machine::ShapeOptions o = machine::shape_options(machine::default_profile());
  o.simplify = false;
  ink::Ink page;
  // Line 1 written left, far right, then middle; line 2 below.
  page.strokes = {dash(10, 10), dash(50, 10), dash(20, 10), dash(10, 18), dash(40, 18)};
  const ink::Ink shaped = machine::shape_page(page, o, 8);
  ASSERT_EQ(shaped.strokes.size(), 5u);
  EXPECT_DOUBLE_EQ(shaped.strokes[0][0].x, 10) << "a line still starts where the writer began";
  EXPECT_DOUBLE_EQ(shaped.strokes[1][0].x, 20) << "the nearer stroke next";
  EXPECT_DOUBLE_EQ(shaped.strokes[2][0].x, 50);
  EXPECT_DOUBLE_EQ(shaped.strokes[3][0].y, 18) << "lines are not mixed";
  EXPECT_LT(ink::travel_length(shaped), ink::travel_length(page));
}

TEST(Shaping, OffLeavesThePageAsItIs) {
  machine::ShapeOptions o;
  o.simplify = o.order = false;
  ink::Ink page;
  page.strokes = {dash(10, 10), dash(50, 10), dash(20, 10)};
  const ink::Ink shaped = machine::shape_page(page, o, 8);
  ASSERT_EQ(shaped.strokes.size(), 3u);
  EXPECT_DOUBLE_EQ(shaped.strokes[1][0].x, 50);
  EXPECT_EQ(shaped.strokes[1].size(), 11u);
}

}  // namespace
