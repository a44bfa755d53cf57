#include "server/request_deadline.h"

#include <gtest/gtest.h>

namespace {

using server::RequestDeadline;
using std::chrono::milliseconds;
using std::chrono::seconds;

// A fake clock: the times are made up, nothing waits.
const RequestDeadline::Clock::time_point accepted{seconds(1000)};

TEST(RequestDeadline, AReadWaitsThePerReadTimeoutWhileTheDeadlineIsFar) {
  RequestDeadline d(accepted, seconds(10), seconds(5));
  EXPECT_EQ(d.wait_allowed(accepted), seconds(5));
  EXPECT_EQ(d.wait_allowed(accepted + seconds(4)), seconds(5));
}

TEST(RequestDeadline, AReadNearTheDeadlineWaitsOnlyWhatIsLeft) {
  RequestDeadline d(accepted, seconds(10), seconds(5));
  EXPECT_EQ(d.wait_allowed(accepted + seconds(7)), seconds(3));
  EXPECT_EQ(d.wait_allowed(accepted + milliseconds(9999)), milliseconds(1));
}

TEST(RequestDeadline, PastTheDeadlineNoReadWaits) {
  RequestDeadline d(accepted, seconds(10), seconds(5));
  EXPECT_EQ(d.wait_allowed(accepted + seconds(10)), RequestDeadline::Clock::duration::zero());
  EXPECT_EQ(d.wait_allowed(accepted + seconds(3600)), RequestDeadline::Clock::duration::zero());
}

TEST(RequestDeadline, TricklingDoesNotMoveTheDeadline) {
  // A client sending a byte every 4 s never meets a per-read timeout of 5 s; the deadline, fixed
  // at the accept, still comes.
  RequestDeadline d(accepted, seconds(10), seconds(5));
  auto now = accepted;
  int reads = 0;
  while (d.wait_allowed(now) > seconds(0) && reads < 100) {
    now += seconds(4);
    ++reads;
  }
  EXPECT_EQ(reads, 3);
}

}  // namespace
