// The font readers: SVG fonts and Hershey JHF, their errors, and normalization.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "paths/data_dir.h"
#include "synth/font/font_library.h"
#include "synth/font/jhf_font.h"
#include "synth/font/svg_font.h"

using namespace synth::font;
using ::testing::HasSubstr;

namespace {

std::string svg_font(const std::string& glyphs) {
  return "<svg><defs><font id=\"T\" horiz-adv-x=\"500\"><font-face units-per-em=\"1000\"/>" +
         glyphs + "</font></defs></svg>";
}

// Lowercase letters 300 units tall, so normalize() can measure the font.
std::string core_letters() {
  std::string g;
  for (char c : std::string("acemnorsuvwxz")) {
    g += std::string("<glyph unicode=\"") + c +
         "\" horiz-adv-x=\"400\" d=\"M 0 0 L 100 300 L 200 0\"/>";
  }
  return g;
}

TEST(SvgPath, MovesStartStrokesAndCurvesAreFlattened) {
  auto strokes = parse_path("M 0 0 L 10 0 M 0 10 C 0 20 10 20 10 10 Z");
  ASSERT_EQ(strokes.size(), 2u);
  EXPECT_EQ(strokes[0].size(), 2u);
  EXPECT_GT(strokes[1].size(), 3u);          // the curve became several points
  EXPECT_DOUBLE_EQ(strokes[1].back().x, 0);  // Z closed back to the start
  EXPECT_DOUBLE_EQ(strokes[1].back().y, 10);
}

TEST(SvgPath, RelativeCommandsAndExponents) {
  auto strokes = parse_path("m 1e1 0 l 5 5 h 2 v -1");
  ASSERT_EQ(strokes.size(), 1u);
  EXPECT_DOUBLE_EQ(strokes[0].back().x, 17);
  EXPECT_DOUBLE_EQ(strokes[0].back().y, 4);
}

TEST(SvgPath, BrokenPathsThrow) {
  EXPECT_THROW(parse_path("L 1 1"), FontError);
  EXPECT_THROW(parse_path("M 1"), FontError);
  EXPECT_THROW(parse_path("M 0 0 A 1 1 0 0 0 3 3"), FontError);
  EXPECT_THROW(parse_path("M 0 0 L 1e999 0"), FontError);
  EXPECT_THROW(parse_path("3 4"), FontError);
}

TEST(SvgFont, ParsesGlyphsEntitiesAndFlipsY) {
  Font f =
      parse_svg_font(svg_font("<glyph unicode=\"&#x22;\" horiz-adv-x=\"300\" d=\"M 0 0 L 0 500\"/>"
                              "<glyph unicode=\"&amp;\" d=\"M 0 0 L 1 1\"/>"
                              "<glyph unicode=\" \" horiz-adv-x=\"250\"/>"),
                     "dir/Test.svg");
  EXPECT_EQ(f.name, "Test");
  ASSERT_NE(f.find('"'), nullptr);
  EXPECT_DOUBLE_EQ(f.find('"')->advance, 300);
  EXPECT_DOUBLE_EQ(f.find('"')->strokes[0][1].y, -500);  // up in the font is up on paper (y down)
  ASSERT_NE(f.find('&'), nullptr);
  EXPECT_DOUBLE_EQ(f.find('&')->advance, 500);  // the font's default advance
  EXPECT_TRUE(f.find(' ')->strokes.empty());
}

TEST(SvgFont, ErrorsNameTheFileAndGlyph) {
  try {
    parse_svg_font(svg_font("<glyph unicode=\"k\" d=\"M 0 0 L x 1\"/>"), "fonts/Broken.svg");
    FAIL() << "no error";
  } catch (const FontError& e) {
    EXPECT_THAT(e.what(), HasSubstr("fonts/Broken.svg"));
    EXPECT_THAT(e.what(), HasSubstr("'k'"));
  }
  EXPECT_THROW(parse_svg_font("<svg></svg>", "a.svg"), FontError);
  EXPECT_THROW(parse_svg_font(svg_font(""), "a.svg"), FontError);
  EXPECT_THROW(parse_svg_font("<svg><font horiz-adv-x=\"5", "a.svg"), FontError);
  EXPECT_THROW(load_svg_font("/nonexistent/font.svg"), FontError);
}

TEST(Normalize, BaselineAtZeroAndUnitXHeight) {
  Font f = parse_svg_font(svg_font(core_letters()), "T.svg");
  normalize(f);
  const Glyph* x = f.find('x');
  ASSERT_NE(x, nullptr);
  EXPECT_NEAR(x->strokes[0][0].y, 0, 1e-9);
  EXPECT_NEAR(x->strokes[0][1].y, -1, 1e-9);
  EXPECT_NEAR(x->advance, 400.0 / 300.0, 1e-9);
  Font empty = parse_svg_font(svg_font("<glyph unicode=\"A\" d=\"M 0 0 L 1 1\"/>"), "T.svg");
  EXPECT_THROW(normalize(empty), FontError);
}

TEST(Jhf, ParsesBoundsPenLiftsAndCharacters) {
  // ' ' (bounds only) and '!': two strokes separated by " R".
  std::string text = "12345  1JZ\n12346  9MWRFRT RRYQZR[SZRY\n";
  Font f = parse_jhf_font(text, "x/futural.jhf");
  EXPECT_EQ(f.name, "HersheyFutural");
  ASSERT_NE(f.find('!'), nullptr);
  EXPECT_EQ(f.find('!')->strokes.size(), 2u);
  EXPECT_DOUBLE_EQ(f.find('!')->advance, 10);  // 'W' - 'M'
  EXPECT_DOUBLE_EQ(f.find(' ')->advance, 16);  // 'Z' - 'J'
}

TEST(Jhf, BrokenFilesThrowWithLine) {
  try {
    parse_jhf_font("12345  1JZ\n12346  9MWRFRT\n", "bad.jhf");
    FAIL() << "no error";
  } catch (const FontError& e) {
    EXPECT_THAT(e.what(), HasSubstr("bad.jhf:2"));
    EXPECT_THAT(e.what(), HasSubstr("'!'"));
  }
  EXPECT_THROW(parse_jhf_font("12345 xx1JZ\n", "bad.jhf"), FontError);
  EXPECT_THROW(parse_jhf_font("", "empty.jhf"), FontError);
  EXPECT_THROW(parse_jhf_font("12345  1ZJ\n", "bad.jhf"), FontError);  // right bound left of left
  EXPECT_THROW(load_jhf_font("/nonexistent.jhf"), FontError);
}

// The product's promise: every shipped font draws every printable ASCII character.
TEST(ShippedFonts, EveryPrintableAsciiCharacterHasStrokes) {
  const auto& fonts = shipped_fonts();
  ASSERT_GE(fonts.size(), 5u);
  for (const auto& f : fonts) {
    for (char32_t c = 0x21; c <= 0x7E; ++c) {
      const Glyph* g = f->find(c);
      ASSERT_NE(g, nullptr) << f->name << " lacks '" << static_cast<char>(c) << "'";
      EXPECT_FALSE(g->strokes.empty())
          << f->name << " draws nothing for '" << static_cast<char>(c) << "'";
      EXPECT_GT(g->advance, 0) << f->name << " '" << static_cast<char>(c) << "'";
    }
    ASSERT_NE(f->find(' '), nullptr) << f->name;
    EXPECT_GT(f->find(' ')->advance, 0.2) << f->name;
  }
}

// Glyphs pinned point for point (font units, y down): a curve cut into its pieces and a dot, a
// stroke from a point to itself, which must survive reading.
TEST(ShippedFonts, GlyphsReadPointForPoint) {
  const std::string dir = paths::data_dir() + "/data/fonts/svg/";
  const Font tech = load_svg_font(dir + "EMSTech.svg");
  const Glyph* cedilla =
      tech.find(U'\u00B8');  // M391.0 15.8C384.03 -57.88 455.97 -137.54 312.15 -123.18
  ASSERT_NE(cedilla, nullptr);
  EXPECT_DOUBLE_EQ(cedilla->advance, 747);
  ASSERT_EQ(cedilla->strokes.size(), 1u);
  const Polyline& curve = cedilla->strokes[0];
  ASSERT_EQ(curve.size(), 33u);  // the move and 32 pieces
  EXPECT_DOUBLE_EQ(curve[0].x, 391);
  EXPECT_DOUBLE_EQ(curve[0].y, -15.8);
  EXPECT_DOUBLE_EQ(curve[16].x, 402.89389499999999);
  EXPECT_DOUBLE_EQ(curve[16].y, 86.706039500000003);
  EXPECT_DOUBLE_EQ(curve[32].x, 312.15494);
  EXPECT_DOUBLE_EQ(curve[32].y, 123.18363);

  const Font invite = load_svg_font(dir + "EMSInvite.svg");
  const Glyph* m = invite.find('M');
  ASSERT_NE(m, nullptr);
  ASSERT_EQ(m->strokes.size(), 4u);
  ASSERT_EQ(m->strokes[1].size(), 2u);
  EXPECT_DOUBLE_EQ(m->strokes[1][0].x, 1316.7);
  EXPECT_DOUBLE_EQ(m->strokes[1][1].x, 1316.7);
  EXPECT_DOUBLE_EQ(m->strokes[1][1].y, -813);
}

TEST(ShippedFonts, FindByNameIgnoresCaseAndListsNamesOnError) {
  EXPECT_EQ(find_font("hersheyscripts")->name, "HersheyScripts");
  try {
    find_font("NoSuchFont");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("HersheyScripts"));
  }
  EXPECT_TRUE(find_font("HersheyScripts")->script);   // its letters join
  EXPECT_FALSE(find_font("HersheyFutural")->script);  // a print hand does not
}

TEST(ShippedFonts, AListOfFontsIsSplitAtCommasDroppingEmptyItems) {
  EXPECT_EQ(split_font_list("EMSAllure,HersheyScripts"),
            (std::vector<std::string>{"EMSAllure", "HersheyScripts"}));
  EXPECT_EQ(split_font_list(",a,,b,"), (std::vector<std::string>{"a", "b"}));
  EXPECT_TRUE(split_font_list("").empty());
}

}  // namespace
