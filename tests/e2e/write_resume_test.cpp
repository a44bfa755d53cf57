// End to end: a job on the virtual machine that stops in the middle (the host process killed, and
// with the VM's fault injection a firmware reset or a pulled cable), then `penscript write
// --resume`, and the drawing compared stroke by stroke with the intended ink: every stroke drawn
// once, in order, nothing lost and nothing doubled; the only overlap allowed is the move that was
// in progress, redone from its start.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "ink/deviation.h"
#include "ink/ink_json.h"
#include "journal/journal.h"

namespace {

namespace fs = std::filesystem;

struct CommandRun {
  int rc;
  std::string output;
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

const std::string kText = "Ink on paper, one stroke at a time.";

class WriteResume : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    dir_ =
        fs::temp_directory_path() / ("penscript-resume-" + name + "-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    journal_ = (dir_ / "journal.db").string();
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(dir_);
  }
  std::string common() const {
    return std::string(" --profile ") + PENSCRIPT_SOURCE_DIR + "/profiles/default.json --journal " +
           journal_ + " ";
  }
  CommandRun write(const std::string& args, const std::string& log_name) const {
    const fs::path log = dir_ / log_name;
    const std::string cmd = std::string(PENSCRIPT_BIN) + " write" + common() + args + " > " +
                            log.string() + " 2>&1 < /dev/null";
    return run(cmd, log);
  }
  static CommandRun run(const std::string& cmd, const fs::path& log) {
    const int rc = std::system(cmd.c_str());
    return {WIFEXITED(rc) ? WEXITSTATUS(rc) : -1, slurp(log)};
  }
  // The font engine's page: the fault times below were placed in its job's timeline.
  std::string page_args() const {
    return " --vm --engine font --margin 40 --ink " + (dir_ / "ink.json").string() + " '" + kText +
           "'";
  }
  fs::path dir_;
  std::string journal_;
};

// Tolerance: the default profile's backlash plus a step of rounding on X and Y, and the trace's
// point merging (as in write_vm_test.cpp).
double tolerance() {
  return std::hypot(0.12 + 0.01, 0.12 + 0.01) + 0.02;
}

// The largest distance from a point of `piece` to `stroke`: how far the piece strays from it.
double strays(const ink::Stroke& piece, const ink::Stroke& stroke) {
  double worst = 0;
  for (const ink::Point& p : piece)
    worst = std::max(worst, ink::point_to_polyline_mm(p.x, p.y, stroke));
  return worst;
}

struct Comparison {
  size_t lost = 0, doubled = 0, split = 0;
  std::string detail;
};

// Matches the drawn pieces, in order, to the intended strokes from `from_stroke` on: each
// intended stroke must be drawn by one piece, or by two when a job stopped inside it (the second
// piece starts where the move in progress started, retracing at most that move). A piece that
// strays from its stroke, an intended stroke with no piece and a piece left over are counted.
Comparison compare(const ink::Ink& intended, const std::vector<ink::Stroke>& pieces,
                   size_t from_stroke, bool first_may_be_partial) {
  Comparison c;
  const double tol = tolerance();
  size_t j = 0;
  for (size_t i = from_stroke; i < intended.strokes.size(); ++i) {
    const ink::Stroke& want = intended.strokes[i];
    if (j >= pieces.size() || strays(pieces[j], want) > tol) {
      ++c.lost;
      c.detail += "stroke " + std::to_string(i) + " not drawn where expected; ";
      continue;
    }
    ink::Stroke covered = pieces[j++];
    // A second piece on the same stroke: the stroke was interrupted and resumed.
    if (j < pieces.size() && strays(pieces[j], want) <= tol &&
        (i + 1 >= intended.strokes.size() || strays(pieces[j], intended.strokes[i + 1]) > tol) &&
        strays(want, covered) > tol) {
      covered.insert(covered.end(), pieces[j].begin(), pieces[j].end());
      ++j;
      ++c.split;
    }
    // Every point of the intended stroke drawn (the first stroke of a resume starts mid-way).
    const bool partial = first_may_be_partial && i == from_stroke;
    if (!partial && strays(want, covered) > tol) {
      ++c.lost;
      c.detail += "stroke " + std::to_string(i) + " only partly drawn; ";
    }
  }
  c.doubled = pieces.size() - j;
  if (c.doubled) c.detail += std::to_string(c.doubled) + " pieces left over; ";
  return c;
}

TEST_F(WriteResume, AFinishedJobIsJournaledAndCannotBeResumed) {
  const CommandRun run = write("--vm-speed 1000" + page_args(), "write.txt");
  ASSERT_EQ(run.rc, 0) << run.output;
  EXPECT_NE(run.output.find("journal: job 1 in " + journal_), std::string::npos) << run.output;
  journal::Journal j(journal_);
  const auto e = j.job(1);
  ASSERT_TRUE(e.has_value());
  EXPECT_EQ(e->state, journal::kDone);
  EXPECT_EQ(e->moves_done(), e->moves_total());
  EXPECT_NE(e->source_json.find(kText), std::string::npos);

  const CommandRun again = write("--resume 1 --vm", "resume.txt");
  EXPECT_NE(again.rc, 0);
  EXPECT_NE(again.output.find("job 1 finished"), std::string::npos) << again.output;
  const CommandRun last = write("--resume --vm", "resume-last.txt");
  EXPECT_NE(last.rc, 0);
  EXPECT_NE(last.output.find("nothing to resume"), std::string::npos) << last.output;
}

// The host process is killed mid-job (no chance to record anything more); the resume homes, goes
// back to the first move the journal did not record as completed, and draws the rest.
TEST_F(WriteResume, AfterTheHostIsKilledMidJobTheResumeDrawsTheRest) {
  const std::string cmd = std::string(PENSCRIPT_BIN) + " write" + common() + "--vm-speed 40" +
                          page_args() + " > " + (dir_ / "crash.txt").string() + " 2>&1";
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    ::setpgid(0, 0);
    ::execl("/bin/sh", "sh", "-c", ("exec " + cmd).c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  // Wait until a third of the moves are journaled as done, then kill it without warning.
  size_t done = 0, total = 0;
  for (int i = 0; i < 6000 && (total == 0 || done * 3 < total); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    if (!fs::exists(journal_)) continue;
    journal::Journal j(journal_);
    if (const auto e = j.job(1)) {
      done = e->moves_done();
      total = e->moves_total();
    }
  }
  ASSERT_GT(total, 0u) << slurp(dir_ / "crash.txt");
  ::kill(child, SIGKILL);
  int status = 0;
  ::waitpid(child, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status))
      << "the job ended before it was killed: " << slurp(dir_ / "crash.txt");

  size_t first = 0;
  int from_stroke = 0;
  {
    journal::Journal j(journal_);
    const auto e = j.job(1);
    ASSERT_TRUE(e.has_value());
    EXPECT_EQ(e->state, journal::kRunning) << "a killed process records nothing more";
    first = e->pages[0].done;
    ASSERT_LT(first, e->pages[0].total);
    from_stroke = j.page_job(1, 0).moves[first].stroke;
  }
  const CommandRun resumed = write(
      "--resume --vm --vm-speed 1000 --trace " + (dir_ / "trace2.json").string(), "resume.txt");
  ASSERT_EQ(resumed.rc, 0) << resumed.output;
  EXPECT_NE(resumed.output.find("resuming job 1 (interrupted"), std::string::npos)
      << resumed.output;
  EXPECT_NE(resumed.output.find("continuing at move " + std::to_string(first + 1)),
            std::string::npos)
      << resumed.output;
  journal::Journal j(journal_);
  EXPECT_EQ(j.job(1)->state, journal::kDone);
  EXPECT_EQ(j.job(1)->resumes, 1);

  const ink::Ink intended = ink::load_json((dir_ / "ink.json").string());
  const ink::Ink drawn = ink::load_json((dir_ / "trace2.json").string());
  const Comparison c =
      compare(intended, drawn.strokes, static_cast<size_t>(from_stroke), /*partial=*/true);
  EXPECT_EQ(c.lost, 0u) << c.detail;
  EXPECT_EQ(c.doubled, 0u) << c.detail;
  std::cout << "killed after " << first << " of " << total << " moves (stroke " << from_stroke
            << " of " << intended.strokes.size() << "); resumed: " << drawn.strokes.size()
            << " strokes drawn, lost " << c.lost << ", doubled " << c.doubled << "\n";
}

TEST_F(WriteResume, AProfileChangeSinceTheJobIsRefused) {
  {
    journal::Journal j(journal_);
    machine::Job job;
    job.moves.push_back({10, 10, 10, machine::MoveKind::kTravel, 0});
    job.moves.push_back({10, 10, 3000, machine::MoveKind::kLower, 0});
    job.strokes = 1;
    const int64_t id = j.begin(R"({"text":"x"})", R"({"name":"another machine"})", {job});
    j.set_state(id, journal::kInterrupted, "the machine restarted");
  }
  const CommandRun run = write("--resume --vm", "resume.txt");
  EXPECT_NE(run.rc, 0);
  EXPECT_NE(run.output.find("the machine profile changed since job 1"), std::string::npos)
      << run.output;
  const CommandRun discard = write("--discard 1", "discard.txt");
  EXPECT_EQ(discard.rc, 0) << discard.output;
  journal::Journal j(journal_);
  EXPECT_EQ(j.job(1)->state, journal::kDiscarded);
}

// A reset after the last move, while the closing home check runs (the font page's moves end at
// about 355 s of simulated time, its home check at about 430 s): the page is on paper, so the job
// is journaled done and there is nothing to resume, though the write still ends with the reset's
// exit code (the check was not made).
TEST_F(WriteResume, AResetDuringTheClosingHomeCheckLeavesTheJobDone) {
  const CommandRun run =
      write("--vm-speed 1000 --vm-faults reset-at=395" + page_args(), "write.txt");
  EXPECT_EQ(run.rc, 3) << run.output;
  EXPECT_NE(run.output.find("every move was done: the page is complete"), std::string::npos)
      << run.output;
  EXPECT_EQ(run.output.find("--resume"), std::string::npos) << run.output;
  {
    journal::Journal j(journal_);
    const auto e = j.job(1);
    ASSERT_TRUE(e.has_value());
    EXPECT_EQ(e->state, journal::kDone) << e->message;
    EXPECT_EQ(e->moves_done(), e->moves_total());
  }
  const CommandRun again = write("--resume --vm", "resume.txt");
  EXPECT_NE(again.rc, 0);
  EXPECT_NE(again.output.find("nothing to resume"), std::string::npos) << again.output;
}

// With the virtual machine's fault injection (docs/vm.md): the firmware resets, or the cable is
// pulled, in the middle of the job. The write stops with a clear message and the job journaled as
// interrupted; `--resume` homes and completes it; the two traces together are the fault-free
// trace, stroke by stroke: every stroke once, in order, one of them in two pieces where it was
// interrupted.
class WriteResumeFault : public WriteResume, public ::testing::WithParamInterface<const char*> {};

TEST_P(WriteResumeFault, StopsThenResumesToTheFaultFreeDrawing) {
  const std::string speed = " --vm-speed 1000 ";
  const CommandRun clean =
      write(speed + "--trace " + (dir_ / "clean.json").string() + page_args(), "clean.txt");
  ASSERT_EQ(clean.rc, 0) << clean.output;
  const ink::Ink reference = ink::load_json((dir_ / "clean.json").string());

  // Times are simulated seconds from the VM's start: homing and the link's resync take the first
  // couple of minutes (a reset at 120 s came before the first move was done), the job about six
  // and a half, so both faults come in the middle of the writing.
  const CommandRun faulty = write(speed + "--vm-faults " + GetParam() + " --trace " +
                                      (dir_ / "part1.json").string() + page_args(),
                                  "faulty.txt");
  EXPECT_EQ(faulty.rc, 3) << faulty.output;
  EXPECT_NE(faulty.output.find("stopped after move"), std::string::npos) << faulty.output;
  EXPECT_NE(faulty.output.find("penscript write --resume 2"), std::string::npos) << faulty.output;
  {
    journal::Journal j(journal_);
    const auto e = j.job(2);
    ASSERT_TRUE(e.has_value());
    EXPECT_EQ(e->state, journal::kInterrupted) << e->message;
    EXPECT_GT(e->moves_done(), 0u);
    EXPECT_LT(e->moves_done(), e->moves_total());
  }
  const CommandRun resumed =
      write(speed + "--resume --vm --trace " + (dir_ / "part2.json").string(), "resumed.txt");
  ASSERT_EQ(resumed.rc, 0) << resumed.output;
  EXPECT_NE(resumed.output.find("resuming job 2 (interrupted"), std::string::npos)
      << resumed.output;
  journal::Journal j(journal_);
  EXPECT_EQ(j.job(2)->state, journal::kDone);

  std::vector<ink::Stroke> pieces = ink::load_json((dir_ / "part1.json").string()).strokes;
  const std::vector<ink::Stroke> rest = ink::load_json((dir_ / "part2.json").string()).strokes;
  pieces.insert(pieces.end(), rest.begin(), rest.end());
  const Comparison c = compare(reference, pieces, 0, /*partial=*/false);
  EXPECT_EQ(c.lost, 0u) << c.detail;
  EXPECT_EQ(c.doubled, 0u) << c.detail;
  EXPECT_LE(c.split, 1u) << c.detail;
  std::cout << GetParam() << ": " << reference.strokes.size() << " strokes fault-free; "
            << pieces.size() << " pieces drawn over the two runs (" << c.split
            << " stroke split where it stopped), lost " << c.lost << ", doubled " << c.doubled
            << "\n";
}

INSTANTIATE_TEST_SUITE_P(Faults, WriteResumeFault,
                         ::testing::Values("reset-at=200", "close-at=260"),
                         [](const ::testing::TestParamInfo<const char*>& param) {
                           return std::string(param.param).substr(0, 5);
                         });

}  // namespace
