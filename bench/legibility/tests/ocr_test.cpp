#include "../ocr.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "../sentences.h"

namespace {

ink::Ink two_strokes() {
  ink::Ink ink;
  ink.strokes = {{{1, 2, 0}, {4, 2, 0}}, {{4, 5, 0}}};  // 3 x 3 mm; the second a dot
  return ink;
}

TEST(Ocr, RenderIsAtTheFixedScaleWithAMargin) {
  const double xh = 2.5;
  const double px_per_mm = legibility::kLinePx / (legibility::kLineInXh * xh);
  const std::string svg = legibility::render_svg(two_strokes(), xh);
  std::ostringstream size;
  size.setf(std::ios::fixed);
  size.precision(2);
  size << "width=\"" << 3 * px_per_mm + 40 << "\" height=\"" << 3 * px_per_mm + 40 << "\"";
  EXPECT_NE(svg.find(size.str()), std::string::npos) << svg;
  EXPECT_NE(svg.find("stroke-width=\"2.00\""), std::string::npos) << svg;
  // The first point sits at the margin; the dot gets a second point half a pixel on.
  EXPECT_NE(svg.find("points=\"20.00,20.00 "), std::string::npos) << svg;
  std::ostringstream dot;
  dot.setf(std::ios::fixed);
  dot.precision(2);
  dot << 3 * px_per_mm + 20 << "," << 3 * px_per_mm + 20 << " " << 3 * px_per_mm + 20.5 << ","
      << 3 * px_per_mm + 20 << "\"";
  EXPECT_NE(svg.find(dot.str()), std::string::npos) << svg;
  // Twice the x-height: half the pixels per mm.
  EXPECT_NE(legibility::render_svg(two_strokes(), 2 * xh), svg);
}

TEST(Ocr, RunReturnsTheCommandsOutput) {
  EXPECT_EQ(legibility::run("printf 'one\\ntwo'"), "one\ntwo");
  EXPECT_EQ(legibility::run("exit 3"), "");
}

TEST(Ocr, LeavesTheRenderedPictureBehind) {
  if (legibility::run("command -v rsvg-convert").empty()) {
    // A tool from outside the build: required in the test command (cmake/test_tools.cmake).
    const char* required = std::getenv("PENSCRIPT_REQUIRE_TEST_TOOLS");
    if (required && std::string(required) == "1")
      FAIL() << "rsvg-convert is not installed (scripts/setup.sh installs librsvg2-bin)";
    GTEST_SKIP() << "rsvg-convert is not installed (scripts/setup.sh installs librsvg2-bin)";
  }
  char dir[] = "/tmp/ocr_test_XXXXXX";
  ASSERT_NE(mkdtemp(dir), nullptr);
  legibility::ocr(two_strokes(), 2.5, dir, "line");
  std::ifstream svg(std::string(dir) + "/line.svg");
  std::stringstream got;
  got << svg.rdbuf();
  EXPECT_EQ(got.str(), legibility::render_svg(two_strokes(), 2.5));
  std::ifstream png(std::string(dir) + "/line.png", std::ios::binary);
  char magic[4] = {};
  png.read(magic, 4);
  EXPECT_EQ(std::string(magic + 1, 3), "PNG");
  legibility::run(std::string("rm -rf '") + dir + "'");
}

TEST(Ocr, TallyIsTotalEditsOverTotalCharacters) {
  legibility::CerTally t;
  EXPECT_DOUBLE_EQ(t.percent(), 0.0);
  t.add("abcd", " abed\n");              // 1 edit in 4
  t.add("hello world", "hello  world");  // whitespace tidied: 0 in 11
  EXPECT_EQ(t.edits, 1u);
  EXPECT_EQ(t.chars, 15u);
  EXPECT_DOUBLE_EQ(t.percent(), 100.0 / 15);
}

}  // namespace
