// Planning: text -> pages of ink -> jobs, as `penscript write` and the server did it by hand.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "journal/journal.h"
#include "machine/job_time.h"
#include "machine/shaping.h"
#include "machine/transform.h"
#include "pipeline/document.h"
#include "pipeline/page_job.h"
#include "pipeline/pages.h"
#include "pipeline/resume_jobs.h"
#include "pipeline/run.h"
#include "text/tests/fake_engine.h"

namespace {

// 30 short lines: more than one A5 page holds at the default pitch (8 mm).
std::string two_pages_of_text() {
  std::string text;
  for (int i = 0; i < 30; ++i) text += "line " + std::to_string(i) + " of the letter\n";
  return text;
}

TEST(Plan, TwoPagesOfTextAreTwoJobsWithTheMachineTimeOfTheStepsByHand) {
  const machine::Profile profile = machine::default_profile();
  text_test::FakeEngine engine;
  synth::Options so;
  const pipeline::PageOptions po;
  const pipeline::TextPages text =
      pipeline::write_text_pages(two_pages_of_text(), engine, so, po, profile);
  ASSERT_EQ(text.pages.size(), 2u);
  EXPECT_EQ(text.lines, 30u);
  EXPECT_EQ(text.page_lines[0] + text.page_lines[1], 30u);
  const std::vector<pipeline::PageJob> jobs = pipeline::plan_jobs(text.pages, profile);
  ASSERT_EQ(jobs.size(), 2u);

  // The same steps as the commands took them one by one before there was a pipeline.
  text::LayoutOptions lo;
  const text::Layout layout = text::lay_out(two_pages_of_text(), engine, so, lo);
  ASSERT_EQ(layout.pages.size(), 2u);
  const machine::Transform transform(profile);
  for (size_t i = 0; i < 2; ++i) {
    const ink::Ink shaped =
        machine::shape_page(layout.pages[i].ink, machine::shape_options(profile),
                            text::line_pitch_mm(lo.page, so.x_height_mm));
    const machine::Job job = transform.build_job(shaped);
    EXPECT_EQ(jobs[i].page, i);
    EXPECT_EQ(jobs[i].journal_page, i);
    EXPECT_EQ(jobs[i].job.moves.size(), job.moves.size());
    EXPECT_GT(jobs[i].estimate_s, 0);
    EXPECT_DOUBLE_EQ(jobs[i].estimate_s, machine::job_time_s(job, profile));
  }
}

TEST(Plan, WithoutShapingThePagesAreAsLaidOut) {
  const machine::Profile profile = machine::default_profile();
  text_test::FakeEngine engine;
  pipeline::PageOptions po;
  po.shaping = false;
  const pipeline::TextPages text =
      pipeline::write_text_pages("Hi there", engine, synth::Options{}, po, profile);
  const text::Layout layout = text::lay_out("Hi there", engine, synth::Options{}, {});
  ASSERT_EQ(text.pages.size(), 1u);
  EXPECT_EQ(ink::point_count(text.pages[0]), ink::point_count(layout.pages[0].ink));
}

TEST(Plan, AnUnknownPageOrAlignmentIsRefused) {
  const machine::Profile profile = machine::default_profile();
  pipeline::PageOptions po;
  po.page = "B7";
  EXPECT_THROW(pipeline::page_format(po, profile), std::invalid_argument);
  po.page = "A5";
  po.align = "justified";
  EXPECT_THROW(pipeline::page_format(po, profile), std::invalid_argument);
}

TEST(Plan, APageOutsideTheTravelNamesItsPageAndPlansNothing) {
  const machine::Profile profile = machine::default_profile();
  ink::Ink inside, outside;
  inside.strokes.push_back({{10, 10, 0}, {20, 20, 0}});
  outside.strokes.push_back({{10, 10, 0}, {10 + 10 * profile.axes[0].travel_mm, 20, 0}});
  try {
    pipeline::plan_jobs({inside, outside}, profile);
    FAIL() << "a page outside the travel was planned";
  } catch (const pipeline::PageBoundsError& e) {
    EXPECT_EQ(e.page, 1u);
  }
}

TEST(Plan, TheJournalSourceKeepsThePagesThatResumeReadsBack) {
  const machine::Profile profile = machine::default_profile();
  ink::Ink a, b;
  a.strokes.push_back({{10, 10, 0}, {20, 20, 0}});
  b.strokes.push_back({{30, 30, 0}, {40, 20, 0}});
  std::vector<pipeline::PageJob> jobs = pipeline::plan_jobs({a, b}, profile);
  jobs.erase(jobs.begin());  // only the document's second page, as `write --only-page 2`
  pipeline::Document doc;
  doc.text = "two\fpages";
  doc.engine = "font";
  text::PageSize size{"A4", 210, 297};
  journal::Journal jn(":memory:");
  const std::string source = pipeline::journal_source("penscript write", doc, size, jobs, 2);
  const nlohmann::json parsed = nlohmann::json::parse(source);
  EXPECT_EQ(parsed["text"], doc.text);
  EXPECT_EQ(parsed["pages"], nlohmann::json::array({2}));
  const int64_t id = pipeline::begin_journal(jn, source, profile, jobs);
  EXPECT_EQ(jobs[0].journal_page, 0u);
  jn.set_state(id, journal::kStopped, "stopped by the user");

  const journal::JobEntry entry = pipeline::job_to_resume(jn, "last", profile);
  EXPECT_EQ(entry.id, id);
  const pipeline::ResumedPages r = pipeline::resume_pages(jn, entry);
  ASSERT_EQ(r.pages.size(), 1u);
  EXPECT_EQ(r.pages[0].page, 1u);  // the document's second page
  EXPECT_EQ(r.pages[0].journal_page, 0u);
  EXPECT_EQ(r.pages[0].job.moves.size(), jobs[0].job.moves.size());
  EXPECT_EQ(r.of_pages, 2u);
  EXPECT_DOUBLE_EQ(r.width_mm, 210);
  EXPECT_DOUBLE_EQ(r.height_mm, 297);
  EXPECT_THROW(pipeline::job_to_resume(jn, "x1", profile), std::invalid_argument);
  EXPECT_THROW(pipeline::job_to_resume(jn, "99", profile), std::runtime_error);
}

}  // namespace
