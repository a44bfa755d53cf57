#include "link/rtt_estimator.h"

#include <gtest/gtest.h>

namespace {

using penscript::link::RttEstimator;

TEST(RttEstimator, BeforeAnySampleItWaitsTheCeiling) {
  const RttEstimator r(0.02, 1.0);
  EXPECT_FALSE(r.has_sample());
  EXPECT_DOUBLE_EQ(r.timeout_s(), 1.0);
}

TEST(RttEstimator, TheFirstSampleGivesThreeRoundTrips) {
  RttEstimator r(0.001, 1.0);
  r.sample(0.010);  // RFC 6298: srtt = r, rttvar = r/2, timeout srtt + 4 rttvar
  EXPECT_DOUBLE_EQ(r.srtt_s(), 0.010);
  EXPECT_DOUBLE_EQ(r.rttvar_s(), 0.005);
  EXPECT_NEAR(r.timeout_s(), 0.030, 1e-12);
}

TEST(RttEstimator, ASteadyLinkConvergesOnItsRoundTrip) {
  RttEstimator r(0.0001, 1.0);
  r.sample(0.100);  // a slow first answer (a loaded computer)
  for (int i = 0; i < 200; ++i) r.sample(0.002);
  EXPECT_NEAR(r.srtt_s(), 0.002, 1e-6);
  EXPECT_LT(r.rttvar_s(), 1e-6);
  EXPECT_NEAR(r.timeout_s(), 0.002, 1e-5);
}

TEST(RttEstimator, AJitteryLinkWaitsForItsDeviationToo) {
  RttEstimator r(0.0001, 1.0);
  for (int i = 0; i < 200; ++i) r.sample(i % 2 ? 0.001 : 0.009);
  EXPECT_NEAR(r.srtt_s(), 0.005, 0.001);
  // Four mean deviations (about 4 ms each) above the mean: well past the slow answers.
  EXPECT_GT(r.timeout_s(), 0.015);
}

TEST(RttEstimator, TheTimeoutNeverGoesBelowTheFloor) {
  RttEstimator r(0.02, 1.0);
  for (int i = 0; i < 100; ++i) r.sample(0.0001);  // a USB cable: a tenth of a millisecond
  EXPECT_LT(r.srtt_s() + 4 * r.rttvar_s(), 0.001);
  EXPECT_DOUBLE_EQ(r.timeout_s(), 0.02);
}

TEST(RttEstimator, TheTimeoutNeverGoesAboveTheCeiling) {
  RttEstimator r(0.02, 1.0);
  r.sample(3.0);  // a Bluetooth adapter asleep
  EXPECT_DOUBLE_EQ(r.timeout_s(), 1.0);
  for (int i = 0; i < 50; ++i) r.sample(i % 2 ? 0.3 : 1.3);  // slow and jittery
  EXPECT_GT(r.srtt_s() + 4 * r.rttvar_s(), 2.0);
  EXPECT_DOUBLE_EQ(r.timeout_s(), 1.0);
}

TEST(RttEstimator, ATimeoutDoublesTheNextTwiceAtMostUntilAFreshSample) {
  RttEstimator r(0.02, 1.0);
  for (int i = 0; i < 100; ++i) r.sample(0.0001);
  r.backoff();
  EXPECT_DOUBLE_EQ(r.timeout_s(), 0.04);
  r.backoff();
  EXPECT_DOUBLE_EQ(r.timeout_s(), 0.08);
  for (int i = 0; i < 10; ++i) r.backoff();
  EXPECT_DOUBLE_EQ(r.timeout_s(), 0.08);  // four times at most
  RttEstimator slow(0.02, 1.0);
  slow.sample(0.3);
  for (int i = 0; i < 10; ++i) slow.backoff();
  EXPECT_DOUBLE_EQ(slow.timeout_s(), 1.0);  // and never above the ceiling
  r.sample(0.0001);
  EXPECT_DOUBLE_EQ(r.timeout_s(), 0.02);
}

TEST(RttEstimator, ANonsenseSampleIsIgnored) {
  RttEstimator r(0.02, 1.0);
  r.sample(-0.5);  // a clock that stepped back
  EXPECT_FALSE(r.has_sample());
  EXPECT_DOUBLE_EQ(r.timeout_s(), 1.0);
}

}  // namespace
