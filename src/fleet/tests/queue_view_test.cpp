#include "fleet/queue_view.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace fleet {
namespace {

using ::testing::HasSubstr;

TEST(QueueView, TimeAgoReadsAsPeopleSayIt) {
  EXPECT_EQ(time_ago(1000, 13'500), "12 s ago");
  EXPECT_EQ(time_ago(0, 5 * 60'000), "5 min ago");
  EXPECT_EQ(time_ago(0, 3 * 3'600'000), "3 h ago");
  EXPECT_EQ(time_ago(0, 4 * 86'400'000LL), "4 d ago");
  EXPECT_EQ(time_ago(2000, 1000), "just now");
}

TEST(QueueView, TableShowsStateMachineProgressAndHeartbeat) {
  Job j;
  j.id = 7;
  j.title = "ada.txt";
  j.state = JobState::writing;
  j.machine = "left";
  j.moves_done = 30;
  j.moves_total = 120;
  Machine m;
  m.name = "left";
  m.state = MachineState::writing;
  m.last_heartbeat_ms = 88'000;
  m.current_job = 7;
  const std::string t = format_table({j}, {m}, 100'000);
  EXPECT_THAT(t, HasSubstr("7    writing  left     30/120 (25 %)  ada.txt"));
  EXPECT_THAT(t, HasSubstr("left     writing  12 s ago   7"));
  const nlohmann::json js = to_json({j}, {m}, 100'000);
  EXPECT_EQ(js["jobs"][0]["state"], "writing");
  EXPECT_EQ(js["machines"][0]["heartbeat_age_s"], 12);
  EXPECT_EQ(js["machines"][0]["current_job"], 7);
  EXPECT_THAT(format_table({}, {}, 0), HasSubstr("no jobs"));
}

}  // namespace
}  // namespace fleet
