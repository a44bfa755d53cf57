#include "journal/journal.h"

#include <gtest/gtest.h>
#include <sqlite3.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>

#include "journal/progress_writer.h"
#include "journal/resume_check.h"

namespace {

namespace fs = std::filesystem;

machine::Job small_job(int strokes) {
  machine::Job job;
  job.strokes = static_cast<size_t>(strokes);
  for (int s = 0; s < strokes; ++s) {
    job.moves.push_back({100 * s, 10, 80, machine::MoveKind::kTravel, s});
    job.moves.push_back({100 * s, 10, 110, machine::MoveKind::kLower, s});
    job.moves.push_back({100 * s + 50, 30, 111, machine::MoveKind::kDraw, s});
    job.moves.push_back({100 * s + 50, 30, 80, machine::MoveKind::kLift, s});
  }
  job.steps_per_mm[0] = 80;
  job.page_offset_mm[1] = 12.5;
  return job;
}

fs::path temp_db(const std::string& name) {
  const fs::path p = fs::temp_directory_path() /
                     ("penscript-journal-" + name + "-" + std::to_string(::getpid())) /
                     "journal.db";
  fs::remove_all(p.parent_path());
  return p;
}

TEST(Journal, RecordsAJobAndReadsItBackAfterReopening) {
  const fs::path path = temp_db("reopen");
  int64_t id = 0;
  {
    journal::Journal j(path.string());  // creates the folder
    id = j.begin(R"({"text":"hello"})", R"({"name":"p"})", {small_job(2), small_job(1)});
    j.save_progress(id, 0, {8, 6, 5, 3});
    j.save_progress(id, 0, {8, 4, 4, 2});  // late and smaller: ignored
  }
  journal::Journal j(path.string());
  const auto e = j.job(id);
  ASSERT_TRUE(e.has_value());
  EXPECT_EQ(e->state, journal::kRunning);
  EXPECT_EQ(e->source_json, R"({"text":"hello"})");
  EXPECT_EQ(e->profile_json, R"({"name":"p"})");
  EXPECT_EQ(e->pid, ::getpid());
  ASSERT_EQ(e->pages.size(), 2u);
  EXPECT_EQ(e->pages[0].total, 8u);
  EXPECT_EQ(e->pages[0].sent, 6u);
  EXPECT_EQ(e->pages[0].accepted, 5u);
  EXPECT_EQ(e->pages[0].done, 3u);
  EXPECT_EQ(e->pages[1].done, 0u);
  EXPECT_EQ(e->moves_total(), 12u);
  EXPECT_EQ(e->current_page(), 0u);
  const machine::Job back = j.page_job(id, 0);
  const machine::Job want = small_job(2);
  ASSERT_EQ(back.moves.size(), want.moves.size());
  EXPECT_EQ(back.moves[2].x, want.moves[2].x);
  EXPECT_EQ(back.moves[3].kind, machine::MoveKind::kLift);
  EXPECT_DOUBLE_EQ(back.steps_per_mm[0], 80);
  EXPECT_DOUBLE_EQ(back.page_offset_mm[1], 12.5);
  EXPECT_THROW(j.page_job(id, 2), journal::JournalError);
  fs::remove_all(path.parent_path());
}

TEST(Journal, StatesAndTheLastResumableJob) {
  journal::Journal j(":memory:");
  EXPECT_FALSE(j.last_resumable().has_value());
  const int64_t a = j.begin("{}", "{}", {small_job(1)});
  const int64_t b = j.begin("{}", "{}", {small_job(1)});
  j.set_state(b, journal::kDone);
  j.set_state(a, journal::kInterrupted, "the machine restarted");
  ASSERT_TRUE(j.last_resumable().has_value());
  EXPECT_EQ(j.last_resumable()->id, a);
  EXPECT_EQ(j.last_resumable()->message, "the machine restarted");
  j.set_state(a, journal::kRunning);
  EXPECT_EQ(j.job(a)->resumes, 1);
  j.set_state(a, journal::kDiscarded);
  EXPECT_FALSE(j.last_resumable().has_value());
  EXPECT_FALSE(journal::resumable(journal::kDone));
  EXPECT_TRUE(journal::resumable(journal::kStopped));
  EXPECT_THROW(j.set_state(999, journal::kDone), journal::JournalError);
  EXPECT_EQ(j.recent(10).size(), 2u);
}

TEST(Journal, RefusesAPlaceItCannotWrite) {
  EXPECT_THROW(journal::Journal("/proc/penscript-no/journal.db"), journal::JournalError);
}

TEST(Journal, DefaultPathFollowsXdgDataHome) {
  const char* old = std::getenv("XDG_DATA_HOME");
  const std::string saved = old ? old : "";
  ::setenv("XDG_DATA_HOME", "/tmp/xdg-here", 1);
  EXPECT_EQ(journal::Journal::default_path(), "/tmp/xdg-here/penscript/journal.db");
  ::unsetenv("XDG_DATA_HOME");
  EXPECT_NE(journal::Journal::default_path().find("/.local/share/penscript/journal.db"),
            std::string::npos);
  if (old) ::setenv("XDG_DATA_HOME", saved.c_str(), 1);
}

// A process that dies in the middle of a transaction, with the journal's log not checkpointed:
// the last committed progress is what the next process reads, the uncommitted write is gone, and
// the job, left running by a dead process, is settled as interrupted.
TEST(Journal, ACrashMidTransactionKeepsTheLastCommittedProgress) {
  const fs::path path = temp_db("crash");
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    journal::Journal* j = new journal::Journal(path.string());  // never closed: the process dies
    const int64_t id = j->begin("{}", "{}", {small_job(3)});
    j->save_progress(id, 0, {12, 9, 8, 7});
    sqlite3* raw = nullptr;
    sqlite3_open(path.c_str(), &raw);
    sqlite3_exec(raw, "BEGIN; UPDATE journal_pages SET done = 12, sent = 12;", nullptr, nullptr,
                 nullptr);
    ::_exit(0);  // mid-transaction: no COMMIT, no close, no checkpoint
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_TRUE(fs::exists(path.string() + "-wal")) << "the crash should leave the log behind";

  journal::Journal j(path.string());
  const std::vector<journal::JobEntry> jobs = j.recent(5);
  ASSERT_EQ(jobs.size(), 1u);
  const journal::JobEntry& e = jobs[0];
  EXPECT_EQ(e.state, journal::kRunning);
  EXPECT_EQ(e.pid, child);
  EXPECT_EQ(e.pages[0].done, 7u);
  EXPECT_EQ(e.pages[0].sent, 9u);
  // This process's own running job is not an orphan; the dead child's is.
  const int64_t mine = j.begin("{}", "{}", {small_job(1)});
  EXPECT_EQ(j.settle_orphans(), 1u);
  EXPECT_EQ(j.job(e.id)->state, journal::kInterrupted);
  EXPECT_NE(j.job(e.id)->message.find("ended in the middle of the job"), std::string::npos);
  EXPECT_EQ(j.job(mine)->state, journal::kRunning);
  EXPECT_EQ(j.settle_orphans(true), 1u);  // a server starting up: every running job
  EXPECT_EQ(j.job(mine)->state, journal::kInterrupted);
  fs::remove_all(path.parent_path());
}

// Progress is written when a stroke is finished (a lift done) and at the end, not per move; and
// what it writes never runs ahead of what the machine completed.
TEST(ProgressWriter, WritesAtStrokeEndsAndNeverAhead) {
  journal::Journal j(":memory:");
  const machine::Job job = small_job(3);  // lifts at moves 3, 7, 11
  const int64_t id = j.begin("{}", "{}", {job});
  {
    journal::ProgressWriter w(j, id, 0, job, {}, /*flush_every_s=*/1e9);
    w.sent(6);
    w.accepted(5);
    w.done(2);
    EXPECT_EQ(j.job(id)->pages[0].done, 0u) << "mid-stroke: held in memory";
    w.done(4);  // the lift of stroke 0
    EXPECT_EQ(j.job(id)->pages[0].done, 4u);
    EXPECT_EQ(j.job(id)->pages[0].sent, 6u);
    EXPECT_EQ(j.job(id)->pages[0].accepted, 5u);
    w.done(6);
    EXPECT_EQ(j.job(id)->pages[0].done, 4u);
    EXPECT_EQ(w.writes(), 1u);
  }  // the destructor flushes
  EXPECT_EQ(j.job(id)->pages[0].done, 6u);
  // Resuming from a known point: counts start there, and an always-due writer writes each change.
  journal::ProgressWriter w(j, id, 0, job, j.job(id)->pages[0], 0);
  w.done(12);
  EXPECT_EQ(j.job(id)->pages[0].done, 12u);
  EXPECT_EQ(j.job(id)->pages[0].sent, 12u);
  w.done(99);  // more than the page has: clamped
  EXPECT_EQ(j.job(id)->pages[0].done, 12u);
}

TEST(ResumeCheck, SaysWhyAJobCannotBeResumed) {
  journal::Journal j(":memory:");
  const std::string profile = R"({"name":"m","pen":{"up_z_mm":8,"down_z_mm":10.4}})";
  const int64_t id = j.begin(R"({"text":"Dear friend,\nthis letter"})", profile, {small_job(2)});
  j.save_progress(id, 0, {8, 4, 4, 3});
  auto e = j.job(id);
  EXPECT_NE(journal::resume_refusal(*e, profile).find("being written right now"),
            std::string::npos);
  j.set_state(id, journal::kInterrupted, "the machine restarted");
  e = j.job(id);
  EXPECT_EQ(journal::resume_refusal(*e, profile), "");
  const std::string moved = R"({"name":"m","pen":{"up_z_mm":7,"down_z_mm":10.4}})";
  EXPECT_EQ(journal::profile_differences(profile, moved), std::vector<std::string>{"/pen/up_z_mm"});
  const std::string why = journal::resume_refusal(*e, moved);
  EXPECT_NE(why.find("profile changed since job 1"), std::string::npos) << why;
  EXPECT_NE(why.find("/pen/up_z_mm"), std::string::npos) << why;
  const std::string line = journal::describe(*e);
  EXPECT_NE(line.find("job 1 (interrupted"), std::string::npos) << line;
  EXPECT_NE(line.find("\"Dear friend, this letter\""), std::string::npos) << line;
  EXPECT_NE(line.find("3 of 8 moves done: the machine restarted"), std::string::npos) << line;
  j.set_state(id, journal::kDone);
  EXPECT_NE(journal::resume_refusal(*j.job(id), profile).find("finished"), std::string::npos);
  EXPECT_THROW(journal::profile_differences("{", profile), journal::JournalError);
}

TEST(ResumeCheck, AKeyAddedSinceTheJobWasWrittenCountsAsItsDefault) {
  // A journal from before firmware.compensate_backlash existed: its default (off) is what that
  // version did, so the same machine resumes; turning it on is a change.
  const std::string old_profile = R"({"name":"m","pen":{"up_z_mm":8}})";
  const std::string now =
      R"({"name":"m","pen":{"up_z_mm":8},"firmware":{"compensate_backlash":false}})";
  EXPECT_TRUE(journal::profile_differences(old_profile, now).empty());
  const std::string on =
      R"({"name":"m","pen":{"up_z_mm":8},"firmware":{"compensate_backlash":true}})";
  EXPECT_EQ(journal::profile_differences(old_profile, on),
            std::vector<std::string>{"/firmware/compensate_backlash"});
}

}  // namespace
