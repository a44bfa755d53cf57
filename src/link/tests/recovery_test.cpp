// Recovery from a damaged line on the wall clock's terms (issue 23): the fake firmware has a
// latency, a queue and move times in simulated time, so what the streamer waits for shows in the
// job's duration. A damaged reply is probed at once, not after the reply timeout; the reply
// timeout follows the measured round trip within its floor and ceiling; a damaged line does not
// leave the firmware idle.
#include <gtest/gtest.h>

#include <functional>

#include "fake_firmware.h"
#include "link/streamer.h"
#include "link/tests/tamper.h"

namespace {

using link::StreamResult;
using link_test::FakeFirmware;
using link_test::starts;
using link_test::Tamper;

constexpr int32_t kUp = 2717, kDown = 3532;

machine::Job job_of(int moves) {
  machine::Job job;
  job.steps_per_mm[0] = job.steps_per_mm[1] = job.steps_per_mm[2] = 100;
  job.moves.push_back({1000, 2000, kUp, machine::MoveKind::kTravel, 0});
  job.moves.push_back({1000, 2000, kDown, machine::MoveKind::kLower, 0});
  for (int i = 0; i < moves - 3; ++i) {
    job.moves.push_back({1100 + 100 * i, 2000 + (i % 2) * 50, kDown, machine::MoveKind::kDraw, 0});
  }
  job.moves.push_back({1000 + 100 * (moves - 3), 2000, kUp, machine::MoveKind::kLift, 0});
  job.strokes = 1;
  return job;
}

struct Streamed {
  StreamResult result;
  double job_s = 0;  // simulated, from the first byte of the job to its end
  double reply_timeout_s = 0, srtt_s = 0;
};

// Streams `moves` moves (HOME first: it is N1, move i is N(i+2)) to `fw` through `tamper`.
Streamed stream(FakeFirmware& fw, int moves, const std::function<void(Tamper&)>& tamper,
                link::StreamOptions o = {}) {
  Tamper t(fw);
  o.pen_up_z = kUp;
  link::Streamer streamer(t, o);
  streamer.connect();
  tamper(t);
  const double t0 = t.now_s();
  Streamed r;
  r.result = streamer.run(job_of(moves), nullptr);
  r.job_s = t.now_s() - t0;
  r.reply_timeout_s = streamer.rtt().timeout_s();
  r.srtt_s = streamer.rtt().srtt_s();
  return r;
}

FakeFirmware firmware(int capacity, double latency_s) {
  FakeFirmware fw;
  fw.capacity = capacity;
  fw.latency_s = latency_s;
  fw.move_s = 0.02;
  fw.home_s = 0.1;
  return fw;
}

// A reply timeout that would show: any wait for it costs seconds.
link::StreamOptions slow_timeouts() {
  link::StreamOptions o;
  o.ack_timeout_s = o.resync_timeout_s = 10;
  o.ack_timeout_floor_s = 5;
  return o;
}

TEST(Recovery, ADamagedAnswerToTheLastLineIsProbedAtOnce) {
  FakeFirmware clean_fw = firmware(8, 0.002);
  const Streamed clean = stream(
      clean_fw, 60, [](Tamper&) {}, slow_timeouts());
  ASSERT_EQ(clean.result.outcome, StreamResult::Outcome::kDone) << clean.result.message;

  // The last line's OK comes damaged: nothing else is due, so waiting would wait the timeout out.
  FakeFirmware fw = firmware(8, 0.002);
  const std::string last_ok = "OK ID:" + std::to_string(60 + 1) + " ";
  const Streamed r = stream(
      fw, 60,
      [&](Tamper& t) {
        t.on_reply = [last_ok, done = false](std::string& l) mutable {
          if (done || !starts(l, last_ok)) return true;
          done = true;
          l[3] = 'J';  // "OK JD:61 FREE:..": no firmware message
          return true;
        };
      },
      slow_timeouts());
  ASSERT_EQ(r.result.outcome, StreamResult::Outcome::kDone) << r.result.message;
  EXPECT_EQ(r.result.progress.done, 60u);
  EXPECT_GE(r.result.garbled, 1u);
  EXPECT_GE(r.result.garbled_probes, 1u);
  EXPECT_EQ(r.result.timeouts, 0u);
  EXPECT_LT(r.job_s, clean.job_s + 0.05) << "the damaged OK was waited for";
  EXPECT_EQ(r.result.resends, 1u) << "one line sent again, no more";
  EXPECT_EQ(fw.received.size(), clean_fw.received.size()) << "and it did not run twice";
}

TEST(Recovery, ALostLineEndCostsTheMeasuredRoundTripNotTheCeiling) {
  // The last line loses its line end, so the firmware never answers it and no later line comes to
  // finish it: only the reply timeout finds it. At a 4 ms round trip it is the 5 ms floor.
  link::StreamOptions o;
  o.ack_timeout_s = o.resync_timeout_s = 10;
  FakeFirmware clean_fw = firmware(8, 0.002);
  const Streamed clean = stream(
      clean_fw, 60, [](Tamper&) {}, o);
  FakeFirmware fw = firmware(8, 0.002);
  const std::string last = "N" + std::to_string(60 + 1) + " ";
  const Streamed r = stream(
      fw, 60,
      [&](Tamper& t) {
        t.on_write = [last, done = false](const std::string& b) mutable {
          if (done || !starts(b, last)) return b;
          done = true;
          return b.substr(0, b.size() - 1);
        };
      },
      o);
  ASSERT_EQ(r.result.outcome, StreamResult::Outcome::kDone) << r.result.message;
  EXPECT_EQ(r.result.timeouts, 1u);
  EXPECT_LT(r.job_s, clean.job_s + 0.1) << "waited " << r.job_s - clean.job_s << " s";
  EXPECT_NEAR(r.reply_timeout_s, o.ack_timeout_floor_s, 1e-9);
}

TEST(Recovery, TheReplyTimeoutFollowsTheMeasuredRoundTrip) {
  // A slow adapter: 60 ms each way. The estimate finds the 120 ms round trip and waits a little
  // more than that, between the floor and the ceiling.
  FakeFirmware fw = firmware(8, 0.06);
  const Streamed r = stream(fw, 40, [](Tamper&) {});
  ASSERT_EQ(r.result.outcome, StreamResult::Outcome::kDone) << r.result.message;
  EXPECT_NEAR(r.srtt_s, 0.12, 0.02);
  EXPECT_GT(r.reply_timeout_s, 0.12);
  EXPECT_LT(r.reply_timeout_s, 0.5);
  EXPECT_EQ(r.result.timeouts, 0u) << "no spurious timeout on a slow link";
}

TEST(Recovery, ADamagedLineLeavesTheFirmwareNoIdleTime) {
  // A short queue (3 moves, 60 ms of work) and a 16 ms round trip: a recovery that took more
  // than a round trip or two would starve the firmware, and the job would take longer.
  FakeFirmware clean_fw = firmware(3, 0.008);
  const Streamed clean = stream(clean_fw, 80, [](Tamper&) {});
  ASSERT_EQ(clean.result.outcome, StreamResult::Outcome::kDone);
  ASSERT_EQ(clean.result.progress.underruns, 0u);
  for (int victim : {20, 41, 62}) {
    FakeFirmware fw = firmware(3, 0.008);
    const std::string line = "N" + std::to_string(victim) + " ";
    const Streamed r = stream(fw, 80, [&](Tamper& t) {
      t.on_write = [line, done = false](const std::string& b) mutable {
        if (done || !starts(b, line)) return b;
        done = true;
        return b.substr(0, 8) + b.substr(9);  // a byte lost: refused by its CRC
      };
    });
    ASSERT_EQ(r.result.outcome, StreamResult::Outcome::kDone) << r.result.message;
    EXPECT_EQ(r.result.progress.done, 80u);
    EXPECT_GE(r.result.resends, 1u);
    EXPECT_EQ(r.result.progress.underruns, 0u) << "line " << victim;
    EXPECT_NEAR(r.job_s, clean.job_s, 0.005) << "line " << victim << ": the firmware waited";
  }
}

TEST(Recovery, ABurstOfRefusalsSendsTheWindowAgainOnce) {
  // A line damaged with 7 more behind it: each is refused with the same RESEND. The first sends
  // from there again; the other refusals are old news and must not send the window again each.
  FakeFirmware fw = firmware(8, 0.002);
  const Streamed r = stream(fw, 60, [](Tamper& t) {
    t.on_write = [done = false](const std::string& b) mutable {
      if (done || !starts(b, "N10 ")) return b;
      done = true;
      return b.substr(0, 8) + b.substr(9);
    };
  });
  ASSERT_EQ(r.result.outcome, StreamResult::Outcome::kDone) << r.result.message;
  EXPECT_GE(r.result.resends, 1u);
  EXPECT_LE(r.result.resends, 8u);
  EXPECT_EQ(fw.overflows, 0);
}

}  // namespace
