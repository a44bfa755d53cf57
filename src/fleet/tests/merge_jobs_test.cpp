// fleet::merge_jobs(): a merge's texts into one job per letter, each with its letter's seed and
// its document as penscript merge --json writes it, or a merge::MergeError naming every problem
// (a bad row, unreadable CSV, a broken template, a format the bed cannot take) and no jobs.
#include "fleet/merge_jobs.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "machine/profile.h"
#include "synth/engine.h"

namespace {

using ::testing::HasSubstr;

struct MergeJobs : ::testing::Test {
  fleet::MergeTexts texts(const std::string& csv) {
    fleet::MergeTexts t;
    t.template_text = "Dear {{first}},\nthank you.\n";
    t.csv_text = csv;
    t.csv_name = "guests.csv";
    return t;
  }
  merge::MergeOptions options(const std::string& format = "card-a6") {
    merge::MergeOptions o;
    o.format = format;
    o.options.seed = 7;
    return o;
  }
  // The problems of a refused merge, or a failure when it was not refused.
  std::vector<std::string> refused(const fleet::MergeTexts& t, const merge::MergeOptions& o) {
    try {
      fleet::merge_jobs(t, o, *engine, profile);
    } catch (const merge::MergeError& e) {
      return e.problems;
    }
    ADD_FAILURE() << "the merge was not refused";
    return {};
  }
  std::unique_ptr<synth::Engine> engine = synth::make_engine("font");
  machine::Profile profile = machine::default_profile();
};

TEST_F(MergeJobs, OneJobPerRowWithTheLettersSeedAndDocument) {
  const std::vector<fleet::NewJob> jobs =
      fleet::merge_jobs(texts("first\nAda\nAlan\n"), options(), *engine, profile);
  ASSERT_EQ(jobs.size(), 2u);
  for (size_t i = 0; i < jobs.size(); ++i) {
    EXPECT_EQ(static_cast<uint64_t>(jobs[i].seed), merge::letter_seed(7, i + 1));
    const merge::Document d = merge::document_from_json(nlohmann::json::parse(jobs[i].document));
    EXPECT_EQ(d.options.seed, merge::letter_seed(7, i + 1));
    EXPECT_EQ(d.format, "card-a6");
    EXPECT_EQ(d.engine, "font");
    EXPECT_EQ(d.row, i + 1);
    EXPECT_EQ(jobs[i].title, d.title);
  }
  EXPECT_THAT(jobs[1].title, HasSubstr("Dear Alan"));
}

TEST_F(MergeJobs, ABadRowIsNamedByLineAndColumn) {
  const std::vector<std::string> p = refused(texts("first\nAda\n\"\"\n"), options());
  ASSERT_EQ(p.size(), 1u);
  EXPECT_THAT(p[0], HasSubstr("line 3, column 'first'"));
}

TEST_F(MergeJobs, UnreadableCsvAndBrokenTemplateAreMergeErrorsToo) {
  EXPECT_THAT(refused(texts("first\n\"Ada\n"), options()).at(0), HasSubstr("guests.csv"));
  fleet::MergeTexts t = texts("first\nAda\n");
  t.template_text = "Dear {{first";
  EXPECT_FALSE(refused(t, options()).empty());
}

TEST_F(MergeJobs, AFormatTheBedCannotTakeIsRefused) {
  // The shipped machine's bed is 154 x 215 mm: a DL envelope (220 x 110) fits neither way.
  EXPECT_FALSE(refused(texts("first\nAda\n"), options("envelope-dl")).empty());
}

}  // namespace
