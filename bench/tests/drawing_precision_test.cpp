// Issue 12: the virtual machine draws the SVG test card (circles, a grid, text as paths) and its
// deviation is measured as the handwriting's is; the issue-9 tolerance is 0.3 mm with the profile's
// backlash and no compensation. Geometry only: simulated time is reported, never asserted.
#include "bench/drawing_precision.h"

#include <gtest/gtest.h>

#include <string>

namespace {

const std::string kCard = std::string(PENSCRIPT_PLOT_DATA) + "/test-card.svg";

TEST(DrawingPrecision, TestCardWithinTolerance) {
  const machine::Profile profile = machine::default_profile();
  ASSERT_GT(profile.axes[0].backlash_mm, 0) << "the tolerance is for a machine with backlash";
  bench::DrawingPrecisionOptions o;
  o.file = kCard;
  const nlohmann::json j = bench::run_drawing_precision(profile, o);
  const double plain = j["max_deviation_mm"].get<double>();
  const double ideal = j["no_backlash"]["max_deviation_mm"].get<double>();
  const double comp = j["compensated_max_deviation_mm"].get<double>();
  std::printf("test card: max %.3f mm, p99 %.3f mm; compensated %.3f mm; no backlash %.3f mm\n",
              plain, j["p99_deviation_mm"].get<double>(), comp, ideal);
  EXPECT_LE(plain, 0.3);
  EXPECT_LE(comp, 0.1);
  // The measure sees the backlash: without it the same job is drawn closer.
  EXPECT_LT(ideal, plain);
  EXPECT_GT(j["strokes"].get<size_t>(), 50u);
  EXPECT_EQ(j["underruns"].get<size_t>(), 0u);
  // Ordering cut the pen-up travel.
  EXPECT_LT(j["pen_up_after_mm"].get<double>(), j["pen_up_before_mm"].get<double>());
}

TEST(DrawingPrecision, BadFileIsRefused) {
  bench::DrawingPrecisionOptions o;
  o.file = std::string(PENSCRIPT_PLOT_DATA) + "/no-such-file.svg";
  EXPECT_ANY_THROW(bench::run_drawing_precision(machine::default_profile(), o));
}

}  // namespace
