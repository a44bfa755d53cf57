// Long lines in pieces (line_pieces.h): where a line is split, and how the pieces' ink is joined.
#include "synth/rnn/line_pieces.h"

#include <gtest/gtest.h>

namespace synth::rnn {
namespace {

using Pieces = std::vector<std::string>;

TEST(LinePieces, SplitsAtSpacesIntoPiecesOfAtMostTheLimit) {
  EXPECT_EQ(split_into_pieces("Thank you for the lovely flowers", 16),
            (Pieces{"Thank you for", "the lovely", "flowers"}));
  EXPECT_EQ(split_into_pieces("see you soon", 16), (Pieces{"see you soon"}));  // short: whole
  EXPECT_EQ(split_into_pieces("see you soon", 0), (Pieces{"see you soon"}));   // 0: never split
  // A word longer than a piece is a piece of its own, never cut.
  EXPECT_EQ(split_into_pieces("an extraordinarily long word", 8),
            (Pieces{"an", "extraordinarily", "long", "word"}));
  // Exactly the limit fits; only the spaces split at are dropped.
  EXPECT_EQ(split_into_pieces("abcd efgh ijkl", 9), (Pieces{"abcd efgh", "ijkl"}));
  EXPECT_EQ(split_into_pieces("ab  cd ef gh", 6), (Pieces{"ab  cd", "ef gh"}));
}

TEST(LinePieces, EveryCharacterButTheSplittingSpacesIsKept) {
  const std::string text = "  Meet me at the station at 12:30 on Monday, with the blue umbrella!";
  for (size_t limit : {4u, 8u, 16u, 24u}) {
    const Pieces pieces = split_into_pieces(text, limit);
    std::string joined;
    for (size_t i = 0; i < pieces.size(); ++i) {
      joined += (i ? " " : "") + pieces[i];
      EXPECT_NE(pieces[i].find_first_not_of(' '), std::string::npos) << "a piece without ink";
    }
    EXPECT_EQ(joined, text) << limit;
  }
}

ink::Ink piece(double x0, double x1, double t0, double t1) {
  ink::Ink ink;
  ink.strokes = {{{x0, 0, t0}, {x1, -2, t1}}};
  return ink;
}

TEST(LinePieces, JoinsPiecesAGapApartWithTheirTimesGoingOn) {
  const ink::Ink line = join_pieces(
      {piece(0, 10, 0, 1), piece(0.5, 6, 0, 0.5), piece(0, 4, 0, 0.2)}, {2.5, 2.5}, 2.5, "x");
  ASSERT_EQ(line.strokes.size(), 3u);
  EXPECT_EQ(line.text, "x");
  EXPECT_DOUBLE_EQ(line.strokes[0][0].x, 0);
  EXPECT_DOUBLE_EQ(line.strokes[1][0].x, 12.5);  // 10 + the gap; the piece's own 0.5 margin gone
  EXPECT_DOUBLE_EQ(line.strokes[1][1].x, 18);
  EXPECT_DOUBLE_EQ(line.strokes[2][0].x, 20.5);
  double t = -1;
  for (const ink::Stroke& s : line.strokes)
    for (const ink::Point& p : s) {
      EXPECT_GT(p.t, t);
      t = p.t;
    }
  // Ink without time stamps stays without.
  const ink::Ink untimed = join_pieces({piece(0, 1, 0, 0), piece(0, 1, 0, 0)}, {2.5}, 2.5, "y");
  for (const ink::Stroke& s : untimed.strokes)
    for (const ink::Point& p : s) EXPECT_EQ(p.t, 0);
}

// Three words of two strokes each; the strokes of a word overlap or nearly touch.
ink::Ink three_words() {
  ink::Ink ink;
  ink.text = "ab cd ef";
  ink.strokes = {{{0, 0, 0}, {2, 0, 0}},   {{1.5, 0, 0}, {3, 0, 0}},     // "ab": 0-3
                 {{6, 0, 0}, {7, 0, 0}},   {{7.2, 0, 0}, {9, 0, 0}},     // "cd": 6-9, a 0.2 gap
                 {{11, 0, 0}, {12, 0, 0}}, {{12.1, 0, 0}, {14, 0, 0}}};  // "ef": 11-14
  return ink;
}

TEST(LinePieces, MeasuresTheWordGapsOfTheInkItself) {
  const std::vector<double> gaps = word_gaps(three_words(), 2);
  ASSERT_EQ(gaps.size(), 2u);  // the two widest: between words, not the 0.2 and 0.1 inside them
  EXPECT_DOUBLE_EQ(gaps[0], 3.0);
  EXPECT_DOUBLE_EQ(gaps[1], 2.0);
  EXPECT_EQ(word_gaps(three_words(), 9).size(), 4u);  // no more gaps than there are
  // Between pieces: the median of the pieces' word gaps; without two words in any, the fallback.
  ink::Ink one_word = piece(0, 4, 0, 0);
  one_word.text = "abcd";
  EXPECT_DOUBLE_EQ(piece_gap({three_words(), one_word, three_words()}, 1.1), 3.0);
  EXPECT_DOUBLE_EQ(piece_gap({one_word, one_word}, 1.1), 1.1);
}

}  // namespace
}  // namespace synth::rnn
