// Which of a writer's lines primes the network.
#include "synth/rnn/style_sample.h"

#include <gtest/gtest.h>

namespace synth::rnn {
namespace {

std::vector<StyleSample> texts(const std::vector<std::string>& lines) {
  std::vector<StyleSample> out;
  for (const auto& t : lines) out.push_back({t, {}, t, 0});
  return out;
}

TEST(PrimingChoice, TheLineWithMostSmallLettersNotTheCapitalsAlphabet) {
  // A writer's alphabet in capitals has the most distinct characters, and shows none of the
  // small letters most text is written in.
  const auto samples =
      texts({"ABCDE FGHIJ KLMNO PQRST UVWXYZ", "the quick brown fox jumps", "over the lazy dog"});
  EXPECT_EQ(priming_choice(samples, {0, 1, 2}), 1u);
  EXPECT_EQ(priming_choice(samples, {0, 2}), 2u);
  EXPECT_EQ(priming_choice(samples, {0}), 0u);  // nothing else to choose
}

TEST(PrimingChoice, TiesGoToMoreCharactersThenTheShorterLine) {
  const auto samples = texts({"abc abc abc", "abc, abc.", "abc abc", "abc Abc"});
  EXPECT_EQ(priming_choice(samples, {0, 1}), 1u);  // the same letters, and punctuation
  EXPECT_EQ(priming_choice(samples, {0, 2}), 2u);  // the same characters: the shorter
  EXPECT_EQ(priming_choice(samples, {2, 3}), 3u);  // a capital is one more character
}

}  // namespace
}  // namespace synth::rnn
