#include "text/page_format.h"

#include <gtest/gtest.h>

#include "fake_engine.h"
#include "text/layout.h"

namespace {

bool overlaps(const text::Zone& a, const text::Zone& b) {
  return a.x_mm < b.right_mm() && b.x_mm < a.right_mm() && a.y_mm < b.bottom_mm() &&
         b.y_mm < a.bottom_mm();
}

bool inside(const ink::Box& b, const text::Zone& z) {
  return !b.empty && b.min_x >= z.x_mm - 1e-9 && b.max_x <= z.right_mm() + 1e-9 &&
         b.min_y >= z.y_mm - 1e-9 && b.max_y <= z.bottom_mm() + 1e-9;
}

const char* kEnvelopes[] = {"envelope-dl", "envelope-c5", "envelope-c6", "envelope-us10"};

TEST(PageFormat, NamesResolveInAnyCaseAndUnknownNamesListTheKnownOnes) {
  EXPECT_EQ(text::page_format("Card-A6").name, "card-a6");
  EXPECT_DOUBLE_EQ(text::page_format("envelope-dl").width_mm, 220);
  EXPECT_DOUBLE_EQ(text::page_format("card-5x7").height_mm, 7 * 25.4);
  try {
    text::page_format("envelope-b4");
    FAIL() << "an unknown format was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("envelope-c6"), std::string::npos) << e.what();
  }
}

TEST(PageFormat, EnvelopeAddressBlockIsRightOfCentreInTheLowerHalfClearOfStampAndBarcode) {
  for (const char* name : kEnvelopes) {
    SCOPED_TRACE(name);
    const text::PageFormat f = text::page_format(name);
    ASSERT_TRUE(f.envelope);
    EXPECT_GT(f.width_mm, f.height_mm) << "envelopes are landscape";
    const text::Zone& a = f.text;
    EXPECT_GT(a.x_mm + a.width_mm / 2, f.width_mm / 2);
    EXPECT_GE(a.y_mm, f.height_mm / 2);
    EXPECT_LE(a.right_mm(), f.width_mm);
    EXPECT_LE(a.bottom_mm(), f.height_mm);
    EXPECT_GE(a.width_mm, 70) << "room for a street name";
    EXPECT_GE(a.height_mm, 30) << "room for four lines";
    ASSERT_EQ(f.keep_clear.size(), 2u);
    for (const text::Zone& c : f.keep_clear) EXPECT_FALSE(overlaps(a, c));
    // The return address: top-left, clear of the address, the stamp and the barcode.
    const text::Zone& r = f.return_address;
    ASSERT_FALSE(r.empty());
    EXPECT_LT(r.right_mm(), f.width_mm / 2);
    EXPECT_LE(r.bottom_mm(), 40);
    EXPECT_FALSE(overlaps(r, a));
    for (const text::Zone& c : f.keep_clear) EXPECT_FALSE(overlaps(r, c));
  }
}

TEST(PageFormat, DinEnvelopesKeepDeutschePostsEdgesAndUs10ItsOcrReadArea) {
  for (const char* name : {"envelope-dl", "envelope-c5", "envelope-c6"}) {
    const text::PageFormat f = text::page_format(name);
    EXPECT_GE(f.text.x_mm, 15) << name;
    EXPECT_LE(f.text.right_mm(), f.width_mm - 15) << name;
    EXPECT_GE(f.text.y_mm, 40) << name;
    EXPECT_LE(f.text.bottom_mm(), f.height_mm - 15) << name;
  }
  const text::PageFormat us = text::page_format("envelope-us10");
  EXPECT_LE(us.text.right_mm(), us.width_mm - 12.7 + 1e-9);
  EXPECT_GE(us.text.y_mm, us.height_mm - 69.85 - 1e-9);
  EXPECT_LE(us.text.bottom_mm(), us.height_mm - 15.875 + 1e-9);
}

TEST(PageFormat, AnAddressLaidOutInTheZoneStaysInsideIt) {
  text_test::FakeEngine engine;
  synth::Options options;
  for (const char* name : kEnvelopes) {
    SCOPED_TRACE(name);
    const text::PageFormat f = text::page_format(name);
    text::LayoutOptions lo;
    lo.page = text::zone_page(f, f.text);
    const text::Layout layout =
        text::lay_out("Ada Lovelace\n12 St James's Square\nLondon SW1Y 4JH", engine, options, lo);
    ASSERT_EQ(layout.pages.size(), 1u);
    EXPECT_TRUE(inside(ink::bounds(layout.pages[0].ink), f.text));
    lo.page = text::zone_page(f, f.return_address);
    const text::Layout back = text::lay_out("C. Babbage\n1 Dorset St", engine, options, lo);
    ASSERT_EQ(back.pages.size(), 1u);
    EXPECT_TRUE(inside(ink::bounds(back.pages[0].ink), f.return_address));
  }
}

TEST(PageFormat, CardsAreWrittenInsideTheirMargins) {
  for (const char* name : {"card-a6", "card-a7", "card-5x7"}) {
    const text::PageFormat f = text::page_format(name);
    EXPECT_FALSE(f.envelope);
    EXPECT_LT(f.width_mm, f.height_mm) << name << " is portrait";
    EXPECT_GT(f.text.x_mm, 0);
    EXPECT_NEAR(f.text.right_mm(), f.width_mm - f.text.x_mm, 1e-9);
  }
}

TEST(PageFormat, TheBedTakesAFormatAsItIsTurnedOrRefusesItNamingBothSizes) {
  // The shipped machine: 154 x 215 mm past its page offset.
  EXPECT_EQ(text::fit_on_bed(text::page_format("card-a6"), 154, 215), text::BedPlacement::kAsIs);
  EXPECT_EQ(text::fit_on_bed(text::page_format("envelope-c6"), 154, 215),
            text::BedPlacement::kRotated);
  try {
    text::fit_on_bed(text::page_format("envelope-dl"), 154, 215);
    FAIL() << "a DL envelope was placed on a 154 x 215 mm bed";
  } catch (const std::invalid_argument& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("220 x 110"), std::string::npos) << m;
    EXPECT_NE(m.find("154 x 215"), std::string::npos) << m;
  }
  for (const char* name : kEnvelopes) {
    EXPECT_EQ(text::fit_on_bed(text::page_format(name), 250, 300), text::BedPlacement::kAsIs)
        << name;
  }
}

TEST(PageFormat, ARotatedEnvelopeLiesInsideTheBedWithItsTopLeftAtTheBedsTopRight) {
  const text::PageFormat f = text::page_format("envelope-c6");
  ink::Ink ink;
  ink.strokes = {{{0, 0, 0}, {f.width_mm, f.height_mm, 1}}};
  const ink::Ink on_bed = text::onto_bed(ink, f, text::BedPlacement::kRotated);
  EXPECT_DOUBLE_EQ(on_bed.strokes[0][0].x, f.height_mm);
  EXPECT_DOUBLE_EQ(on_bed.strokes[0][0].y, 0);
  EXPECT_DOUBLE_EQ(on_bed.strokes[0][1].x, 0);
  EXPECT_DOUBLE_EQ(on_bed.strokes[0][1].y, f.width_mm);
  EXPECT_DOUBLE_EQ(on_bed.strokes[0][1].t, 1);
  const ink::Box b = ink::bounds(on_bed);
  EXPECT_LE(b.max_x, 154);
  EXPECT_LE(b.max_y, 215);
}

}  // namespace
