#include "merge/letter.h"

#include <gtest/gtest.h>

#include "ascii_engine.h"
#include "ink/ink_json.h"
#include "merge/merge.h"
#include "synth/font/font_engine.h"

namespace {

merge::Document envelope(const std::string& format, const std::string& address, uint64_t seed) {
  merge::Document d;
  d.title = "row 1: test";
  d.line = 2;
  d.format = format;
  d.text = address;
  d.engine = "font";
  d.options.seed = seed;
  return d;
}

bool inside(const ink::Box& b, const text::Zone& z) {
  return !b.empty && b.min_x >= z.x_mm - 1e-9 && b.max_x <= z.right_mm() + 1e-9 &&
         b.min_y >= z.y_mm - 1e-9 && b.max_y <= z.bottom_mm() + 1e-9;
}

const char* kAddress = "Ada Lovelace\n12 St James's Square\nLondon SW1Y 4JH";

TEST(Letter, TheSameDocumentWritesByteIdenticalInkAndAnotherSeedOtherInk) {
  auto engine = synth::font::make_font_engine();
  const merge::Document d = envelope("envelope-c6", kAddress, merge::letter_seed(9, 3));
  const std::string first = ink::to_json(merge::write_letter(d, *engine).ink);
  auto fresh = synth::font::make_font_engine();  // a new engine: nothing carried over
  EXPECT_EQ(ink::to_json(merge::write_letter(d, *fresh).ink), first);
  // Through JSON and back, as a queue's worker gets it.
  const merge::Document queued =
      merge::document_from_json(nlohmann::json::parse(to_json(d).dump()));
  EXPECT_EQ(ink::to_json(merge::write_letter(queued, *fresh).ink), first);
  const merge::Document other = envelope("envelope-c6", kAddress, merge::letter_seed(9, 4));
  EXPECT_NE(ink::to_json(merge::write_letter(other, *engine).ink), first);
}

TEST(Letter, EachEnvelopePutsTheAddressAndReturnAddressInsideTheirZones) {
  auto engine = synth::font::make_font_engine();
  for (const char* name : {"envelope-dl", "envelope-c5", "envelope-c6", "envelope-us10"}) {
    SCOPED_TRACE(name);
    merge::Document d = envelope(name, kAddress, 7);
    const merge::Letter alone = merge::write_letter(d, *engine);
    const ink::Box b = ink::bounds(alone.ink);
    EXPECT_TRUE(inside(b, alone.format.text))
        << b.min_x << " " << b.max_x << " " << b.min_y << " " << b.max_y << " in "
        << alone.format.text.x_mm << " " << alone.format.text.right_mm() << " "
        << alone.format.text.y_mm << " " << alone.format.text.bottom_mm();
    d.return_address = "C. Babbage\n1 Dorset Street\nLondon";
    const merge::Letter both = merge::write_letter(d, *engine);
    ink::Ink back;
    back.strokes.assign(both.ink.strokes.begin() + alone.ink.strokes.size(),
                        both.ink.strokes.end());
    const ink::Box rb = ink::bounds(back);
    EXPECT_TRUE(inside(rb, both.format.return_address))
        << rb.min_x << " " << rb.max_x << " " << rb.min_y << " " << rb.max_y;
    // On a bed that takes it, every point lies within the bed.
    const text::BedPlacement p = text::fit_on_bed(both.format, 250, 300);
    const ink::Box on_bed = ink::bounds(text::onto_bed(both.ink, both.format, p));
    EXPECT_GE(on_bed.min_x, 0);
    EXPECT_LE(on_bed.max_x, 250);
    EXPECT_LE(on_bed.max_y, 300);
  }
}

TEST(Letter, AnAddressTooLongForItsZoneIsRefused) {
  merge_test::AsciiEngine engine;
  const merge::Document d = envelope("envelope-dl", "1\n2\n3\n4\n5\n6\n7\n8\n9", 1);
  try {
    merge::write_letter(d, engine);
    FAIL() << "nine lines were written in a DL address block";
  } catch (const merge::FitError& e) {
    EXPECT_NE(std::string(e.what()).find("the address needs 9 lines"), std::string::npos)
        << e.what();
  }
}

TEST(Letter, WritingAMergeIsAllOrNothing) {
  merge_test::AsciiEngine engine;
  std::vector<merge::Document> docs = {envelope("envelope-c6", "Ada\nLondon", 1),
                                       envelope("envelope-c6", "1\n2\n3\n4\n5\n6\n7\n8\n9", 2),
                                       envelope("envelope-c6", "Alan\nWilmslow", 3)};
  docs[1].title = "row 2: 1";
  docs[1].line = 3;
  EXPECT_EQ(merge::write_letters({docs[0], docs[2]}, engine, 154, 215).size(), 2u);
  try {
    merge::write_letters(docs, engine, 154, 215);
    FAIL() << "a merge with a letter that does not fit was written";
  } catch (const merge::MergeError& e) {
    ASSERT_EQ(e.total, 1u);
    EXPECT_EQ(e.problems[0].rfind("row 2: 1 (line 3): the address needs", 0), 0u) << e.problems[0];
  }
  // A format the bed cannot take is one problem for the merge, not one per letter.
  for (merge::Document& d : docs) d.format = "envelope-dl";
  docs.erase(docs.begin() + 1);
  try {
    merge::write_letters(docs, engine, 154, 215);
    FAIL() << "DL envelopes were placed on a 154 x 215 mm bed";
  } catch (const merge::MergeError& e) {
    ASSERT_EQ(e.total, 1u);
    EXPECT_NE(e.problems[0].find("does not fit the machine's bed"), std::string::npos);
  }
}

TEST(Letter, ACardsMessageFillsItsWritingArea) {
  merge_test::AsciiEngine engine;
  merge::Document d =
      envelope("card-a6", "Dear Ada,\n\nthank you for the engine notes.\n\nCharles", 1);
  const merge::Letter card = merge::write_letter(d, engine);
  EXPECT_TRUE(inside(ink::bounds(card.ink), card.format.text));
  d.return_address = "C. Babbage";
  EXPECT_THROW(merge::write_letter(d, engine), merge::FitError);
}

}  // namespace
