// Cancelling the sampler (synth/cancel.h): a cancelled sampling ends at its next step with
// synth::Cancelled, and a token that never says stop changes no ink.
#include <gtest/gtest.h>

#include <thread>

#include "synth/rnn/sampler.h"
#include "synth/rnn/trainer.h"

namespace synth::rnn {
namespace {

// The tiny network of sampler_test.cpp with a slow attention, so a line takes many steps.
Sampler tiny_sampler() {
  ModelInfo info;
  info.sizes = {16, 2, 3, 4};
  info.alphabet = " abc";
  info.norm.mean = {0.3f, 0.0f};
  info.norm.std = {0.5f, 0.7f};
  return Sampler(initial_model(info, 1), "<tiny>");
}

const std::vector<std::string> kTexts = {"abc cab bca abc cab", "ab ba", "cabcab", "a b c"};

TEST(SamplerCancel, ATokenThatNeverSaysStopChangesNoInk) {
  const Sampler sampler = tiny_sampler();
  for (int threads : {1, 2}) {
    SampleOptions o;
    o.seed = 9;
    o.threads = threads;
    const auto plain = sampler.sample(kTexts, o);
    CancelToken token;
    o.cancel = &token;
    const auto watched = sampler.sample(kTexts, o);
    ASSERT_EQ(plain.size(), watched.size());
    size_t points = 0;
    for (size_t i = 0; i < plain.size(); ++i) {
      EXPECT_EQ(plain[i].offsets, watched[i].offsets) << threads << " threads, line " << i;
      EXPECT_EQ(plain[i].retries, watched[i].retries);
      points += plain[i].offsets.size();
    }
    // It was looked at once a step: at least once per point kept.
    EXPECT_GE(token.looks(), points);
  }
}

TEST(SamplerCancel, SamplingStopsAtTheFirstStepAfterTheBudget) {
  const Sampler sampler = tiny_sampler();
  SampleOptions o;
  CancelToken counted;
  o.cancel = &counted;
  sampler.sample(kTexts, o);
  ASSERT_GT(counted.looks(), 100u) << "the lines are too short to stop in the middle";
  CancelToken budget(10);
  o.cancel = &budget;
  EXPECT_THROW(sampler.sample(kTexts, o), Cancelled);
  EXPECT_EQ(budget.looks(), 11u);  // ten steps, then the look that stopped it
  // Over two threads each stops at its next look.
  CancelToken shared(10);
  o.cancel = &shared;
  o.threads = 2;
  EXPECT_THROW(sampler.sample(kTexts, o), Cancelled);
  EXPECT_LE(shared.looks(), 12u);
}

TEST(SamplerCancel, CancelFromAnotherThreadEndsWithinAStepPerThread) {
  const Sampler sampler = tiny_sampler();
  SampleOptions o;
  // Forty lines: many times the steps the main thread waits for below.
  const std::vector<std::string> texts(40, kTexts[0]);
  CancelToken token;
  o.cancel = &token;
  o.threads = 2;
  bool cancelled = false;
  std::thread sampling([&] {
    try {
      sampler.sample(texts, o);
    } catch (const Cancelled&) {
      cancelled = true;
    }
  });
  while (token.looks() < 50) std::this_thread::yield();
  token.cancel();
  const uint64_t at_cancel = token.looks();
  sampling.join();
  EXPECT_TRUE(cancelled);
  // Each thread may be mid-step when the flag is set: one more look each, then it stops.
  EXPECT_LE(token.looks(), at_cancel + 2);
}

TEST(SamplerCancel, ATokenCancelledBeforehandStopsBeforeTheFirstStep) {
  const Sampler sampler = tiny_sampler();
  SampleOptions o;
  CancelToken token;
  token.cancel();
  o.cancel = &token;
  EXPECT_THROW(sampler.sample(kTexts, o), Cancelled);
  EXPECT_EQ(token.looks(), 1u);
}

}  // namespace
}  // namespace synth::rnn
