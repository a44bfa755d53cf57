// The end-of-job home check (issue 10): after the last move the machine homes again and the
// firmware says, per axis, how far from its count it found the switch (DRIFT). On the virtual
// machine: nothing lost gives 0 on every axis, with or without backlash compensation; a carriage
// moved behind the firmware's back by a known amount gives exactly that amount; a motor skipping
// steps (skip=P) is reported as steps lost, in whole slips of 8 half-steps.
#include <gtest/gtest.h>

#include <cmath>

#include "bench/faults.h"
#include "machine/transform.h"
#include "vm/in_process_transport.h"

namespace {

using link::StreamResult;

const machine::Profile& profile() {
  static const machine::Profile p = machine::default_profile();
  return p;
}

const machine::Job& job() {
  static const machine::Job j = machine::Transform(profile()).build_job(bench::fault_page(3));
  return j;
}

link::StreamOptions checking() {
  link::StreamOptions o;
  o.home_check = true;
  return o;
}

TEST(HomeCheck, NothingLostGivesZeroOnEveryAxis) {
  const bench::FaultRun r = bench::run_with_faults(job(), profile(), vm::FaultSpec{}, checking());
  ASSERT_EQ(r.result.outcome, StreamResult::Outcome::kDone) << r.result.message;
  EXPECT_EQ(r.result.progress.done, job().moves.size());
  ASSERT_TRUE(r.result.home_check.reported);
  for (long d : r.result.home_check.drift) EXPECT_EQ(d, 0);
  EXPECT_FALSE(r.result.home_check.lost_steps());
  EXPECT_EQ(r.result.home_check.text(), "no steps lost (X 0, Y 0, Z 0)");
}

TEST(HomeCheck, WithoutTheOptionNoHomeFollowsTheJob) {
  const bench::FaultRun r = bench::run_with_faults(job(), profile(), vm::FaultSpec{});
  ASSERT_EQ(r.result.outcome, StreamResult::Outcome::kDone) << r.result.message;
  EXPECT_FALSE(r.result.home_check.reported);
}

// A machine homed and streamed by hand: `before` runs between the job and the check.
struct Checked {
  StreamResult job, check;
};
Checked job_then_check(vm::VmOptions vo, const std::function<void(vm::VirtualMachine&)>& before) {
  vo.profile = profile();
  vo.start_mm = {3, 3, NAN};
  vm::InProcessTransport transport(vo);
  link::StreamOptions so;
  so.pen_up_z = machine::Transform(profile()).z_steps(profile().pen.up_z_mm);
  link::Streamer streamer(transport, so);
  streamer.connect();
  Checked out;
  out.job = streamer.run(job(), nullptr);
  before(transport.machine());
  streamer.options().home = false;
  streamer.options().home_check = true;
  out.check = streamer.run(machine::Job{}, nullptr);  // no moves: only the checking HOME
  return out;
}

TEST(HomeCheck, BacklashCompensationLeavesNoFalseDrift) {
  vm::VmOptions vo;
  vo.compensate_backlash = true;
  ASSERT_GT(profile().axes[0].backlash_mm, 0);
  const Checked c = job_then_check(vo, [](vm::VirtualMachine&) {});
  ASSERT_EQ(c.job.outcome, StreamResult::Outcome::kDone) << c.job.message;
  ASSERT_EQ(c.check.outcome, StreamResult::Outcome::kDone) << c.check.message;
  ASSERT_TRUE(c.check.home_check.reported);
  for (long d : c.check.home_check.drift) EXPECT_EQ(d, 0);
}

TEST(HomeCheck, ACarriageMovedBehindTheFirmwaresBackIsMeasuredExactly) {
  const double spmm_x = profile().axes[0].steps_per_mm(), spmm_y = profile().axes[1].steps_per_mm();
  const Checked c = job_then_check(vm::VmOptions{}, [&](vm::VirtualMachine& m) {
    // The motor (and the carriage with it) 40 steps further from the X switch, 24 steps nearer
    // the Y switch. place() leaves the play taken up toward the switch, as every seek ends, so
    // the motor's shift is exactly what the next homing finds.
    m.place(0, m.mechanism().axis(0).motor_mm() + 40 / spmm_x);
    m.place(1, m.mechanism().axis(1).motor_mm() - 24 / spmm_y);
  });
  ASSERT_EQ(c.check.outcome, StreamResult::Outcome::kDone) << c.check.message;
  ASSERT_TRUE(c.check.home_check.reported);
  EXPECT_EQ(c.check.home_check.drift[0], -40);
  EXPECT_EQ(c.check.home_check.drift[1], 24);
  EXPECT_EQ(c.check.home_check.drift[2], 0);
  EXPECT_TRUE(c.check.home_check.lost_steps());
  const std::string text = c.check.home_check.text();
  EXPECT_NE(text.find("X lost 40 steps (the carriage was 40 steps further from its switch"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("Y lost 24 steps (the carriage was 24 steps nearer its switch"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("Z 0"), std::string::npos) << text;
}

TEST(HomeCheck, AMotorSkippingStepsIsReportedAsStepsLost) {
  const bench::FaultRun r =
      bench::run_with_faults(job(), profile(), vm::parse_faults("skip=0.0005,seed=3"), checking());
  ASSERT_EQ(r.result.outcome, StreamResult::Outcome::kDone) << r.result.message;
  ASSERT_TRUE(r.result.home_check.reported);
  uint64_t slipped = 0;
  for (int a = 0; a < 3; ++a) {
    const uint64_t s = r.stats.mechanism.axes[static_cast<size_t>(a)].slipped_steps;
    slipped += s;
    const long d = r.result.home_check.drift[a];
    EXPECT_EQ(d % 8, 0) << "axis " << a << ": each slip loses a whole cycle of 8 half-steps";
    if (s == 0) {
      EXPECT_EQ(d, 0) << "axis " << a << " never slipped";
    }
    EXPECT_LE(std::labs(d), static_cast<long>(s)) << "axis " << a;
  }
  ASSERT_GT(slipped, 0u) << "the fault did strike";
  EXPECT_TRUE(r.result.home_check.lost_steps()) << r.result.home_check.text();
  EXPECT_NE(r.result.home_check.text().find(" lost "), std::string::npos);
}

}  // namespace
