#include "classifier.h"

#include <gtest/gtest.h>

#include "synth/font/rng.h"

namespace humanlike {
namespace {

// `groups` groups of `per_group` samples of each label; label 1 shifted by `shift` in feature 0.
std::vector<Sample> two_clouds(double shift, int groups, int per_group, uint64_t seed) {
  synth::font::Rng rng(seed);
  std::vector<Sample> out;
  for (int g = 0; g < groups; ++g)
    for (int label = 0; label < 2; ++label)
      for (int i = 0; i < per_group; ++i)
        out.push_back(
            {{rng.normal() + label * shift, rng.normal(), 10 + 5 * rng.normal()}, label, g});
  return out;
}

TEST(Classifier, SeparableDataIsToldApart) {
  EXPECT_GT(cross_validated_accuracy(two_clouds(20, 10, 10, 1), 5, 1), 0.99);
}

TEST(Classifier, IdenticalDistributionsAreChance) {
  double sum = 0;
  for (uint64_t seed = 1; seed <= 5; ++seed)
    sum += cross_validated_accuracy(two_clouds(0, 10, 20, seed), 5, seed);
  EXPECT_NEAR(sum / 5, 0.5, 0.06);
}

TEST(Classifier, PartlyOverlappingCloudsInBetween) {
  // Two unit normals one standard deviation apart: the best rule is right 69 % of the time.
  const double acc = cross_validated_accuracy(two_clouds(1, 10, 40, 3), 5, 3);
  EXPECT_NEAR(acc, 0.69, 0.05);
}

TEST(Classifier, FitRecoversTheSideOfAShift) {
  const std::vector<double> w = fit_logistic(two_clouds(2, 4, 50, 2));
  EXPECT_GT(w[0], 0.5);  // label 1 is larger in feature 0
  EXPECT_GT(predict(w, {3, 0, 10}), 0.9);
  EXPECT_LT(predict(w, {-1, 0, 10}), 0.1);
}

}  // namespace
}  // namespace humanlike
