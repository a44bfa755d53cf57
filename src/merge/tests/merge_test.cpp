#include "merge/merge.h"

#include <gtest/gtest.h>

#include <set>

#include "ascii_engine.h"

namespace {

const char* kGuests =
    "name,street,extra,city\n"
    "Ada Lovelace,12 St James's Square,,London\n"
    "Alan Turing,\"Hollymeade, Adlington Road\",,Wilmslow\n"
    "Grace Hopper,1 Navy Yard,Building 2,Arlington\n";

const char* kAddress = "{{name}}\n{{street}}\n{{extra?}}\n{{city}}";

merge::MergeOptions envelope_dl() {
  merge::MergeOptions o;
  o.format = "envelope-dl";
  o.engine = "ascii";
  o.options.seed = 42;
  return o;
}

merge::MergeError error_of(const std::string& csv, const std::string& body,
                           const merge::MergeOptions& options = envelope_dl(),
                           const std::string* return_address = nullptr) {
  merge_test::AsciiEngine engine;
  const merge::Template back = merge::parse_template(return_address ? *return_address : "");
  try {
    merge::make_documents(merge::parse_csv(csv), merge::parse_template(body),
                          return_address ? &back : nullptr, options, engine);
  } catch (const merge::MergeError& e) {
    return e;
  }
  ADD_FAILURE() << "the merge was accepted";
  return merge::MergeError({}, 0);
}

TEST(Merge, OneDocumentPerRowWithItsTitleLineFormatAndOptions) {
  merge_test::AsciiEngine engine;
  const merge::Template back = merge::parse_template("C. Babbage\n1 Dorset Street");
  const std::vector<merge::Document> docs = merge::make_documents(
      merge::parse_csv(kGuests), merge::parse_template(kAddress), &back, envelope_dl(), engine);
  ASSERT_EQ(docs.size(), 3u);
  EXPECT_EQ(docs[0].text, "Ada Lovelace\n12 St James's Square\nLondon");
  EXPECT_EQ(docs[1].text, "Alan Turing\nHollymeade, Adlington Road\nWilmslow");
  EXPECT_EQ(docs[2].text, "Grace Hopper\n1 Navy Yard\nBuilding 2\nArlington");
  EXPECT_EQ(docs[1].title, "row 2: Alan Turing");
  EXPECT_EQ(docs[1].row, 2u);
  EXPECT_EQ(docs[1].line, 3u);
  EXPECT_EQ(docs[1].format, "envelope-dl");
  EXPECT_EQ(docs[1].engine, "ascii");
  EXPECT_EQ(docs[1].return_address, "C. Babbage\n1 Dorset Street");
}

TEST(Merge, EachLetterHasItsOwnSeedFromTheBaseSeedAndItsRow) {
  merge_test::AsciiEngine engine;
  const merge::CsvTable data = merge::parse_csv(kGuests);
  const merge::Template body = merge::parse_template(kAddress);
  const auto docs = merge::make_documents(data, body, nullptr, envelope_dl(), engine);
  std::set<uint64_t> seeds;
  for (const merge::Document& d : docs) {
    seeds.insert(d.options.seed);
    EXPECT_EQ(d.options.seed, merge::letter_seed(42, d.row));
    EXPECT_LT(d.options.seed, uint64_t{1} << 53);
  }
  EXPECT_EQ(seeds.size(), docs.size());
  // The same merge again: the same seeds; another base seed: others.
  EXPECT_EQ(merge::make_documents(data, body, nullptr, envelope_dl(), engine)[2].options.seed,
            docs[2].options.seed);
  merge::MergeOptions other = envelope_dl();
  other.options.seed = 43;
  EXPECT_NE(merge::make_documents(data, body, nullptr, other, engine)[2].options.seed,
            docs[2].options.seed);
  // The documented formula (docs/merge.md), pinned: a queue may rely on it.
  EXPECT_EQ(merge::letter_seed(0, 0), 0u);
  EXPECT_EQ(merge::letter_seed(1, 1), merge::letter_seed(1 + 0x9E3779B97F4A7C15ull, 0));
  EXPECT_EQ(merge::letter_seed(0, 1), 0xE220A8397B1DCDAFull >> 11);  // SplitMix64's first output
}

TEST(Merge, AFieldNamingNoColumnIsReportedOnceWithItsPlaceInTheTemplate) {
  const merge::MergeError e = error_of(kGuests, "{{name}}\n{{town}}, {{town}}");
  ASSERT_EQ(e.total, 1u);
  EXPECT_EQ(e.problems[0].rfind("the template: line 2, column 1: {{town}} names no column", 0), 0u)
      << e.problems[0];
  EXPECT_NE(e.problems[0].find("name, street, extra, city"), std::string::npos);
}

TEST(Merge, EmptyRequiredFieldsAndUnwritableCharactersNameTheLineAndColumn) {
  const std::string csv =
      "name,city\n"
      "Ada,London\n"
      ",Paris\n"
      "Jos\xC3\xA9,\"Z\xC3\xBCrich\"\n";
  const merge::MergeError e = error_of(csv, "{{name}}\n{{city}}");
  ASSERT_EQ(e.total, 3u);
  EXPECT_EQ(e.problems[0].rfind("line 3, column 'name': empty", 0), 0u) << e.problems[0];
  EXPECT_EQ(e.problems[1].rfind("line 4, column 'name': the 'ascii' engine cannot write", 0), 0u)
      << e.problems[1];
  EXPECT_EQ(e.problems[2].rfind("line 4, column 'city'", 0), 0u) << e.problems[2];
  EXPECT_NE(std::string(e.what()).find("3 problems in the merge; nothing was made"),
            std::string::npos);
}

TEST(Merge, TheTemplatesOwnTextIsCheckedOnceNotPerRow) {
  const merge::MergeError e = error_of(kGuests, "Ch\xC3\xA8re {{name}}");
  ASSERT_EQ(e.total, 1u);
  EXPECT_EQ(e.problems[0].rfind("the template: line 1: the 'ascii' engine cannot write", 0), 0u);
}

TEST(Merge, EveryProblemIsCountedButOnlyTheFirstFewListed) {
  std::string csv = "name\n";
  for (int i = 0; i < 30; ++i) csv += "\"\"\n";
  merge::MergeOptions o = envelope_dl();
  o.max_problems = 5;
  const merge::MergeError e = error_of(csv, "{{name}}", o);
  EXPECT_EQ(e.total, 30u);
  EXPECT_EQ(e.problems.size(), 5u);
  EXPECT_EQ(e.problems[4].rfind("line 6, column 'name'", 0), 0u) << e.problems[4];
}

TEST(Merge, OptionalFieldsMayBeEmptyButALetterWithNothingToWriteIsRefused) {
  EXPECT_EQ(error_of("a\nx\n\"\"\n", "{{a?}}").problems.at(0).rfind("line 3: the letter has no", 0),
            0u);
}

TEST(Merge, AReturnAddressOnACardAndDataWithoutRowsAreRefused) {
  merge::MergeOptions card = envelope_dl();
  card.format = "card-a6";
  const std::string back = "C. Babbage";
  EXPECT_NE(error_of(kGuests, "{{name}}", card, &back).problems.at(0).find("goes on an envelope"),
            std::string::npos);
  EXPECT_NE(error_of("name\n", "{{name}}").problems.at(0).find("no rows"), std::string::npos);
}

}  // namespace
