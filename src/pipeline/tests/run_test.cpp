// Running: jobs -> the in-process virtual machine, journaled, stopped by the flag, resumed.
#include "pipeline/run.h"

#include <gtest/gtest.h>

#include <atomic>

#include "journal/journal.h"
#include "pipeline/page_job.h"
#include "pipeline/resume_jobs.h"
#include "vm/in_process_transport.h"

namespace {

namespace link = penscript::link;

// A few strokes across the page: tens of moves, seconds of machine time.
std::vector<pipeline::PageJob> small_jobs(const machine::Profile& profile, size_t pages = 1) {
  std::vector<ink::Ink> inks;
  for (size_t p = 0; p < pages; ++p) {
    ink::Ink page;
    for (int s = 0; s < 6; ++s) {
      const double y = 20 + 8 * s;
      page.strokes.push_back({{15, y, 0}, {35, y + 3, 0}, {55, y, 0}, {70, y + 4, 0}});
    }
    inks.push_back(page);
  }
  return pipeline::plan_jobs(inks, profile);
}

vm::VmOptions vm_options(const machine::Profile& profile) {
  vm::VmOptions o;
  o.profile = profile;
  return o;
}

// Records what a run reports, and stops it when told.
class Recorder : public pipeline::RunObserver {
 public:
  std::atomic<bool> stop{false};
  size_t stop_after = 0;  // moves of the page complete; 0: never stop
  std::vector<size_t> done, link_done, page;
  size_t pages_started = 0, pages_finished = 0;
  std::string refuse_next_page;
  std::string before_page(const pipeline::PageJob&) override { return refuse_next_page; }
  void page_started(size_t, const pipeline::PageJob&, const machine::ResumePlan&) override {
    ++pages_started;
  }
  void progress(const pipeline::PageProgress& p) override {
    done.push_back(p.done);
    page.push_back(p.index);
    link_done.push_back(p.link.done);
    EXPECT_LE(p.link.done, p.link.total);
    if (stop_after && p.done >= stop_after) stop = true;
  }
  void page_finished(const pipeline::PageEnd&) override { ++pages_finished; }
};

bool monotonic(const std::vector<size_t>& v) {
  for (size_t i = 1; i < v.size(); ++i) {
    if (v[i] < v[i - 1]) return false;
  }
  return true;
}

TEST(Run, AJobRunsToTheEndJournaledWithMonotonicProgress) {
  const machine::Profile profile = machine::default_profile();
  std::vector<pipeline::PageJob> jobs = small_jobs(profile, 2);
  journal::Journal jn(":memory:");
  const int64_t id = pipeline::begin_journal(jn, "{}", profile, jobs);
  vm::InProcessTransport transport(vm_options(profile));
  link::Streamer streamer(transport, pipeline::stream_options(profile));
  pipeline::connect_machine(streamer, profile);
  pipeline::RunOptions ro;
  ro.home_check = true;
  ro.journal = &jn;
  ro.journal_id = id;
  Recorder rec;
  const pipeline::RunResult r = pipeline::run_jobs(streamer, profile, jobs, ro, rec);
  EXPECT_EQ(r.outcome, link::StreamResult::Outcome::kDone);
  EXPECT_EQ(r.state, journal::kDone);
  EXPECT_EQ(r.pages_run, 2u);
  EXPECT_EQ(r.moves_done, jobs[0].job.moves.size() + jobs[1].job.moves.size());
  EXPECT_FALSE(r.lost_steps);
  EXPECT_EQ(rec.pages_started, 2u);
  EXPECT_EQ(rec.pages_finished, 2u);
  ASSERT_FALSE(rec.done.empty());
  // Pages in order, and within each page the counts only grow; the last report of a page is all
  // of it.
  EXPECT_TRUE(monotonic(rec.page));
  EXPECT_EQ(rec.page.back(), 1u);
  for (size_t k = 0; k < 2; ++k) {
    std::vector<size_t> of_page;
    for (size_t i = 0; i < rec.done.size(); ++i) {
      if (rec.page[i] == k) of_page.push_back(rec.done[i]);
    }
    ASSERT_FALSE(of_page.empty());
    EXPECT_TRUE(monotonic(of_page));
    EXPECT_EQ(of_page.back(), jobs[k].job.moves.size());
  }
  const auto e = jn.job(id);
  ASSERT_TRUE(e);
  EXPECT_EQ(e->state, journal::kDone);
  EXPECT_EQ(e->moves_done(), e->moves_total());
}

TEST(Run, TheStopFlagStopsBetweenMovesWithThePenLiftedAndResumeFinishesTheJob) {
  const machine::Profile profile = machine::default_profile();
  std::vector<pipeline::PageJob> jobs = small_jobs(profile);
  const size_t total = jobs[0].job.moves.size();
  ASSERT_GT(total, 20u);
  journal::Journal jn(":memory:");
  const int64_t id = pipeline::begin_journal(jn, "{}", profile, jobs);
  size_t stopped_at = 0;
  {
    vm::InProcessTransport transport(vm_options(profile));
    link::Streamer streamer(transport, pipeline::stream_options(profile));
    pipeline::connect_machine(streamer, profile);
    Recorder rec;
    rec.stop_after = 10;
    pipeline::RunOptions ro;
    ro.journal = &jn;
    ro.journal_id = id;
    ro.stop = &rec.stop;
    const pipeline::RunResult r = pipeline::run_jobs(streamer, profile, jobs, ro, rec);
    EXPECT_EQ(r.outcome, link::StreamResult::Outcome::kCancelled);
    EXPECT_TRUE(r.pen_lifted);
    EXPECT_EQ(r.state, journal::kStopped);
    EXPECT_GE(r.moves_done, 10u);
    EXPECT_LT(r.moves_done, total);
    // The pen is up where it stopped: the firmware's Z is the profile's pen-up height.
    bool pen_up = false;
    for (const link::Message& m : streamer.command("STATUS\n")) {
      if (m.kind == link::Message::Kind::kStatus) {
        pen_up = m.z == pipeline::stream_options(profile).pen_up_z;
      }
    }
    EXPECT_TRUE(pen_up);
    stopped_at = r.moves_done;
  }
  const journal::JobEntry entry = pipeline::job_to_resume(jn, "", profile);  // it accepts it
  EXPECT_EQ(entry.id, id);
  EXPECT_EQ(entry.state, journal::kStopped);
  const pipeline::ResumedPages resumed = pipeline::resume_pages(jn, entry);
  ASSERT_EQ(resumed.pages.size(), 1u);
  EXPECT_GT(resumed.pages[0].first, 0u);
  EXPECT_LE(resumed.pages[0].first, stopped_at);
  EXPECT_EQ(resumed.done_already, resumed.pages[0].first);

  jn.set_state(id, journal::kRunning);
  vm::InProcessTransport transport(vm_options(profile));  // a machine that lost its place
  link::Streamer streamer(transport, pipeline::stream_options(profile));
  pipeline::connect_machine(streamer, profile);
  Recorder rec;
  pipeline::RunOptions ro;
  ro.journal = &jn;
  ro.journal_id = id;
  const pipeline::RunResult r = pipeline::run_jobs(streamer, profile, resumed.pages, ro, rec);
  EXPECT_EQ(r.outcome, link::StreamResult::Outcome::kDone);
  EXPECT_EQ(r.moves_done, total - resumed.pages[0].first);
  EXPECT_TRUE(monotonic(rec.done));
  EXPECT_GE(rec.done.front(), resumed.pages[0].first);  // counted in the page's own moves
  const auto e = jn.job(id);
  ASSERT_TRUE(e);
  EXPECT_EQ(e->state, journal::kDone);
  EXPECT_EQ(e->moves_done(), total);
}

TEST(Run, NoFreshSheetEndsTheRunStoppedBeforeTheNextPage) {
  const machine::Profile profile = machine::default_profile();
  const std::vector<pipeline::PageJob> jobs = small_jobs(profile, 2);
  vm::InProcessTransport transport(vm_options(profile));
  link::Streamer streamer(transport, pipeline::stream_options(profile));
  pipeline::connect_machine(streamer, profile);
  Recorder rec;
  rec.refuse_next_page = "no fresh sheet for page 2";
  const pipeline::RunResult r = pipeline::run_jobs(streamer, profile, jobs, {}, rec);
  EXPECT_TRUE(r.no_next_page);
  EXPECT_EQ(r.state, journal::kStopped);
  EXPECT_EQ(r.message, rec.refuse_next_page);
  EXPECT_EQ(r.pages_run, 1u);
  EXPECT_EQ(rec.pages_started, 1u);
}

TEST(Run, NoPagesIsAHoming) {
  const machine::Profile profile = machine::default_profile();
  vm::InProcessTransport transport(vm_options(profile));
  link::Streamer streamer(transport, pipeline::stream_options(profile));
  pipeline::connect_machine(streamer, profile);
  Recorder rec;
  const pipeline::RunResult r = pipeline::run_jobs(streamer, profile, {}, {}, rec);
  EXPECT_EQ(r.outcome, link::StreamResult::Outcome::kDone);
  EXPECT_EQ(r.pages_run, 1u);
  bool homed = false;
  for (const link::Message& m : streamer.command("STATUS\n")) {
    if (m.kind == link::Message::Kind::kStatus) homed = m.homed;
  }
  EXPECT_TRUE(homed);
}

}  // namespace
