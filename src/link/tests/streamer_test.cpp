#include "link/streamer.h"

#include <gtest/gtest.h>

#include "fake_firmware.h"

namespace {

using link::StreamResult;
using link_test::FakeFirmware;

constexpr int32_t kUp = 2717, kDown = 3532;

// `strokes` strokes of `draws` draw moves each, with the pen structure the transform makes.
machine::Job sample_job(int strokes, int draws) {
  machine::Job job;
  job.steps_per_mm[0] = job.steps_per_mm[1] = job.steps_per_mm[2] = 100;
  int32_t x = 1000;
  for (int s = 0; s < strokes; ++s) {
    job.moves.push_back({x, 2000, kUp, machine::MoveKind::kTravel, s});
    job.moves.push_back({x, 2000, kDown, machine::MoveKind::kLower, s});
    for (int i = 0; i < draws; ++i) {
      x += 100;
      job.moves.push_back({x, 2000 + (i % 2) * 50, kDown, machine::MoveKind::kDraw, s});
    }
    job.moves.push_back({x, 2000 + ((draws - 1) % 2) * 50, kUp, machine::MoveKind::kLift, s});
    x += 200;
  }
  job.strokes = static_cast<size_t>(strokes);
  return job;
}

link::StreamOptions options() {
  link::StreamOptions o;
  o.pen_up_z = kUp;
  return o;
}

// A long job keeps only the lines the firmware may still ask for: a few more than its queue holds,
// however many moves the job has (the 20-page run's memory stays flat: penscript bench long).
TEST(Streamer, TheLineLogStaysBoundedByTheQueueOnALongJob) {
  FakeFirmware fw;
  fw.capacity = 8;
  fw.move_s = 0.001;
  const machine::Job job = sample_job(100, 40);  // 4,300 moves
  link::Streamer streamer(fw, options());
  streamer.connect();
  const StreamResult r = streamer.run(job, nullptr);
  ASSERT_EQ(r.outcome, StreamResult::Outcome::kDone) << r.message;
  EXPECT_EQ(r.progress.done, job.moves.size());
  EXPECT_GE(r.max_lines_kept, 8u);
  EXPECT_LE(r.max_lines_kept, 8u + 2u);
}

TEST(Streamer, StreamsEveryMoveInOrderNeverOverfillingTheQueue) {
  FakeFirmware fw;
  fw.capacity = 8;
  fw.latency_s = 0.004;  // FREE is always a little stale: the streamer must count in-flight itself
  machine::Job job = sample_job(10, 18);
  link::Streamer streamer(fw, options());
  link::MachineInfo info = streamer.connect();
  EXPECT_TRUE(info.saw_banner);
  EXPECT_EQ(info.capacity, 8);
  size_t calls = 0;
  StreamResult r = streamer.run(job, [&](const link::Progress&) { ++calls; });
  EXPECT_EQ(r.outcome, StreamResult::Outcome::kDone) << r.message;
  EXPECT_EQ(fw.overflows, 0);
  EXPECT_LE(fw.max_queued, 8);
  EXPECT_EQ(fw.max_queued, 8) << "the queue should be kept full while there is work";
  EXPECT_LE(r.max_in_flight, 8u);
  EXPECT_EQ(r.progress.done, job.moves.size());
  EXPECT_EQ(r.progress.underruns, 0u);
  EXPECT_NEAR(r.progress.drawn_mm, r.progress.total_draw_mm, 1e-9);
  EXPECT_GT(calls, 10u);
  // HOME, then the moves exactly as the job has them.
  std::vector<std::string> moves;
  for (const std::string& l : fw.received) {
    if (l.rfind("MOVE", 0) == 0 || l == "HOME") moves.push_back(l);
  }
  ASSERT_EQ(moves.size(), job.moves.size() + 1);
  EXPECT_EQ(moves[0], "HOME");
  for (size_t i = 0; i < job.moves.size(); ++i) {
    EXPECT_EQ(moves[i + 1] + "\n", link::move_line(job.moves[i]));
  }
}

TEST(Streamer, CountsUnderrunsWhenTheLinkIsSlowerThanTheMoves) {
  FakeFirmware fw;
  fw.capacity = 2;
  fw.latency_s = 0.05;
  fw.move_s = 0.005;
  link::Streamer streamer(fw, options());
  streamer.connect();
  StreamResult r = streamer.run(sample_job(3, 10), nullptr);
  EXPECT_EQ(r.outcome, StreamResult::Outcome::kDone);
  EXPECT_GT(r.progress.underruns, 5u);
  EXPECT_EQ(fw.overflows, 0);
}

TEST(Streamer, StopsOnErrShowingTheCommandAndLiftsThePen) {
  FakeFirmware fw;
  fw.refuse_move = 40;
  machine::Job job = sample_job(6, 15);
  link::Streamer streamer(fw, options());
  streamer.connect();
  StreamResult r = streamer.run(job, nullptr);
  EXPECT_EQ(r.outcome, StreamResult::Outcome::kRefused);
  EXPECT_NE(r.message.find("ERR 11 target out of range"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find(link::move_line(job.moves[39]).substr(0, 10)), std::string::npos)
      << r.message;
  EXPECT_NE(r.message.find("move 40 of"), std::string::npos) << r.message;
  // STOP, then the pen lift; the pen ends up.
  auto stop = std::find(fw.received.begin(), fw.received.end(), "STOP");
  ASSERT_NE(stop, fw.received.end());
  ASSERT_NE(stop + 1, fw.received.end());
  EXPECT_EQ(*(stop + 1), "MOVE Z:" + std::to_string(kUp));
  EXPECT_EQ(stop + 2, fw.received.end());
  EXPECT_EQ(fw.z, kUp);
  EXPECT_LT(r.progress.done, job.moves.size());
}

TEST(Streamer, CtrlCStopsLiftsAndSaysHowFarItGot) {
  FakeFirmware fw;
  machine::Job job = sample_job(8, 12);
  link::Streamer streamer(fw, options());
  streamer.connect();
  std::atomic<bool> cancel{false};
  StreamResult r = streamer.run(
      job,
      [&](const link::Progress& p) {
        if (p.done >= 30) cancel = true;
      },
      &cancel);
  EXPECT_EQ(r.outcome, StreamResult::Outcome::kCancelled);
  EXPECT_GE(r.progress.done, 30u);
  EXPECT_LT(r.progress.done, 30u + 8 + 1);  // at most a queue's worth more
  EXPECT_EQ(r.progress.stroke, job.moves[r.progress.done - 1].stroke);
  EXPECT_EQ(fw.z, kUp);
  EXPECT_EQ(fw.received.back(), "MOVE Z:" + std::to_string(kUp));
  EXPECT_TRUE(r.pen_lifted);
}

TEST(Streamer, CtrlCDuringHomingStopsWithoutAMoveTheFirmwareWouldRefuse) {
  FakeFirmware fw;
  fw.home_s = 5;
  link::Streamer streamer(fw, options());
  streamer.connect();
  std::atomic<bool> cancel{false};
  StreamResult r = streamer.run(
      sample_job(2, 5), [&](const link::Progress& p) { cancel = p.sent > 0; }, &cancel);
  EXPECT_EQ(r.outcome, StreamResult::Outcome::kCancelled);
  EXPECT_EQ(r.progress.done, 0u);
  EXPECT_EQ(fw.received.back(), "STOP");
  EXPECT_FALSE(r.pen_lifted);
  EXPECT_NE(r.message.find("during homing"), std::string::npos) << r.message;
}

TEST(Streamer, AlarmEndsTheJobWithoutMoving) {
  FakeFirmware fw;
  fw.alarm_after_moves = 10;
  link::Streamer streamer(fw, options());
  streamer.connect();
  StreamResult r = streamer.run(sample_job(4, 10), nullptr);
  EXPECT_EQ(r.outcome, StreamResult::Outcome::kAlarm);
  EXPECT_NE(r.message.find("LIMIT_HIT"), std::string::npos) << r.message;
  EXPECT_EQ(std::count(fw.received.begin(), fw.received.end(), "STOP"), 0);
}

TEST(Streamer, ARunningDeviceWithoutBannerIsFoundWithStatus) {
  FakeFirmware fw;
  fw.banner = false;
  fw.capacity = 5;
  link::Streamer streamer(fw, options());
  link::MachineInfo info = streamer.connect();
  EXPECT_FALSE(info.saw_banner);
  EXPECT_EQ(info.capacity, 5);
  ASSERT_GE(fw.received.size(), 1u);
  EXPECT_EQ(fw.received[0], "STATUS");
  EXPECT_EQ(streamer.run(sample_job(2, 5), nullptr).outcome, StreamResult::Outcome::kDone);
}

// A port where nothing ever answers.
struct Silent : link::Transport {
  double t = 0;
  void write(const std::string&) override {}
  std::string read(double timeout) override {
    t += timeout;
    return "";
  }
  double now_s() override { return t; }
};

TEST(Streamer, NoBannerAndNoReplyIsAClearError) {
  Silent silent;
  link::Streamer streamer(silent, options());
  try {
    streamer.connect();
    FAIL();
  } catch (const link::LinkError& e) {
    EXPECT_NE(std::string(e.what()).find("no answer"), std::string::npos) << e.what();
  }
}

TEST(Streamer, RefusesAJobBeyondTheFirmwaresLimitsBeforeSendingAnything) {
  FakeFirmware fw;
  fw.limit_x = 2500;
  link::Streamer streamer(fw, options());
  streamer.connect();
  const size_t before = fw.received.size();
  try {
    streamer.run(sample_job(3, 10), nullptr);
    FAIL();
  } catch (const link::LinkError& e) {
    EXPECT_NE(std::string(e.what()).find("X:2600"), std::string::npos) << e.what();
  }
  EXPECT_EQ(fw.received.size(), before);
}

TEST(Streamer, TimeLeftComesFromTheEstimateAndShrinks) {
  FakeFirmware fw;
  machine::Job job = sample_job(5, 20);
  link::StreamOptions o = options();
  o.move_time_s.assign(job.moves.size(), 0.02);
  link::Streamer streamer(fw, o);
  streamer.connect();
  std::vector<double> left;
  streamer.run(job, [&](const link::Progress& p) { left.push_back(p.remaining_s); });
  ASSERT_GT(left.size(), 10u);
  EXPECT_NEAR(left.front(), 0.02 * job.moves.size(), 0.05);
  EXPECT_LT(left.back(), 0.05);
  EXPECT_LT(left[left.size() / 2], left.front());
}

TEST(Streamer, OnMoveReportsSentAcceptedDoneOnceEachInOrder) {
  FakeFirmware fw;
  fw.latency_s = 0.003;
  machine::Job job = sample_job(4, 9);
  link::StreamOptions o = options();
  std::vector<std::vector<link::MoveEvent>> seen(job.moves.size());
  std::vector<long> order[3];
  bool out_of_range = false;
  o.on_move = [&](long move, link::MoveEvent e) {
    if (move < 0 || static_cast<size_t>(move) >= seen.size()) {
      out_of_range = true;
      return;
    }
    seen[static_cast<size_t>(move)].push_back(e);
    order[static_cast<int>(e)].push_back(move);
  };
  link::Streamer streamer(fw, o);
  streamer.connect();
  StreamResult r = streamer.run(job, nullptr);
  ASSERT_EQ(r.outcome, StreamResult::Outcome::kDone) << r.message;
  EXPECT_FALSE(out_of_range);
  const std::vector<link::MoveEvent> life = {link::MoveEvent::kSent, link::MoveEvent::kAccepted,
                                             link::MoveEvent::kDone};
  for (size_t i = 0; i < seen.size(); ++i) EXPECT_EQ(seen[i], life) << "move " << i;
  for (const std::vector<long>& o2 : order) {
    ASSERT_EQ(o2.size(), job.moves.size());
    for (size_t i = 0; i < o2.size(); ++i) EXPECT_EQ(o2[i], static_cast<long>(i));
  }
  EXPECT_EQ(r.progress.first_undone, job.moves.size());
}

TEST(Streamer, AResetMidJobSendsNothingMoreAndNamesTheFirstMoveNotDone) {
  FakeFirmware fw;
  fw.reset_after_moves = 25;
  machine::Job job = sample_job(6, 12);
  link::StreamOptions o = options();
  long last_done = -1;
  o.on_move = [&](long move, link::MoveEvent e) {
    if (e == link::MoveEvent::kDone) last_done = move;
  };
  link::Streamer streamer(fw, o);
  streamer.connect();
  StreamResult r = streamer.run(job, nullptr);
  EXPECT_EQ(r.outcome, StreamResult::Outcome::kReset) << r.message;
  EXPECT_EQ(r.progress.first_undone, 25u);
  EXPECT_EQ(last_done, 24);
  EXPECT_NE(r.message.find("move 26 of " + std::to_string(job.moves.size())), std::string::npos)
      << r.message;
  EXPECT_NE(r.message.find("HOME"), std::string::npos) << r.message;
  EXPECT_FALSE(r.pen_lifted);
  // Not a byte after the banner: no STOP, no pen lift (the machine does not know where it is).
  ASSERT_GT(fw.received_at_reset, 0u);
  EXPECT_EQ(fw.received.size(), fw.received_at_reset);
}

TEST(Streamer, APortClosedMidJobIsALostLinkNamingTheFirstMoveNotDone) {
  FakeFirmware fw;
  fw.close_after_moves = 17;
  machine::Job job = sample_job(5, 10);
  link::Streamer streamer(fw, options());
  streamer.connect();
  StreamResult r = streamer.run(job, nullptr);
  EXPECT_EQ(r.outcome, StreamResult::Outcome::kLinkLost) << r.message;
  EXPECT_EQ(r.progress.first_undone, 17u);
  EXPECT_NE(r.message.find("move 18 of"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("port closed"), std::string::npos) << r.message;
}

}  // namespace
