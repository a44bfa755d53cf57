#include "compare.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "synth/font/rng.h"

namespace humanlike {
namespace {

TEST(Compare, QuartilesLeaveOutMissingValues) {
  const Quartiles q = quartiles({4, NAN, 1, 3, 2, 5});
  EXPECT_EQ(q.n, 5u);
  EXPECT_DOUBLE_EQ(q.q1, 2);
  EXPECT_DOUBLE_EQ(q.median, 3);
  EXPECT_DOUBLE_EQ(q.q3, 4);
  EXPECT_TRUE(std::isnan(quartiles({NAN}).median));
}

// Lines of 10 writers; the source differs from people in curvature only, and has no speed.
TEST(Compare, TellApartUsesTheFeaturesBothSidesHave) {
  synth::font::Rng rng(4);
  std::vector<Features> people, source;
  std::vector<int> groups;
  for (int i = 0; i < 200; ++i) {
    Features p{}, s{};
    for (size_t k = 0; k < kFeatures; ++k) p[k] = s[k] = rng.normal();
    s[kCurvature] += 6;
    s[kSpeed] = NAN;
    people.push_back(p);
    source.push_back(s);
    groups.push_back(i % 10);
  }
  const Separation apart = tell_apart(people, source, groups, 5, 1);
  EXPECT_GT(apart.accuracy, 0.99);
  EXPECT_EQ(apart.features.size(), kFeatures - 1);
  EXPECT_EQ(std::count(apart.features.begin(), apart.features.end(), "speed"), 0);
  // Alike in every feature but a few lines' noise: chance.
  EXPECT_NEAR(tell_apart(people, people, groups, 5, 1).accuracy, 0.5, 0.1);
}

}  // namespace
}  // namespace humanlike
