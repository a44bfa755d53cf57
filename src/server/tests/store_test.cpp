#include "server/store.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "server/event_hub.h"

namespace {

TEST(Store, SettingsJobsAndSamplesSurviveReopening) {
  auto path = std::filesystem::temp_directory_path() /
              ("penscript-store-" + std::to_string(::getpid()) + ".db");
  std::filesystem::remove(path);
  int64_t job = 0;
  {
    server::Store s(path.string());
    s.set_setting("origin", "[1,2]");
    s.set_setting("origin", "[3,4]");
    job = s.add_job(R"({"text":"hi"})", 40);
    s.update_job(job, "running", 12);
    s.add_sample("mine", "hello", R"({"strokes":[]})");
  }
  server::Store s(path.string());
  EXPECT_EQ(s.setting("origin").value_or(""), "[3,4]");
  EXPECT_FALSE(s.setting("missing").has_value());
  auto j = s.job(job);
  ASSERT_TRUE(j.has_value());
  EXPECT_EQ(j->state, "running");
  EXPECT_EQ(j->moves_done, 12);
  EXPECT_EQ(j->moves_total, 40);
  ASSERT_EQ(s.samples("mine").size(), 1u);
  EXPECT_EQ(s.styles(), std::vector<std::string>{"mine"});
  EXPECT_TRUE(s.delete_sample(s.samples("mine")[0].id));
  EXPECT_TRUE(s.samples("mine").empty());
  std::filesystem::remove(path);
}

TEST(Store, DrawingsSurviveReopeningAndTheListLeavesTheirContentOut) {
  auto path = std::filesystem::temp_directory_path() /
              ("penscript-store-drawings-" + std::to_string(::getpid()) + ".db");
  std::filesystem::remove(path);
  int64_t id = 0;
  {
    server::Store s(path.string());
    server::DrawingRecord d;
    d.name = "signature.svg";
    d.kind = "svg";
    d.options_json = "{}";
    d.summary_json = R"({"strokes":3})";
    d.content = "<svg/>";
    id = s.add_drawing(d);
    d.name = "other.gcode";
    s.add_drawing(d);
  }
  server::Store s(path.string());
  auto d = s.drawing(id);
  ASSERT_TRUE(d.has_value());
  EXPECT_EQ(d->name, "signature.svg");
  EXPECT_EQ(d->content, "<svg/>");
  EXPECT_EQ(d->summary_json, R"({"strokes":3})");
  auto all = s.drawings();
  ASSERT_EQ(all.size(), 2u);
  EXPECT_EQ(all[0].id, id);
  EXPECT_EQ(all[1].name, "other.gcode");
  EXPECT_TRUE(all[0].content.empty());
  EXPECT_TRUE(s.delete_drawing(id));
  EXPECT_FALSE(s.delete_drawing(id));
  EXPECT_FALSE(s.drawing(id).has_value());
  EXPECT_EQ(s.drawings().size(), 1u);
  std::filesystem::remove(path);
}

TEST(Store, RefusesAFileItCannotOpen) {
  EXPECT_THROW(server::Store("/nonexistent-dir/x/y.db"), server::StoreError);
}

TEST(EventHub, EverySubscriberGetsEachEventOnce) {
  server::EventHub hub;
  uint64_t a = hub.subscribe(), b = hub.subscribe();
  hub.publish("job", "{\"n\":1}");
  server::EventHub::Event e;
  ASSERT_TRUE(hub.next(a, e, 10));
  EXPECT_EQ(e.type, "job");
  EXPECT_FALSE(hub.next(a, e, 10));
  ASSERT_TRUE(hub.next(b, e, 10));
  hub.unsubscribe(a);
  EXPECT_EQ(hub.subscribers(), 1u);
}

TEST(EventHub, ASnapshotReplacesTheOneWaitingOthersAreAllDelivered) {
  server::EventHub hub;
  uint64_t a = hub.subscribe();
  hub.publish("job", "1");
  hub.publish("error-message", "e1");
  hub.publish("position", "p1");
  hub.publish("job", "2");
  hub.publish("error-message", "e2");
  hub.publish("status", "s1");
  hub.publish("job", "3");
  std::vector<std::string> got;
  server::EventHub::Event e;
  while (hub.next(a, e, 0)) got.push_back(e.type + ":" + e.json);
  EXPECT_EQ(got, (std::vector<std::string>{"error-message:e1", "position:p1", "error-message:e2",
                                           "status:s1", "job:3"}));
}

TEST(EventHub, PositionEventsCoalesceAndBacklogIsBounded) {
  server::EventHub hub;
  uint64_t a = hub.subscribe();
  for (int i = 0; i < 10; ++i) hub.publish("position", std::to_string(i));
  server::EventHub::Event e;
  ASSERT_TRUE(hub.next(a, e, 10));
  EXPECT_EQ(e.json, "9");  // the ten positions collapsed into the newest
  EXPECT_FALSE(hub.next(a, e, 0));
  for (int i = 0; i < 1000; ++i) hub.publish("log", std::to_string(i));
  ASSERT_TRUE(hub.next(a, e, 10));
  EXPECT_NE(e.json, "0");  // the oldest logs were dropped to bound the backlog
  int count = 1;
  while (hub.next(a, e, 0)) ++count;
  EXPECT_LE(count, 256);
  EXPECT_GT(count, 200);
}

}  // namespace

TEST(Store, SeveralSamplesAtOnceAndOneById) {
  server::Store s(":memory:");
  const std::vector<int64_t> ids = s.add_samples(
      "ada", {{"one", R"({"strokes":[[[0,0]]]})"}, {"two", R"({"strokes":[[[1,1]]]})"}});
  ASSERT_EQ(ids.size(), 2u);
  EXPECT_EQ(s.samples("ada").size(), 2u);
  auto two = s.sample(ids[1]);
  ASSERT_TRUE(two.has_value());
  EXPECT_EQ(two->text, "two");
  EXPECT_EQ(two->style, "ada");
  EXPECT_FALSE(s.sample(ids[1] + 100).has_value());
  EXPECT_TRUE(s.add_samples("ada", {}).empty());
}
