// How a document is cut into parts and set back together (line_plan.h).
#include "synth/rnn/line_plan.h"

#include <gtest/gtest.h>

namespace synth::rnn {
namespace {

TEST(LinePlan, CutsLinesIntoNetworkAndFontPartsWithTheirOwnStreams) {
  const LinePlan plan = plan_lines({"  ", "It costs $5 now", "see you soon"}, 8, "$");
  EXPECT_EQ(plan.network_texts, (std::vector<std::string>{"It costs", "5 now", "see you", "soon"}));
  EXPECT_EQ(plan.font_texts, (std::vector<std::string>{"$"}));
  // Line 1's network parts are its stream and the next ones; line 2 begins with its own.
  EXPECT_EQ(plan.stream_ids,
            (std::vector<size_t>{1, 1 + kPieceStreamStride, 2, 2 + kPieceStreamStride}));
  ASSERT_EQ(plan.parts.size(), 5u);  // the blank line has none
  EXPECT_TRUE(plan.parts[1].by_font);
  EXPECT_FALSE(plan.parts[1].joined);  // "costs $": a word's gap
  EXPECT_TRUE(plan.parts[2].joined);   // "$5": a letter's
  EXPECT_EQ(plan.parts[4].line, 2u);
}

ink::Ink bar(double width) {
  ink::Ink ink;
  ink.strokes = {{{0, 0, 0}, {width, 0, 0}}};
  return ink;
}

TEST(LinePlan, SetsPartsAWordOrALettersGapApartAndKeepsBlankLines) {
  const std::vector<std::string> lines = {"", "ab $c"};
  const LinePlan plan = plan_lines(lines, 0, "$");  // "ab", "$" (apart), "c" (joined)
  ASSERT_EQ(plan.parts.size(), 3u);
  std::vector<ink::Ink> network = {bar(2), bar(1)}, font = {bar(1)};
  network[0].text = "ab";
  const auto out = assemble_lines(lines, plan, network, font, 2.0);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_TRUE(out[0].strokes.empty());
  EXPECT_EQ(out[1].text, "ab $c");
  ASSERT_EQ(out[1].strokes.size(), 3u);
  // No part has two words, so the word gap is 1.1 x-heights; the letter gap 0.3.
  EXPECT_NEAR(out[1].strokes[1][0].x, 2 + kPieceGapXHeights * 2.0, 1e-9);
  EXPECT_NEAR(out[1].strokes[2][0].x, 2 + kPieceGapXHeights * 2.0 + 1 + kLetterGapXHeights * 2.0,
              1e-9);
}

}  // namespace
}  // namespace synth::rnn
