#include "vm/mechanism.h"

#include <gtest/gtest.h>

#include <cmath>

namespace {

const uint8_t kSequence[8] = {0x1, 0x3, 0x2, 0x6, 0x4, 0xc, 0x8, 0x9};

// Drives one axis of the mechanism by whole half-steps, one every 1 ms.
struct Driver {
  vm::Mechanism& m;
  uint64_t t = 0;
  void move(int axis, double mm) {
    const int steps = static_cast<int>(std::lround(mm * m.axis(axis).params().steps_per_mm));
    const int dir = steps > 0 ? 1 : -1;
    for (int i = 0; i != steps; i += dir) {
      const int64_t phase = m.axis(axis).rotor_steps() + dir;
      m.set_coils(axis, kSequence[((phase % 8) + 8) % 8], t += 1000);
    }
  }
};

machine::Profile flat_profile() {
  machine::Profile p;
  for (auto& a : p.axes) {
    a.steps_per_rev = 1000;
    a.lead_mm = 10;  // 100 steps/mm
    a.travel_mm = 100;
    a.home_backoff_steps = 50;
    a.backlash_mm = 0;
  }
  p.pen.contact_z_mm = 10;
  p.z_compensation = {};
  p.page_offset_x_mm = 6;
  p.page_offset_y_mm = 5;
  return p;
}

TEST(Mechanism, SwitchesSitTheBackOffBeforeZero) {
  vm::Mechanism m(vm::mechanism_params(flat_profile(), {20, 30, 2}));
  EXPECT_NEAR(m.axis(0).params().switch_mm, -0.5, 1e-12);
  EXPECT_NEAR(m.axis(0).params().hard_max_mm, 103, 1e-12);
  EXPECT_FALSE(m.limit_closed(0));
}

TEST(Mechanism, DrawsInPaperCoordinatesOnlyWhilePenTouches) {
  vm::Mechanism m(vm::mechanism_params(flat_profile(), {20, 30, 9}));
  Driver d{m};
  d.move(0, 1);  // pen up: no ink
  EXPECT_TRUE(m.trace().strokes.empty());
  d.move(2, 1.2);  // z 9 -> 10.2: touches at 10
  EXPECT_TRUE(m.pen_touching());
  d.move(0, 2);
  d.move(1, 1);
  d.move(2, -1);  // lift
  ink::Ink ink = m.trace();
  ASSERT_EQ(ink.strokes.size(), 1u);
  EXPECT_NEAR(ink.strokes[0].front().x, 21 - 6, 1e-9);
  EXPECT_NEAR(ink.strokes[0].front().y, 30 - 5, 1e-9);
  EXPECT_NEAR(ink.strokes[0].back().x, 23 - 6, 1e-9);
  EXPECT_NEAR(ink.strokes[0].back().y, 31 - 5, 1e-9);
}

TEST(Mechanism, RecordsTheClosestPenUpTravelCameToThePaper) {
  vm::Mechanism m(vm::mechanism_params(flat_profile(), {20, 30, 9}));
  EXPECT_TRUE(std::isinf(m.stats().min_travel_clearance_mm));
  Driver d{m};
  d.move(2, 0.6);  // z 9.6: a Z move alone is not travel
  EXPECT_TRUE(std::isinf(m.stats().min_travel_clearance_mm));
  d.move(0, 1);
  EXPECT_NEAR(m.stats().min_travel_clearance_mm, 0.4, 1e-9);
  d.move(2, 0.8);  // touching: drawing is not travel
  d.move(1, 1);
  d.move(2, -1.2);  // z 9.2
  d.move(0, -1);
  EXPECT_NEAR(m.stats().min_travel_clearance_mm, 0.4, 1e-9) << "the closest, not the last";
}

TEST(Mechanism, FlexMakesThePaperFurtherAwayFarFromTheScrews) {
  machine::Profile p = flat_profile();
  p.z_compensation = {0, 0, 0.01, 40, 0.0, 60};  // 0.01 mm per mm beyond 40 mm in x
  vm::Mechanism m(vm::mechanism_params(p, {90, 30, 10.3}));
  EXPECT_NEAR(m.contact_z_here(), 10 + 0.5, 1e-9);
  EXPECT_FALSE(m.pen_touching());  // 10.3 would touch at the screws, not 50 mm beyond them
  Driver d{m};
  d.move(2, 0.25);
  EXPECT_TRUE(m.pen_touching());
  d.move(0, -60);  // toward the screws the paper comes closer: still touching, more pressure
  EXPECT_TRUE(m.pen_touching());
  EXPECT_NEAR(m.contact_z_here(), 10, 1e-9);
}

}  // namespace
