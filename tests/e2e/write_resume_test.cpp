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
#include <regex>
#include <thread>

#include "command_run.h"
#include "ink/deviation.h"
#include "ink/ink_json.h"
#include "journal/journal.h"
#include "temp_dir.h"

namespace {

namespace fs = std::filesystem;

using e2e::CommandRun;
using e2e::slurp;

const std::string kText = "Ink on paper, one stroke at a time.";

class WriteResume : public ::testing::Test {
 protected:
  std::string common() const {
    return std::string(" --profile ") + PENSCRIPT_SOURCE_DIR + "/profiles/default.json --journal " +
           journal_ + " ";
  }
  CommandRun write(const std::string& args, const std::string& log_name) const {
    return e2e::run_logged(std::string(PENSCRIPT_BIN) + " write" + common() + args + " < /dev/null",
                           dir_ / log_name);
  }
  // `penscript write --resume` of job 1, which stopped with `first` moves done: it says so,
  // continues at the next move and finishes the job, its trace in `trace`.
  void resume_to_the_end(size_t first, const fs::path& trace) const {
    const CommandRun resumed =
        write("--vm-speed 1000 --resume --vm --trace " + trace.string(), "resumed.txt");
    ASSERT_EQ(resumed.rc, 0) << resumed.output;
    EXPECT_NE(resumed.output.find("resuming job 1 (interrupted"), std::string::npos)
        << resumed.output;
    EXPECT_NE(resumed.output.find("continuing at move " + std::to_string(first + 1)),
              std::string::npos)
        << resumed.output;
    journal::Journal j(journal_);
    EXPECT_EQ(j.job(1)->state, journal::kDone);
  }
  // The page as laid out by `engine`; the tests without an engine parameter use the font engine,
  // which lays out the line fastest.
  std::string layout_args(const std::string& engine = "font") const {
    return " --engine " + engine + " --margin 40 '" + kText + "'";
  }
  // Written on the virtual machine, the intended ink saved.
  std::string page_args(const std::string& engine = "font") const {
    return " --vm --ink " + (dir_ / "ink.json").string() + layout_args(engine);
  }
  e2e::TempDir tmp_{std::string("penscript-resume-") +
                    ::testing::UnitTest::GetInstance()->current_test_info()->name()};
  const fs::path dir_ = tmp_.path();
  const std::string journal_ = (dir_ / "journal.db").string();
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

// Where a resume from `first` (moves completed) puts ink first: the stroke of the first pen-down
// move it sends (a travel or a lift not completed draws nothing: machine/resume.h) and the point,
// page mm, where that ink begins (a draw is redone from its start; a lowering draws where it is).
// stroke is -1 when no pen-down move is left.
struct ResumeStart {
  int stroke = -1;
  double x_mm = 0, y_mm = 0;
};

ResumeStart resume_start(const machine::Job& job, size_t first) {
  for (size_t k = first; k < job.moves.size(); ++k) {
    const machine::Move& m = job.moves[k];
    if (m.kind != machine::MoveKind::kLower && m.kind != machine::MoveKind::kDraw) continue;
    const machine::Move& at = m.kind == machine::MoveKind::kDraw && k > 0 ? job.moves[k - 1] : m;
    return {m.stroke, job.page_x_mm(at), job.page_y_mm(at)};
  }
  return {};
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
    // Not moves[first].stroke: a lift not completed is skipped, the resume draws the next stroke.
    from_stroke = resume_start(j.page_job(1, 0), first).stroke;
    ASSERT_GE(from_stroke, 0);
  }
  ASSERT_NO_FATAL_FAILURE(resume_to_the_end(first, dir_ / "trace2.json"));
  journal::Journal j(journal_);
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

// A reset after the last move, while the closing home check runs (as its HOME ends, before the
// firmware reports it): the page is on paper, so the job is journaled done and there is nothing to
// resume, though the write still ends with the reset's exit code (the check was not made).
//
// Placed by move number (docs/vm.md): the HOME before the job is motion 1, the job's moves 2 to
// N + 1, the check's HOME N + 2, wherever a late host puts them in machine time.
TEST_F(WriteResume, AResetDuringTheClosingHomeCheckLeavesTheJobDone) {
  const CommandRun plan =
      e2e::run_logged(std::string(PENSCRIPT_BIN) + " write --dry-run --profile " +
                          PENSCRIPT_SOURCE_DIR + "/profiles/default.json" + layout_args(),
                      dir_ / "plan.txt");
  ASSERT_EQ(plan.rc, 0) << plan.output;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(plan.output, m, std::regex(R"((\d+) moves, )"))) << plan.output;
  const long moves = std::stol(m[1]);
  const CommandRun run =
      write("--vm-faults reset-after-move=" + std::to_string(moves + 2) + page_args(), "write.txt");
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

// Checks `pieces` against the intended strokes [from, from + pieces.size()), one piece per stroke
// in order: every piece must lie on its stroke, and cover all of it except where `open_first` or
// `open_last` says that piece was cut short by the fault (its stroke's other part is in the other
// run's trace, checked by the caller).
void check_run(const ink::Ink& intended, const std::vector<ink::Stroke>& pieces, size_t from,
               bool open_first, bool open_last, const std::string& run, Comparison& c) {
  const double tol = tolerance();
  for (size_t k = 0; k < pieces.size(); ++k) {
    const size_t i = from + k;
    if (i >= intended.strokes.size()) {
      ++c.doubled;
      c.detail += run + " piece " + std::to_string(k) + " beyond the last stroke; ";
      continue;
    }
    const ink::Stroke& want = intended.strokes[i];
    if (strays(pieces[k], want) > tol) {
      ++c.lost;
      c.detail += run + " piece " + std::to_string(k) + " strays " +
                  std::to_string(strays(pieces[k], want)) + " mm from stroke " + std::to_string(i) +
                  "; ";
      continue;
    }
    const bool open = (open_first && k == 0) || (open_last && k + 1 == pieces.size());
    if (!open && strays(want, pieces[k]) > tol) {
      ++c.lost;
      c.detail += "stroke " + std::to_string(i) + " only partly drawn by the " + run + "; ";
    }
  }
}

// With the virtual machine's fault injection (docs/vm.md): the firmware resets, or the cable is
// pulled, in the middle of the job. The write stops with a clear message and the job journaled as
// interrupted; `--resume` homes and completes it. The two traces together are the intended
// drawing, stroke by stroke: the first run's pieces are strokes 0..n1-1, the resume's pieces are
// strokes s2.. where s2 is the stroke of the first ink the resume plan draws (from the journal's
// first move not completed), and s2 is n1 (the fault came between strokes) or n1 - 1 (it came
// inside a stroke, which the two runs share: it is split once, and together they cover it).
//
// Why from the journal and not by guessing where each piece goes: what the resume redoes is the
// moves from the journal's first not completed, and that can be more than the move in progress (a
// reset throws away the firmware's unsent output, and with it the DONE of a move that had just
// ended: measured, the pen a move ahead of the journal at reset-at=197 and 279 on the rnn page). So
// the resume's first piece can retrace the end of a stroke the first run finished, or dot a dot
// again. Both are the documented overlap, and a match that expected one piece per stroke took that
// retrace for the next stroke and counted every later piece as misplaced.
//
// Against the intended ink, not a fault-free run's trace: within the same tolerance of the intended
// strokes is the stricter check, and it saves a third run and matching against the trace's dense
// points (about 100 s per test in the Debug+ASan build).
struct EngineFault {
  const char* engine;
  const char* fault;  // "reset" or "close"
  size_t after_move;
  std::string spec() const {
    return std::string(fault) + "-after-move=" + std::to_string(after_move);
  }
};

void PrintTo(const EngineFault& p, std::ostream* os) {
  *os << "--engine " << p.engine << " --vm-faults " << p.spec();
}

class WriteResumeFault : public WriteResume, public ::testing::WithParamInterface<EngineFault> {};

TEST_P(WriteResumeFault, StopsThenResumesToTheIntendedDrawing) {
  const std::string engine = GetParam().engine, fault = GetParam().spec();
  // The fault is placed by move number, so a host late on a busy computer does not move it; at
  // the default speed (50x) a late host also leaves few DONEs unread when the machine goes away
  // (at 1000x the firmware ran a whole stroke ahead of the journal, and the resume redrew it).
  const CommandRun faulty = write(
      "--vm-faults " + fault + " --trace " + (dir_ / "part1.json").string() + page_args(engine),
      "faulty.txt");
  EXPECT_EQ(faulty.rc, 3) << faulty.output;
  EXPECT_NE(faulty.output.find("stopped after move"), std::string::npos) << faulty.output;
  EXPECT_NE(faulty.output.find("penscript write --resume 1"), std::string::npos) << faulty.output;
  size_t first = 0;
  ResumeStart start;
  {
    journal::Journal j(journal_);
    const auto e = j.job(1);
    ASSERT_TRUE(e.has_value());
    EXPECT_EQ(e->state, journal::kInterrupted) << e->message;
    first = e->pages[0].done;
    // Motion N is the job's move N - 1 (HOME first), cut off before its DONE: N - 2 moves done
    // at the most, and the journal behind that by no more than the DONEs the host had not read
    // when the machine went away, never more than a queue's worth.
    const size_t cut = GetParam().after_move - 2;
    EXPECT_LE(first, cut) << faulty.output;
    EXPECT_GE(first + 32, cut) << faulty.output;
    ASSERT_GT(first, 0u) << "the fault came before the first move was done: " << faulty.output;
    ASSERT_LT(first, e->pages[0].total) << "the fault came after the last move: " << faulty.output;
    start = resume_start(j.page_job(1, 0), first);
    ASSERT_GE(start.stroke, 0);
  }
  const size_t resume_stroke = static_cast<size_t>(start.stroke);
  ASSERT_NO_FATAL_FAILURE(resume_to_the_end(first, dir_ / "part2.json"));
  journal::Journal j(journal_);

  const ink::Ink intended = ink::load_json((dir_ / "ink.json").string());
  const std::vector<ink::Stroke> part1 = ink::load_json((dir_ / "part1.json").string()).strokes;
  const std::vector<ink::Stroke> part2 = ink::load_json((dir_ / "part2.json").string()).strokes;
  const size_t n1 = part1.size(), total = intended.strokes.size();
  ASSERT_FALSE(part2.empty()) << slurp(dir_ / "resumed.txt");
  // The resume's first ink starts where the journal's first move not completed does.
  EXPECT_LE(std::hypot(part2[0][0].x - start.x_mm, part2[0][0].y - start.y_mm), tolerance())
      << "the resume began drawing at (" << part2[0][0].x << ", " << part2[0][0].y
      << ") mm, its first move not completed starts at (" << start.x_mm << ", " << start.y_mm
      << ")";

  Comparison c;
  const bool split = resume_stroke + 1 == n1;
  if (resume_stroke > n1) {
    c.lost += resume_stroke - n1;
    c.detail += "strokes " + std::to_string(n1) + ".." + std::to_string(resume_stroke - 1) +
                " drawn by neither run; ";
  } else if (resume_stroke + 1 < n1) {
    c.doubled += n1 - 1 - resume_stroke;
    c.detail += "the resume redraws from stroke " + std::to_string(resume_stroke) +
                ", the first run had drawn " + std::to_string(n1) + "; ";
  }
  if (part2.size() != total - std::min(resume_stroke, total)) {
    c.detail += "the resume drew " + std::to_string(part2.size()) + " pieces for strokes " +
                std::to_string(resume_stroke) + ".." + std::to_string(total - 1) + "; ";
    if (part2.size() > total - resume_stroke) c.doubled += part2.size() - (total - resume_stroke);
  }
  check_run(intended, part1, 0, false, split, "first run", c);
  check_run(intended, part2, resume_stroke, split, false, "resume", c);
  if (split && resume_stroke < total) {
    // The stroke both runs drew a part of: together all of it.
    ink::Stroke covered = part1.back();
    covered.insert(covered.end(), part2.front().begin(), part2.front().end());
    if (strays(intended.strokes[resume_stroke], covered) > tolerance()) {
      ++c.lost;
      c.detail += "stroke " + std::to_string(resume_stroke) + " not all drawn by the two runs; ";
    }
  }
  EXPECT_EQ(c.lost, 0u) << c.detail;
  EXPECT_EQ(c.doubled, 0u) << c.detail;
  EXPECT_EQ(n1 + part2.size() - (split ? 1 : 0), total) << c.detail;
  std::cout << engine << " " << fault << ": stopped after move " << first << " of "
            << j.job(1)->moves_total() << "; " << total << " strokes intended, " << n1 << " + "
            << part2.size() << " pieces drawn (" << (split ? "stroke " : "no stroke split")
            << (split ? std::to_string(resume_stroke) + " split" : "") << "), lost " << c.lost
            << ", doubled " << c.doubled << "\n";
}

// The font page has about 750 moves and the rnn page about 550: motions 250 and 400 come while
// either is writing, in a stroke or between two.
INSTANTIATE_TEST_SUITE_P(
    Faults, WriteResumeFault,
    ::testing::Values(EngineFault{"font", "reset", 250}, EngineFault{"font", "close", 400},
                      EngineFault{"rnn", "reset", 250}, EngineFault{"rnn", "close", 400}),
    [](const ::testing::TestParamInfo<EngineFault>& param) {
      return std::string(param.param.engine) + "_" + std::string(param.param.fault).substr(0, 5);
    });

}  // namespace
