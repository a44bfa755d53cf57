#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "ink/ink_json.h"
#include "synth/font/font_engine.h"
#include "synth/rnn/model_file.h"
#include "synth/rnn/rnn_engine.h"
#include "synth/rnn/style.h"
#include "synth/rnn/tests/synthetic.h"
#include "synth/rnn/trainer.h"

namespace synth::rnn {
namespace {

std::string tiny_model_path() {
  ModelInfo info;
  info.sizes = {16, 2, 3, 4};
  info.alphabet = " abc";
  info.norm.mean = {0.3f, 0.0f};
  info.norm.std = {0.3f, 0.3f};
  const std::string path = testing::temp_dir("engine") + "/m.psrnn";
  ModelFile file = initial_model(info, 11);
  // A fast-moving attention, so a random network still finishes its lines.
  for (int j = 0; j < 3; ++j) file.tensors.at("p/win_b").data[size_t(6 + j)] = -1.0f;
  save_model_file(file, path);
  return path;
}

TEST(RnnEngine, WritesLinesOnTheBaselineFromZero) {
  auto engine = make_rnn_engine(tiny_model_path(), 2);
  EXPECT_EQ(engine->name(), "rnn");
  Options o;
  o.style = "none";
  o.x_height_mm = 4;
  const auto lines = engine->write_lines({"abc", "", "cab", "ab"}, o);
  ASSERT_EQ(lines.size(), 4u);
  EXPECT_EQ(lines[0].text, "abc");
  EXPECT_TRUE(lines[1].strokes.empty());
  for (size_t i : {0u, 2u, 3u}) {
    ASSERT_FALSE(lines[i].strokes.empty()) << i;
    EXPECT_NEAR(ink::bounds(lines[i]).min_x, 0.0, 1e-9);
  }
  // Same seed, same ink; the threads do not change it.
  auto single = make_rnn_engine(tiny_model_path(), 1);
  const auto again = single->write_lines({"abc", "", "cab", "ab"}, o);
  for (size_t i = 0; i < 4; ++i) EXPECT_EQ(ink::point_count(again[i]), ink::point_count(lines[i]));
  EXPECT_EQ(again[2].strokes[0][0].x, lines[2].strokes[0][0].x);
}

// A line longer than a piece is written as pieces side by side, left to right, each with ink,
// and the first piece is what the whole line's stream begins with.
TEST(RnnEngine, WritesALongLineInPiecesSideBySide) {
  const std::string path = tiny_model_path();
  Options o;
  o.style = "none";
  o.x_height_mm = 4;
  const std::string text = "abc cab ba ab cc";
  const ink::Ink whole = make_rnn_engine(path, 1, 0)->write_line(text, o);
  const ink::Ink pieces = make_rnn_engine(path, 1, 7)->write_line(text, o);  // "abc cab", ...
  EXPECT_EQ(pieces.text, text);
  EXPECT_NE(ink::point_count(pieces), ink::point_count(whole));
  EXPECT_NEAR(ink::bounds(pieces).min_x, 0.0, 1e-9);
  // The pieces one by one, in order, each starting after the one before ends.
  auto by_piece = make_rnn_engine(path, 1, 0);
  const ink::Ink first = by_piece->write_line("abc cab", o);
  ASSERT_GE(pieces.strokes.size(), first.strokes.size());
  EXPECT_EQ(pieces.strokes[0][0].x, first.strokes[0][0].x);
  EXPECT_GT(ink::bounds(pieces).max_x, ink::bounds(first).max_x + 4.0);  // a gap and more ink
}

TEST(RnnEngine, PenscriptModelNamesAnotherNetwork) {
  const std::string shipped = default_model_path();
  const std::string path = tiny_model_path();
  ::setenv("PENSCRIPT_MODEL", path.c_str(), 1);
  EXPECT_EQ(default_model_path(), path);
  Options o;
  o.style = "none";
  EXPECT_FALSE(make_rnn_engine()->write_line("abc", o).strokes.empty());
  ::setenv("PENSCRIPT_MODEL", "", 1);  // empty: as unset
  EXPECT_EQ(default_model_path(), shipped);
  ::unsetenv("PENSCRIPT_MODEL");
  EXPECT_EQ(default_model_path(), shipped);
}

// Options::cancel reaches the sampler: a cancelled write throws, one not cancelled writes the
// same ink as without a token.
TEST(RnnEngine, CancelReachesTheSamplerAndOtherwiseChangesNoInk) {
  auto engine = make_rnn_engine(tiny_model_path(), 2);
  Options o;
  o.style = "none";
  const auto plain = engine->write_lines({"abc", "cab"}, o);
  CancelToken never;
  o.cancel = &never;
  const auto watched = engine->write_lines({"abc", "cab"}, o);
  EXPECT_GT(never.looks(), 0u);
  for (size_t i = 0; i < plain.size(); ++i) {
    ASSERT_EQ(ink::point_count(watched[i]), ink::point_count(plain[i])) << i;
    EXPECT_EQ(watched[i].strokes.back().back().x, plain[i].strokes.back().back().x) << i;
  }
  CancelToken cancelled;
  cancelled.cancel();
  o.cancel = &cancelled;
  EXPECT_THROW(engine->write_lines({"abc", "cab"}, o), Cancelled);
}

// --temperature reaches the sampler: the same seed with less noise writes other ink.
TEST(RnnEngine, TemperatureChangesTheInkOfOneSeed) {
  auto engine = make_rnn_engine(tiny_model_path(), 1);
  Options o;
  o.style = "none";
  const auto xy = [](const ink::Ink& ink) {
    std::vector<double> v;
    for (const auto& s : ink.strokes)
      for (const auto& p : s) v.insert(v.end(), {p.x, p.y});
    return v;
  };
  const auto first = xy(engine->write_line("abcab", o));
  EXPECT_EQ(xy(engine->write_line("abcab", o)), first);
  o.temperature = 0.2;
  EXPECT_NE(xy(engine->write_line("abcab", o)), first);
}

TEST(RnnEngine, RefusesUnknownCharactersListingThem) {
  auto engine = make_rnn_engine(tiny_model_path(), 1);
  EXPECT_EQ(engine->unsupported("abxcyx"), "xy");
  Options o;
  o.style = "none";
  try {
    engine->write_lines({"abc", "axb", "yy"}, o);
    FAIL() << "unknown characters were accepted";
  } catch (const UnsupportedText& e) {
    EXPECT_EQ(e.characters, "xy");
  }
}

// Without --style a network is primed with the line beside its file (<model>.style.json), so the
// shipped network and another one each write in the hand chosen for them; without one, unprimed.
TEST(RnnEngine, WritesInTheStyleBesideItsFileByDefault) {
  const std::string path = tiny_model_path();
  const std::string beside = path.substr(0, path.size() - 6) + ".style.json";
  std::filesystem::remove(beside);
  EXPECT_EQ(default_style_path(path), "");
  Options o;
  o.x_height_mm = 4;
  o.style = "none";
  const ink::Ink unprimed = make_rnn_engine(path, 1)->write_line("cab", o);
  o.style = "";
  EXPECT_EQ(ink::to_json(make_rnn_engine(path, 1)->write_line("cab", o)), ink::to_json(unprimed));

  ink::Ink style;
  style.text = "ab";
  style.strokes = {{{0, 0, 0}, {1, 1, 0.05}, {2, 0, 0.1}}, {{3, 0, 0.2}, {3, 2, 0.25}}};
  ink::save_json(style, beside);
  EXPECT_EQ(default_style_path(path), beside);
  const ink::Ink primed = make_rnn_engine(path, 1)->write_line("cab", o);
  EXPECT_NE(ink::to_json(primed), ink::to_json(unprimed));
  o.style = beside;  // the same line named outright
  EXPECT_EQ(ink::to_json(make_rnn_engine(path, 1)->write_line("cab", o)), ink::to_json(primed));
  std::filesystem::remove(beside);
}

// The symbols the font writes better (symbol_fallback.h) come from the font engine, set in the
// line a letter's gap after the network's ink; a line without them is the network's alone.
TEST(RnnEngine, WritesFallbackSymbolsWithTheFontEngine) {
  const std::string path = tiny_model_path();
  Options o;
  o.style = "none";
  o.x_height_mm = 4;
  auto plain = make_rnn_engine(path, 1, kPieceChars, "");
  auto fallback = make_rnn_engine(path, 1, kPieceChars, "c");
  EXPECT_EQ(ink::to_json(fallback->write_line("ab ba", o)),
            ink::to_json(plain->write_line("ab ba", o)));

  const ink::Ink line = fallback->write_line("abcab", o);
  EXPECT_EQ(line.text, "abcab");
  // "ab" (the line's own stream, as if written alone), then the font's "c", then "ab" again.
  const ink::Ink ab = plain->write_line("ab", o);
  font::FontEngine font;
  Options fo = o;
  fo.style = "HersheyFutural,plain";
  const ink::Ink c = font.write_line("c", fo);
  ASSERT_GT(line.strokes.size(), ab.strokes.size() + c.strokes.size());
  for (size_t k = 0; k < ab.strokes.size(); ++k)
    EXPECT_EQ(line.strokes[k][0].x, ab.strokes[k][0].x) << k;
  ink::Ink symbol;
  symbol.strokes.assign(line.strokes.begin() + long(ab.strokes.size()),
                        line.strokes.begin() + long(ab.strokes.size() + c.strokes.size()));
  EXPECT_NEAR(ink::bounds(symbol).min_x, ink::bounds(ab).max_x + 0.3 * 4, 1e-9);
  for (size_t k = 0; k < c.strokes.size(); ++k) {
    ASSERT_EQ(symbol.strokes[k].size(), c.strokes[k].size());
    for (size_t j = 0; j < c.strokes[k].size(); ++j)
      EXPECT_EQ(symbol.strokes[k][j].y, c.strokes[k][j].y);
  }
}

TEST(RnnEngine, MissingModelAndUnknownStyleAreClearErrors) {
  try {
    make_rnn_engine("/nonexistent/handwriting.psrnn");
    FAIL();
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("penscript train"), std::string::npos) << e.what();
  }
  auto engine = make_rnn_engine(tiny_model_path(), 1);
  Options o;
  o.style = "no-such-style";
  EXPECT_THROW(engine->write_lines({"abc"}, o), std::invalid_argument);
  o.style = "none";
  o.x_height_mm = -1;
  EXPECT_THROW(engine->write_lines({"abc"}, o), std::invalid_argument);
}

}  // namespace
}  // namespace synth::rnn
