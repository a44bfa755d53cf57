// The PostgreSQL server stopped and started again in the middle of a batch: the queue says the
// server is unreachable meanwhile, then reconnects by itself, and nothing done before is lost.
// The test runs a server of its own (pg_server.sh), so stopping it disturbs no other test.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include "backends.h"
#include "fleet/queue.h"

namespace fleet {
namespace {

using ::testing::HasSubstr;

struct OwnServer {
  std::string dir = std::string(FLEET_TEST_TMP) + "/pg-restart-" + std::to_string(::getpid());
  bool started = testing::pg_server("start", dir);
  ~OwnServer() { testing::pg_server("destroy", dir); }
};

TEST(PostgresRestart, ServerRestartMidBatchLosesNothing) {
  OwnServer server;
  if (!server.started) {
    if (testing::tools_required()) FAIL() << "pg_server.sh could not start a server";
    GTEST_SKIP() << "pg_server.sh could not start a server";
  }
  auto q = open_queue(testing::postgres_url(server.dir, "postgres"));
  std::vector<NewJob> batch;
  for (int i = 0; i < 10; ++i) batch.push_back({"j" + std::to_string(i), "{}", i});
  const std::vector<int64_t> ids = q->add_batch(batch);
  for (int i = 0; i < 2; ++i) {
    const int64_t id = q->claim("a")->id;
    q->start(id, "a");
    q->finish(id, "a");
  }
  const int64_t writing = q->claim("a")->id;
  q->start(writing, "a");
  q->progress(writing, "a", 30, 90, R"({"move":30})");

  ASSERT_TRUE(testing::pg_server("stop", server.dir));
  try {
    q->claim("b");
    FAIL() << "claimed from a stopped server";
  } catch (const QueueError& e) {
    EXPECT_THAT(e.what(), HasSubstr("cannot reach the PostgreSQL server"));
  }
  ASSERT_TRUE(testing::pg_server("start", server.dir));

  // The same queue object, a new connection underneath.
  const auto next = q->claim("b");
  ASSERT_TRUE(next);
  EXPECT_EQ(next->id, ids[3]);
  const Job w = q->job(writing);
  EXPECT_EQ(w.state, JobState::writing);
  EXPECT_EQ(w.moves_done, 30);
  EXPECT_EQ(w.resume_point, R"({"move":30})");
  int done = 0, waiting = 0;
  for (const Job& j : q->jobs()) {
    done += j.state == JobState::done;
    waiting += j.state == JobState::waiting;
  }
  EXPECT_EQ(done, 2);
  EXPECT_EQ(waiting, 6);
  q->finish(writing, "a");
}

}  // namespace
}  // namespace fleet
