// Issue 10 on the virtual machine: the real firmware core, the real streamer, faults injected.
// With byte faults a job must draw exactly the fault-free strokes, each once and in order; a reset,
// a closed port and a switch closing mid-move must stop it with the right outcome and say where.
// The scripted cases aim at one reply or one line each: a lost OK, a lost DONE, a damaged reply, a
// line sent twice, a line that lost its line end.
#include "bench/faults.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <sstream>

#include "bench/stroke_match.h"
#include "link/tests/tamper.h"
#include "machine/transform.h"
#include "vm/in_process_transport.h"

namespace {

using link::StreamResult;
using link_test::starts;
using link_test::Tamper;

constexpr double kTolMm = 0.05;  // a few steps (the default profile has 80 steps/mm)

const machine::Profile& profile() {
  static const machine::Profile p = machine::default_profile();
  return p;
}

const machine::Job& job() {
  static const machine::Job j = machine::Transform(profile()).build_job(bench::fault_page(5));
  return j;
}

const bench::FaultRun& reference() {
  static const bench::FaultRun r = bench::run_with_faults(job(), profile(), vm::FaultSpec{});
  return r;
}

TEST(Faults, TheReferenceRunDrawsEveryStroke) {
  const bench::FaultRun& r = reference();
  ASSERT_EQ(r.result.outcome, StreamResult::Outcome::kDone) << r.result.message;
  EXPECT_EQ(r.trace.strokes.size(), 5u);
  EXPECT_EQ(r.result.resends, 0u);
  EXPECT_EQ(r.result.resyncs, 0u);
  EXPECT_EQ(r.result.garbled, 0u);
  EXPECT_TRUE(bench::match_strokes(reference().trace, r.trace, kTolMm).same());
}

struct ByteFault {
  const char* spec;
};

class ByteFaults : public testing::TestWithParam<ByteFault> {};

TEST_P(ByteFaults, DrawEveryStrokeOnceInOrder) {
  const vm::FaultSpec f = vm::parse_faults(GetParam().spec);
  const bench::FaultRun r = bench::run_with_faults(job(), profile(), f);
  ASSERT_TRUE(r.connected) << r.connect_error;
  EXPECT_EQ(r.result.outcome, StreamResult::Outcome::kDone) << r.result.message;
  EXPECT_EQ(r.result.progress.done, job().moves.size());
  EXPECT_EQ(r.result.progress.first_undone, job().moves.size());
  const bench::StrokeMatch m = bench::match_strokes(reference().trace, r.trace, kTolMm);
  EXPECT_EQ(m.lost, 0u);
  EXPECT_EQ(m.doubled, 0u);
  EXPECT_EQ(m.extra, 0u);
  EXPECT_EQ(m.matched, reference().trace.strokes.size());
  // The fault did strike (else this test would prove nothing).
  EXPECT_GT(r.stats.bytes_dropped + r.stats.bytes_corrupted + r.stats.bytes_duplicated, 0u);
}

INSTANTIATE_TEST_SUITE_P(
    Rates, ByteFaults,
    testing::Values(ByteFault{"drop=0.002,seed=1"}, ByteFault{"drop=0.01,seed=2"},
                    ByteFault{"corrupt=0.002,seed=3"}, ByteFault{"corrupt=0.01,seed=4"},
                    ByteFault{"dup=0.002,seed=5"}, ByteFault{"dup=0.01,seed=6"},
                    ByteFault{"drop=0.003,corrupt=0.003,dup=0.003,seed=7"}));

double mid_job_s() {
  return reference().job_time_s / 2;
}

TEST(Faults, AResetMidJobStopsSendingAndSaysWhere) {
  const bench::FaultRun r = bench::run_with_faults(
      job(), profile(), vm::parse_faults("reset-at=" + std::to_string(mid_job_s())));
  ASSERT_TRUE(r.connected);
  EXPECT_EQ(r.result.outcome, StreamResult::Outcome::kReset) << r.result.message;
  EXPECT_EQ(r.stats.resets, 1u);
  const size_t at = r.result.progress.first_undone;
  EXPECT_GT(at, 0u);
  EXPECT_LT(at, job().moves.size());
  EXPECT_NE(r.result.message.find("move " + std::to_string(at + 1) + " of"), std::string::npos)
      << r.result.message;
  EXPECT_NE(r.result.message.find("HOME"), std::string::npos) << r.result.message;
  EXPECT_FALSE(r.result.pen_lifted);
}

TEST(Faults, APortClosingMidJobIsALostLinkThatSaysWhere) {
  const bench::FaultRun r = bench::run_with_faults(
      job(), profile(), vm::parse_faults("close-at=" + std::to_string(mid_job_s())));
  ASSERT_TRUE(r.connected);
  EXPECT_EQ(r.result.outcome, StreamResult::Outcome::kLinkLost) << r.result.message;
  const size_t at = r.result.progress.first_undone;
  EXPECT_GT(at, 0u);
  EXPECT_LT(at, job().moves.size());
  EXPECT_NE(r.result.message.find("closed"), std::string::npos) << r.result.message;
  EXPECT_NE(r.result.message.find("move " + std::to_string(at + 1) + " of"), std::string::npos)
      << r.result.message;
}

TEST(Faults, ASwitchClosingMidMoveStopsWithAnAlarm) {
  const bench::FaultRun r = bench::run_with_faults(
      job(), profile(), vm::parse_faults("switch-at=x@" + std::to_string(mid_job_s())));
  ASSERT_TRUE(r.connected);
  EXPECT_EQ(r.result.outcome, StreamResult::Outcome::kAlarm) << r.result.message;
  EXPECT_NE(r.result.message.find("ALARM 1"), std::string::npos) << r.result.message;
  EXPECT_NE(r.result.message.find("HOME"), std::string::npos) << r.result.message;
  EXPECT_LT(r.result.progress.first_undone, job().moves.size());
  // No stroke drawn twice before it stopped.
  const bench::StrokeMatch m = bench::match_strokes(reference().trace, r.trace, kTolMm);
  EXPECT_EQ(m.doubled, 0u);
}

struct Scripted {
  StreamResult result;
  ink::Ink trace;
  std::vector<std::vector<link::MoveEvent>> events;  // per move
  std::string written;
};

// The job on a fault-free VM through `setup`'s tampering. Lines are numbered from 1 after boot:
// HOME is N1, move i is N(i+2).
Scripted run_tampered(const std::function<void(Tamper&)>& setup) {
  vm::VmOptions vo;
  vo.profile = profile();
  vo.start_mm = {3, 3, NAN};  // as bench::run_with_faults, so the traces compare
  vm::InProcessTransport transport(vo);
  Tamper tamper(transport);
  setup(tamper);
  link::StreamOptions so;
  so.pen_up_z = machine::Transform(profile()).z_steps(profile().pen.up_z_mm);
  Scripted out;
  out.events.resize(job().moves.size());
  so.on_move = [&](long move, link::MoveEvent e) {
    out.events.at(static_cast<size_t>(move)).push_back(e);
  };
  link::Streamer streamer(tamper, so);
  streamer.connect();
  out.result = streamer.run(job(), nullptr);
  transport.machine().run_until_idle(600ull * 1000000);
  out.trace = transport.machine().trace();
  out.written = tamper.written;
  return out;
}

long line_of_move(size_t i) {
  return static_cast<long>(i) + 2;
}

void expect_same_drawing(const Scripted& s) {
  EXPECT_EQ(s.result.outcome, StreamResult::Outcome::kDone) << s.result.message;
  EXPECT_TRUE(bench::match_strokes(reference().trace, s.trace, kTolMm).same());
  const std::vector<link::MoveEvent> life = {link::MoveEvent::kSent, link::MoveEvent::kAccepted,
                                             link::MoveEvent::kDone};
  for (size_t i = 0; i < s.events.size(); ++i) ASSERT_EQ(s.events[i], life) << "move " << i;
  EXPECT_EQ(s.result.progress.first_undone, job().moves.size());
}

TEST(ScriptedFaults, ALostOkIsInferredFromTheNextOne) {
  const std::string ok = "OK ID:" + std::to_string(line_of_move(20)) + " ";
  const Scripted s = run_tampered([&](Tamper& t) {
    t.on_reply = [ok, lost = false](std::string& l) mutable {
      if (lost || !starts(l, ok)) return true;
      return !(lost = true);
    };
  });
  expect_same_drawing(s);
}

TEST(ScriptedFaults, TheLastDoneLostIsFoundByAskingStatus) {
  const std::string done = "DONE ID:" + std::to_string(line_of_move(job().moves.size() - 1)) + " ";
  const Scripted s = run_tampered(
      [&](Tamper& t) { t.on_reply = [done](std::string& l) { return !starts(l, done); }; });
  expect_same_drawing(s);
}

TEST(ScriptedFaults, TheLastLineInFlightLosingItsLineEndIsFoundByATimeout) {
  // The line never ends, so the firmware never answers it: only a timeout can find it (the
  // resync's line end then completes it, and it is accepted as it is: nothing is sent twice).
  const std::string last = "N" + std::to_string(line_of_move(job().moves.size() - 1)) + " ";
  const Scripted s = run_tampered([&](Tamper& t) {
    t.on_write = [last, done = false](const std::string& b) mutable {
      if (done || !starts(b, last)) return b;
      done = true;
      return b.substr(0, b.size() - 1);
    };
  });
  expect_same_drawing(s);
  EXPECT_GE(s.result.resyncs, 1u);
}

TEST(ScriptedFaults, AByteLostInsideALineIsRefusedAndResent) {
  const std::string victim = "N" + std::to_string(line_of_move(30)) + " ";
  const Scripted s = run_tampered([&](Tamper& t) {
    t.on_write = [victim, done = false](const std::string& b) mutable {
      if (done || !starts(b, victim)) return b;
      done = true;
      return b.substr(0, 6) + b.substr(7);
    };
  });
  expect_same_drawing(s);
  EXPECT_GE(s.result.resends, 1u);
}

TEST(ScriptedFaults, AnOldLineArrivingAgainIsNotDrawnAgain) {
  // A draw move of the first stroke comes again while a later stroke is being drawn: run again,
  // it would draw a line back across the page.
  size_t old = 0;
  while (job().moves[old].kind != machine::MoveKind::kDraw) ++old;
  old += 3;
  const std::string copy_of = "N" + std::to_string(line_of_move(old)) + " ";
  const std::string later = "N" + std::to_string(line_of_move(old + 50)) + " ";
  const Scripted s = run_tampered([&](Tamper& t) {
    t.on_write = [copy_of, later, saved = std::string()](const std::string& b) mutable {
      if (starts(b, copy_of) && saved.empty()) saved = b;
      if (starts(b, later) && !saved.empty()) return b + saved;
      return b;
    };
  });
  expect_same_drawing(s);
}

TEST(ScriptedFaults, ALineSentTwiceInARowRunsOnce) {
  const std::string twice = "N" + std::to_string(line_of_move(40)) + " ";
  const Scripted s = run_tampered([&](Tamper& t) {
    t.on_write = [twice](const std::string& b) { return starts(b, twice) ? b + b : b; };
  });
  expect_same_drawing(s);
}

TEST(ScriptedFaults, DamagedRepliesAreNotReadAsOthers) {
  // A DONE whose ID lost a digit's worth, one beyond anything accepted, an OK merged with the next
  // line: none may count as a move finished or accepted.
  const std::string done = "DONE ID:" + std::to_string(line_of_move(25)) + " ";
  const std::string ok = "OK ID:" + std::to_string(line_of_move(50)) + " ";
  const Scripted s = run_tampered([&](Tamper& t) {
    t.on_reply = [done, ok](std::string& l) {
      if (starts(l, done)) l = "DONE ID:9" + l.substr(8);  // ID:9<n>: never sent yet
      if (starts(l, ok)) l += "DONE ID:1 FREE:3";
      return true;
    };
  });
  expect_same_drawing(s);
  EXPECT_GE(s.result.garbled, 1u);
}

TEST(ScriptedFaults, EveryJobLineGoesOutNumberedAndChecksummed) {
  const Scripted s = run_tampered([](Tamper&) {});
  expect_same_drawing(s);
  size_t moves = 0;
  std::istringstream in(s.written);
  for (std::string l; std::getline(in, l);) {
    if (l.find("MOVE") == std::string::npos && l.find("HOME") == std::string::npos) continue;
    ++moves;
    EXPECT_EQ(l[0], 'N') << l;
    EXPECT_NE(l.find('*'), std::string::npos) << l;
  }
  EXPECT_EQ(moves, job().moves.size() + 1);  // and HOME, each once: nothing was resent
}

}  // namespace
