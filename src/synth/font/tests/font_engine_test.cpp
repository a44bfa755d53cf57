// The font engine: coverage, unsupported text, one writer per document, variation and determinism.
#include "synth/font/font_engine.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "synth/font/font_library.h"
#include "synth/font/line_layout.h"

using namespace synth::font;
using ::testing::HasSubstr;

namespace {

std::string printable_ascii() {
  std::string s;
  for (char c = 0x20; c <= 0x7E; ++c) s += c;
  return s;
}

synth::Options with_style(const std::string& style, uint64_t seed = 1) {
  synth::Options o;
  o.style = style;
  o.seed = seed;
  return o;
}

TEST(FontEngine, EveryPrintableCharacterRendersInEveryFont) {
  FontEngine engine;
  for (const std::string& font : shipped_font_names()) {
    for (char c = 0x21; c <= 0x7E; ++c) {
      ink::Ink ink = engine.write_line(std::string(1, c), with_style(font));
      ASSERT_FALSE(ink.strokes.empty()) << font << " drew nothing for '" << c << "'";
      EXPECT_GT(ink::pen_down_length(ink), 0.05) << font << " '" << c << "'";
      auto box = ink::bounds(ink);
      EXPECT_LT(box.height(), 10 * 2.5) << font << " '" << c << "' is far too big";
    }
    EXPECT_NO_THROW(engine.write_line(printable_ascii(), with_style(font))) << font;
  }
}

TEST(FontEngine, UnsupportedCharactersAreListedOnceAndRefused) {
  FontEngine engine;
  EXPECT_EQ(engine.unsupported("plain ASCII ~!"), "");
  EXPECT_EQ(engine.unsupported("caf\xc3\xa9\tna\xc3\xa9\t"), "\xc3\xa9\t");
  try {
    engine.write_lines({"fine", "caf\xc3\xa9\tx"}, synth::Options{});
    FAIL() << "no error";
  } catch (const synth::UnsupportedText& e) {
    EXPECT_EQ(e.characters, "\xc3\xa9\t");
    EXPECT_THAT(e.what(), HasSubstr("U+00E9"));
    EXPECT_THAT(e.what(), HasSubstr("tab"));
  }
}

TEST(FontEngine, LinesStartAtZeroOnTheBaselineAndScaleWithXHeight) {
  FontEngine engine;
  synth::Options o = with_style("HersheyFutural");
  o.bias = 5;  // neat: little drift, so the measure is clean
  ink::Ink small = engine.write_line("common sense", o);
  o.x_height_mm = 5;
  ink::Ink big = engine.write_line("common sense", o);
  auto bs = ink::bounds(small), bb = ink::bounds(big);
  EXPECT_NEAR(bs.min_x, 0, 1e-9);
  // Nothing in "common sense" rises above the x-height.
  double xh = 2.5 * engine.writer_for(o).size;
  EXPECT_NEAR(-bs.min_y, xh, 0.15 * xh);
  EXPECT_NEAR(bb.width() / bs.width(), 2.0, 0.05);
}

TEST(FontEngine, SameSeedSameInkOtherSeedOtherInk) {
  FontEngine engine;
  auto a = engine.write_lines({"Hello there", "again"}, with_style("EMSAllure", 4));
  auto b = engine.write_lines({"Hello there", "again"}, with_style("EMSAllure", 4));
  auto c = engine.write_lines({"Hello there", "again"}, with_style("EMSAllure", 5));
  ASSERT_EQ(a.size(), 2u);
  EXPECT_EQ(ink::point_count(a[0]), ink::point_count(b[0]));
  EXPECT_EQ(a[0].strokes[0][3].x, b[0].strokes[0][3].x);
  EXPECT_EQ(a[1].strokes.back().back().t, b[1].strokes.back().back().t);
  EXPECT_NE(a[0].strokes[0][3].x, c[0].strokes[0][3].x);
  EXPECT_EQ(a[0].text, "Hello there");
}

// Cancelling (synth/cancel.h) stops before the next line; a token not cancelled changes no ink.
TEST(FontEngine, CancelStopsBetweenLinesAndOtherwiseChangesNothing) {
  FontEngine engine;
  const std::vector<std::string> lines = {"Hello there", "again", "and once more"};
  synth::Options o = with_style("EMSAllure", 4);
  const auto plain = engine.write_lines(lines, o);
  synth::CancelToken never;
  o.cancel = &never;
  const auto watched = engine.write_lines(lines, o);
  ASSERT_EQ(watched.size(), plain.size());
  for (size_t i = 0; i < plain.size(); ++i) {
    ASSERT_EQ(ink::point_count(watched[i]), ink::point_count(plain[i]));
    EXPECT_EQ(watched[i].strokes.back().back().x, plain[i].strokes.back().back().x);
  }
  EXPECT_EQ(never.looks(), lines.size());
  synth::CancelToken two_lines(2);
  o.cancel = &two_lines;
  EXPECT_THROW(engine.write_lines(lines, o), synth::Cancelled);
  EXPECT_EQ(two_lines.looks(), 3u);
}

// Futural draws 'o' as one closed stroke: each stroke of "oooo" is one letter.
std::vector<ink::Box> letter_boxes(const ink::Ink& ink) {
  std::vector<ink::Box> boxes;
  for (const auto& s : ink.strokes) {
    ink::Ink one;
    one.strokes = {s};
    boxes.push_back(ink::bounds(one));
  }
  return boxes;
}

double spread_of_widths(const ink::Ink& ink) {
  auto boxes = letter_boxes(ink);
  double lo = 1e9, hi = 0;
  for (auto& b : boxes) lo = std::min(lo, b.width()), hi = std::max(hi, b.width());
  return (hi - lo) / hi;
}

TEST(FontEngine, RepeatedLettersDifferButStayAlike) {
  FontEngine engine;
  ink::Ink ink = engine.write_line("oooooooo", with_style("HersheyFutural", 3));
  auto boxes = letter_boxes(ink);
  ASSERT_EQ(boxes.size(), 8u);
  for (size_t i = 1; i < boxes.size(); ++i) {
    EXPECT_GT(std::fabs(boxes[i].width() - boxes[0].width()) +
                  std::fabs(boxes[i].height() - boxes[0].height()),
              1e-4)
        << "letter " << i << " is a copy of letter 0";
    EXPECT_NEAR(boxes[i].width(), boxes[0].width(), 0.25 * boxes[0].width());
  }
}

TEST(FontEngine, HigherBiasIsNeater) {
  FontEngine engine;
  double wild = 0, neat = 0;
  for (uint64_t seed = 1; seed <= 6; ++seed) {
    synth::Options o = with_style("HersheyFutural,writer=3", seed);
    o.bias = 0;
    wild += spread_of_widths(engine.write_line("oooooooooo", o));
    o.bias = 3;
    neat += spread_of_widths(engine.write_line("oooooooooo", o));
  }
  EXPECT_LT(neat, 0.5 * wild);
}

// Width per character of a fixed text: a writer's size and letter width, measured from the ink.
double width_of(FontEngine& engine, const std::string& style, uint64_t seed,
                const std::string& text) {
  return ink::bounds(engine.write_line(text, with_style(style, seed))).width();
}

// The default neatness is the network's (kDefaultBias); the font engine writes its usual
// variation there, so its default ink does not move with that choice.
TEST(FontEngine, TheDefaultBiasGivesTheUsualVariation) {
  EXPECT_EQ(variation_from_bias(synth::kDefaultBias), 1.0);
  EXPECT_GT(variation_from_bias(synth::kDefaultBias - 0.75), 2.0);
  EXPECT_LT(variation_from_bias(synth::kDefaultBias + 1.0), 0.5);
}

TEST(FontEngine, ADocumentKeepsOneWritersHand) {
  FontEngine engine;
  const std::string text = "minimum announcement";
  // Two writers whose habits differ in size x width by more than 15 %.
  auto fonts = shipped_fonts();
  int64_t a = 0, b = 1;
  auto extent = [&](int64_t id) {
    WriterStyle w = make_writer(id, fonts);
    return w.size * w.width;
  };
  while (std::fabs(extent(a) / extent(b) - 1) < 0.15) ++b;
  const std::string sa = "HersheyScripts,writer=" + std::to_string(a);
  const std::string sb = "HersheyScripts,writer=" + std::to_string(b);
  // Within one document (one writer): the lines are alike but not identical.
  auto lines = engine.write_lines({text, text, text, text}, with_style(sa, 9));
  std::vector<double> widths;
  for (auto& l : lines) widths.push_back(ink::bounds(l).width());
  for (double w : widths) EXPECT_NEAR(w, widths[0], 0.06 * widths[0]);
  EXPECT_NE(lines[0].strokes[0][2].x, lines[1].strokes[0][2].x);
  // Across writers the difference is larger than within one.
  double wa = width_of(engine, sa, 9, text), wb = width_of(engine, sb, 9, text);
  EXPECT_GT(std::fabs(wa / wb - 1), 0.1);
}

TEST(FontEngine, ScriptLettersJoin) {
  FontEngine engine;
  synth::Options o = with_style("HersheyScripts");
  ink::Ink joined = engine.write_line("minimum", o);
  size_t separate = 0;
  auto font = find_font("HersheyScripts");
  for (char c : std::string("minimum"))
    separate += font->find(static_cast<char32_t>(c))->strokes.size();
  EXPECT_LT(joined.strokes.size() + 3, separate);
}

TEST(FontEngine, StylesParseAndBadStylesFailClearly) {
  StyleChoice c = parse_style("EMSAllure, writer=12");
  EXPECT_EQ(c.font, "EMSAllure");
  EXPECT_TRUE(c.has_writer);
  EXPECT_EQ(c.writer, 12);
  EXPECT_THROW(parse_style("writer=x"), std::invalid_argument);
  EXPECT_THROW(parse_style("A,B"), std::invalid_argument);
  FontEngine engine;
  EXPECT_THROW(engine.write_line("hi", with_style("NoSuchFont")), std::invalid_argument);
  EXPECT_EQ(engine.writer_for(with_style("writer=5")).font->name,
            make_writer(5, shipped_fonts()).font->name);
  EXPECT_EQ(engine.writer_for(synth::Options{}).font->name, default_font_name());
  synth::Options bad;
  bad.x_height_mm = -1;
  EXPECT_THROW(engine.write_line("hi", bad), std::invalid_argument);
  EXPECT_TRUE(engine.write_line("", synth::Options{}).strokes.empty());
  EXPECT_TRUE(engine.write_line("   ", synth::Options{}).strokes.empty());
}

TEST(FontEngine, RegisteredAsFont) {
  auto e = make_font_engine();
  EXPECT_EQ(e->name(), "font");
}

}  // namespace
