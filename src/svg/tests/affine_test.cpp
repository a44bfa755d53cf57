#include "svg/affine.h"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using svg::Affine;
using svg::parse_transform;
using svg::Vec2;

void expect_maps(const Affine& m, Vec2 from, Vec2 to) {
  const Vec2 p = m.apply(from);
  EXPECT_NEAR(p.x, to.x, 1e-9);
  EXPECT_NEAR(p.y, to.y, 1e-9);
}

TEST(Transform, EachKindMovesAKnownPoint) {
  expect_maps(parse_transform("translate(10 20)"), {1, 2}, {11, 22});
  expect_maps(parse_transform("translate(5)"), {1, 2}, {6, 2});
  expect_maps(parse_transform("scale(2)"), {1, 2}, {2, 4});
  expect_maps(parse_transform("scale(2, -3)"), {1, 2}, {2, -6});
  // Positive angles turn x toward y: in SVG's y-down frame that is clockwise on the screen.
  expect_maps(parse_transform("rotate(90)"), {1, 0}, {0, 1});
  expect_maps(parse_transform("rotate(90 10 10)"), {11, 10}, {10, 11});
  expect_maps(parse_transform("skewX(45)"), {0, 2}, {2, 2});
  expect_maps(parse_transform("skewY(45)"), {2, 0}, {2, 2});
  expect_maps(parse_transform("matrix(1 2 3 4 5 6)"), {1, 1}, {9, 12});
}

TEST(Transform, ListsApplyRightToLeft) {
  // "translate scale": scale first, then translate.
  expect_maps(parse_transform("translate(10,0) scale(2)"), {1, 1}, {12, 2});
  expect_maps(parse_transform("scale(2),translate(10,0)"), {1, 1}, {22, 2});
  expect_maps(parse_transform("  rotate(-90)translate(1 0) "), {0, 0}, {0, -1});
  expect_maps(parse_transform(""), {3, 4}, {3, 4});
  expect_maps(parse_transform("scale(1e-1)"), {10, 20}, {1, 2});
}

TEST(Transform, MalformedListsAreRefused) {
  for (const char* bad :
       {"translate(1 2 3)", "rotate(1 2)", "scale()", "matrix(1 2 3)", "translate(1", "spin(3)",
        "translate 1 2", "scale(a)", "translate(1,,2)", "skewX(1 2)"}) {
    EXPECT_THROW(parse_transform(bad), svg::TransformError) << bad;
  }
}

TEST(Transform, MaxScaleIsTheLargestStretch) {
  EXPECT_NEAR(Affine::scale(3, 0.5).max_scale(), 3, 1e-12);
  EXPECT_NEAR((Affine::rotate_degrees(30) * Affine::scale(2, 2)).max_scale(), 2, 1e-12);
  EXPECT_NEAR(parse_transform("skewX(45)").max_scale(), (1 + std::sqrt(5.0)) / 2, 1e-12);
}

}  // namespace
