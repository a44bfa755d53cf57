// Symbols written by the font engine (symbol_fallback.h): where a piece is split into runs.
#include "synth/rnn/symbol_fallback.h"

#include <gtest/gtest.h>

namespace synth::rnn {
namespace {

std::string describe(const std::vector<TextRun>& runs) {
  std::string s;
  for (const TextRun& r : runs)
    s += std::string(s.empty() ? "" : " ") + (r.joined ? "+" : "") + (r.by_font ? "F[" : "N[") +
         r.text + "]";
  return s;
}

TEST(SymbolFallback, APieceWithoutSymbolsIsOneNetworkRunUnchanged) {
  EXPECT_EQ(describe(split_font_runs("  see you soon", "$%")), "N[  see you soon]");
  EXPECT_EQ(describe(split_font_runs("50% off", "")), "N[50% off]");  // "" : no fallback
}

TEST(SymbolFallback, SymbolsAreFontRunsJoinedInsideAWordAndApartAfterASpace) {
  EXPECT_EQ(describe(split_font_runs("It costs $56, 50% off", "$%")),
            "N[It costs] F[$] +N[56, 50] +F[%] N[off]");
  EXPECT_EQ(describe(split_font_runs("bob@example.com", "@")), "N[bob] +F[@] +N[example.com]");
  EXPECT_EQ(describe(split_font_runs("a & b", "&")), "N[a] F[&] N[b]");
  EXPECT_EQ(describe(split_font_runs("<>", "<>")), "F[<>]");
  EXPECT_EQ(describe(split_font_runs("& #", "&#")), "F[&] F[#]");
}

TEST(SymbolFallback, PunctuationTouchingASymbolGoesWithIt) {
  // A lone "," or ")" would be a run the network writes badly.
  EXPECT_EQ(describe(split_font_runs("(50%), ok", "%")), "N[(50] +F[%),] N[ok]");
  EXPECT_EQ(describe(split_font_runs("\"#1\"", "#")), "F[\"#] +N[1\"]");
}

TEST(SymbolFallback, EveryCharacterButTheSpacesBetweenRunsIsKept) {
  const std::string text = "Is 3*4=12? Yes; (and 7+5 <13 > 11) & 50% of $8 @ home.";
  std::string kept, original;
  for (const TextRun& r : split_font_runs(text, "$%&#@+=<>")) kept += r.text;
  for (char c : text)
    if (c != ' ') original += c;
  std::string kept_no_spaces;
  for (char c : kept)
    if (c != ' ') kept_no_spaces += c;
  EXPECT_EQ(kept_no_spaces, original);
}

}  // namespace
}  // namespace synth::rnn
