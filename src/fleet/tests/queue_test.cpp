// The queue's rules, the same cases on SQLite and on PostgreSQL.
#include "fleet/queue.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <set>
#include <thread>

#include "backends.h"

namespace fleet {
namespace {

using testing::Backend;
using ::testing::HasSubstr;

class QueueTest : public ::testing::TestWithParam<Backend> {
 protected:
  void SetUp() override {
    if (GetParam() == Backend::postgres) {
      std::string why;
      if (!testing::postgres_available(why)) {
        if (testing::tools_required()) FAIL() << why;
        GTEST_SKIP() << why;
      }
    }
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    url_ = testing::fresh_url(GetParam(), info->name());
    q_ = open_queue(url_);
  }
  void TearDown() override {
    q_.reset();
    if (GetParam() == Backend::sqlite)
      for (const char* suffix : {"", "-wal", "-shm"})
        std::remove((url_.substr(7) + suffix).c_str());
  }

  std::vector<NewJob> docs(int n) {
    std::vector<NewJob> out;
    for (int i = 0; i < n; ++i)
      out.push_back({"letter " + std::to_string(i),
                     R"({"text":"Dear Ada )" + std::to_string(i) + R"("})", 1000 + i});
    return out;
  }
  // Claims, starts and finishes jobs as `machine` until none is left; returns their ids.
  static std::vector<int64_t> drain(Queue& q, const std::string& machine) {
    std::vector<int64_t> ids;
    while (auto j = q.claim(machine)) {
      ids.push_back(j->id);
      q.start(j->id, machine);
      q.finish(j->id, machine);
    }
    return ids;
  }

  std::string url_;
  std::unique_ptr<Queue> q_;
};

TEST_P(QueueTest, AddKeepsDocumentsAsGiven) {
  const std::vector<int64_t> ids = q_->add_batch(docs(3));
  ASSERT_EQ(ids.size(), 3u);
  EXPECT_LT(ids[0], ids[1]);
  const Job j = q_->job(ids[1]);
  EXPECT_EQ(j.title, "letter 1");
  EXPECT_EQ(j.document, R"({"text":"Dear Ada 1"})");
  EXPECT_EQ(j.seed, 1001);
  EXPECT_EQ(j.state, JobState::waiting);
  EXPECT_GT(j.created_ms, 0);
  EXPECT_EQ(q_->job(ids[0]).batch, j.batch);
  EXPECT_NE(q_->add_batch(docs(1)).at(0), ids[2]);
  EXPECT_NE(q_->jobs().back().batch, j.batch);
}

TEST_P(QueueTest, AddIsAllOrNothing) {
  q_->add_batch(docs(2));
  std::vector<NewJob> batch = docs(4);
  batch[2].document = R"({"text": "unclosed)";
  try {
    q_->add_batch(batch);
    FAIL() << "a batch with a broken document was added";
  } catch (const QueueError& e) {
    EXPECT_THAT(e.what(), HasSubstr("document 3 of 4"));
  }
  EXPECT_EQ(q_->jobs().size(), 2u);
  EXPECT_THROW(q_->add_batch({}), QueueError);
  EXPECT_EQ(q_->jobs().size(), 2u);
}

TEST_P(QueueTest, EachJobIsClaimedOnceOldestFirst) {
  const std::vector<int64_t> ids = q_->add_batch(docs(3));
  auto a = q_->claim("a");
  auto b = q_->claim("b");
  ASSERT_TRUE(a && b);
  EXPECT_EQ(a->id, ids[0]);
  EXPECT_EQ(b->id, ids[1]);
  EXPECT_EQ(a->state, JobState::claimed);
  EXPECT_EQ(a->machine, "a");
  // Claiming again before starting gives the same job: a worker that restarted loses nothing.
  EXPECT_EQ(q_->claim("a")->id, ids[0]);
  q_->start(a->id, "a");
  EXPECT_THROW(q_->claim("a"), QueueError);  // one job at a time per machine
  auto c = q_->claim("c");
  ASSERT_TRUE(c);
  EXPECT_EQ(c->id, ids[2]);
  EXPECT_FALSE(q_->claim("d"));
}

TEST_P(QueueTest, ConcurrentClaimersTakeEveryJobExactlyOnce) {
  constexpr int kJobs = 60, kWorkers = 8;
  q_->add_batch(docs(kJobs));
  std::vector<std::vector<int64_t>> got(kWorkers);
  std::vector<std::string> errors(kWorkers);
  std::vector<std::thread> threads;
  for (int w = 0; w < kWorkers; ++w)
    threads.emplace_back([&, w] {
      try {
        auto q = open_queue(url_);  // a connection of its own
        got[w] = drain(*q, "m" + std::to_string(w));
      } catch (const std::exception& e) {
        errors[w] = e.what();
      }
    });
  for (auto& t : threads) t.join();
  std::multiset<int64_t> all;
  for (int w = 0; w < kWorkers; ++w) {
    EXPECT_EQ(errors[w], "") << "worker " << w;
    all.insert(got[w].begin(), got[w].end());
  }
  EXPECT_EQ(all.size(), static_cast<size_t>(kJobs));
  EXPECT_EQ(std::set<int64_t>(all.begin(), all.end()).size(), all.size()) << "a job taken twice";
  for (const Job& j : q_->jobs()) EXPECT_EQ(j.state, JobState::done) << j.id;
}

TEST_P(QueueTest, SilentMachinesGoOfflineAndOnlyUnstartedJobsReturn) {
  const std::vector<int64_t> ids = q_->add_batch(docs(3));
  const int64_t started = q_->claim("a")->id;
  q_->start(started, "a");
  q_->progress(started, "a", 40, 100, R"({"move":40})");
  const int64_t unstarted = q_->claim("b")->id;
  q_->heartbeat("c");

  Reaped none = q_->reap(3600 * 1000);  // an hour: everyone is fresh
  EXPECT_TRUE(none.machines.empty());

  Reaped r = q_->reap(0);
  EXPECT_EQ(r.machines, (std::vector<std::string>{"a", "b", "c"}));
  EXPECT_EQ(r.returned, std::vector<int64_t>{unstarted});
  EXPECT_EQ(r.need_attention, std::vector<int64_t>{started});
  for (const Machine& m : q_->machines()) EXPECT_EQ(m.state, MachineState::offline) << m.name;
  EXPECT_TRUE(q_->reap(0).machines.empty()) << "offline machines are reaped once";

  const Job s = q_->job(started);
  EXPECT_EQ(s.state, JobState::needs_attention);
  EXPECT_EQ(s.machine, "a");  // its paper is in machine a
  EXPECT_EQ(s.moves_done, 40);
  EXPECT_EQ(s.resume_point, R"({"move":40})");
  EXPECT_THAT(s.error, HasSubstr("heartbeat"));
  const Job u = q_->job(unstarted);
  EXPECT_EQ(u.state, JobState::waiting);
  EXPECT_EQ(u.machine, "");

  // Others take the returned job but never the interrupted one; machine a takes nothing until a
  // person has confirmed, then only its own job.
  EXPECT_EQ(q_->claim("c")->id, unstarted);
  EXPECT_FALSE(q_->claim("a"));
  EXPECT_EQ(q_->heartbeat("a"), MachineState::idle);
  q_->confirm(started);
  EXPECT_EQ(q_->claim("d")->id, ids[2]);
  EXPECT_FALSE(q_->claim("e"));
  const auto back = q_->claim("a");
  ASSERT_TRUE(back);
  EXPECT_EQ(back->id, started);
  EXPECT_EQ(back->resume_point, R"({"move":40})");
}

TEST_P(QueueTest, IllegalTransitionsAreRefusedClearly) {
  const std::vector<int64_t> ids = q_->add_batch(docs(3));
  auto expect_refusal = [](auto&& op, const std::string& words) {
    try {
      op();
      ADD_FAILURE() << "not refused: expected '" << words << "'";
    } catch (const QueueError& e) {
      EXPECT_THAT(e.what(), HasSubstr(words));
    }
  };
  expect_refusal([&] { q_->confirm(ids[0]); }, "it is waiting");
  expect_refusal([&] { q_->requeue(ids[0]); }, "it is waiting");
  expect_refusal([&] { q_->start(ids[0], "a"); }, "it is waiting");
  expect_refusal([&] { q_->cancel(999999); }, "no job 999999");
  expect_refusal([&] { q_->job(999999); }, "no job 999999");
  expect_refusal([&] { q_->pause("nobody"); }, "no machine nobody");

  const int64_t j = q_->claim("a")->id;
  expect_refusal([&] { q_->start(j, "b"); }, "(machine a)");
  expect_refusal([&] { q_->finish(j, "a"); }, "it is claimed");
  q_->start(j, "a");
  expect_refusal([&] { q_->progress(j, "a", 5, 4); }, "not a progress");
  EXPECT_TRUE(q_->progress(j, "a", 4, 10));
  q_->finish(j, "a");
  EXPECT_EQ(q_->job(j).moves_done, 10);
  expect_refusal([&] { q_->cancel(j); }, "it is done");
  expect_refusal([&] { q_->requeue(j); }, "it is done");

  q_->cancel(ids[1]);
  EXPECT_EQ(q_->job(ids[1]).state, JobState::cancelled);
  expect_refusal([&] { q_->cancel(ids[1]); }, "it is cancelled");
  q_->requeue(ids[1]);
  EXPECT_EQ(q_->job(ids[1]).state, JobState::waiting);

  const int64_t k = q_->claim("b")->id;
  q_->start(k, "b");
  q_->fail(k, "b", "pen ran dry");
  EXPECT_EQ(q_->job(k).error, "pen ran dry");
  q_->requeue(k);
  const Job again = q_->job(k);
  EXPECT_EQ(again.state, JobState::waiting);
  EXPECT_EQ(again.machine, "");
  EXPECT_EQ(again.error, "");
}

TEST_P(QueueTest, InterruptedJobStaysWithItsMachineUntilConfirmed) {
  const std::vector<int64_t> ids = q_->add_batch(docs(2));
  const int64_t j = q_->claim("a")->id;
  q_->start(j, "a");
  q_->needs_attention(j, "a", R"({"move":7})", "pen stuck");
  EXPECT_EQ(q_->job(j).state, JobState::needs_attention);
  EXPECT_FALSE(q_->claim("a")) << "machine a still holds the interrupted page";
  EXPECT_EQ(q_->machines().at(0).current_job, j);
  EXPECT_EQ(q_->claim("b")->id, ids[1]);
  q_->confirm(j);
  EXPECT_FALSE(q_->claim("c"));
  EXPECT_EQ(q_->claim("a")->id, j);
  // Resumed and finished, it no longer shows why it was once stopped.
  q_->start(j, "a");
  q_->finish(j, "a");
  EXPECT_EQ(q_->job(j).state, JobState::done);
  EXPECT_EQ(q_->job(j).error, "");
}

TEST_P(QueueTest, CancelWhileWritingTellsTheWorkerToStop) {
  q_->add_batch(docs(1));
  const int64_t j = q_->claim("a")->id;
  q_->start(j, "a");
  EXPECT_TRUE(q_->progress(j, "a", 1, 10));
  q_->cancel(j);
  EXPECT_FALSE(q_->progress(j, "a", 2, 10));
  EXPECT_THROW(q_->finish(j, "a"), QueueError);
}

TEST_P(QueueTest, PausedMachineClaimsNothingAndSeesItInItsHeartbeat) {
  q_->add_batch(docs(1));
  EXPECT_EQ(q_->heartbeat("a"), MachineState::idle);
  q_->pause("a");
  EXPECT_EQ(q_->heartbeat("a"), MachineState::paused);
  EXPECT_FALSE(q_->claim("a"));
  q_->unpause("a");
  const auto j = q_->claim("a");
  ASSERT_TRUE(j);
  q_->start(j->id, "a");
  EXPECT_EQ(q_->heartbeat("a"), MachineState::writing);
  const std::vector<Machine> ms = q_->machines();
  ASSERT_EQ(ms.size(), 1u);
  EXPECT_EQ(ms[0].current_job, j->id);
  EXPECT_LE(ms[0].last_heartbeat_ms, q_->now_ms());
}

TEST_P(QueueTest, ReopeningKeepsTheQueue) {
  const std::vector<int64_t> ids = q_->add_batch(docs(2));
  q_->claim("a");
  q_.reset();
  auto again = open_queue(url_);
  EXPECT_EQ(again->jobs().size(), 2u);
  EXPECT_EQ(again->job(ids[0]).machine, "a");
}

TEST_P(QueueTest, ForeignDatabaseIsRefused) {
  const std::string url = testing::fresh_url(GetParam(), "foreign_db");
  testing::raw_sql(GetParam(), url, "CREATE TABLE jobs (id INTEGER PRIMARY KEY)");
  try {
    open_queue(url);
    FAIL() << "a database with another program's tables was taken";
  } catch (const QueueError& e) {
    EXPECT_THAT(e.what(), HasSubstr("not a penscript queue"));
    EXPECT_THAT(e.what(), HasSubstr("jobs"));
  }
}

TEST_P(QueueTest, NewerSchemaIsRefused) {
  q_.reset();
  testing::raw_sql(GetParam(), url_,
                   "UPDATE queue_meta SET value = '99' WHERE key = 'schema_version'");
  try {
    open_queue(url_);
    FAIL() << "a newer schema was opened";
  } catch (const QueueError& e) {
    EXPECT_THAT(e.what(), HasSubstr("version 99, newer"));
  }
}

std::string param_name(const ::testing::TestParamInfo<Backend>& info) {
  return testing::backend_name(info.param);
}

INSTANTIATE_TEST_SUITE_P(Sqlite, QueueTest, ::testing::Values(Backend::sqlite), param_name);
INSTANTIATE_TEST_SUITE_P(Postgres, QueueTest, ::testing::Values(Backend::postgres), param_name);

TEST(QueueUrl, UnknownSchemeIsRefused) {
  try {
    open_queue("mysql://localhost/queue");
    FAIL();
  } catch (const QueueError& e) {
    EXPECT_THAT(e.what(), HasSubstr("unknown queue URL"));
    EXPECT_THAT(e.what(), HasSubstr("sqlite:PATH"));
  }
}

TEST(QueueUrl, UnreachableServerIsNamedWithoutItsPassword) {
  try {
    open_queue("postgresql://fleet:secret@/queue?host=/nonexistent-penscript-socket-dir");
    FAIL();
  } catch (const QueueError& e) {
    EXPECT_THAT(e.what(), HasSubstr("cannot reach the PostgreSQL server"));
    EXPECT_THAT(e.what(), ::testing::Not(HasSubstr("secret")));
  }
}

TEST(QueueUrl, DefaultPathFollowsXdgDataHome) {
  const char* old = std::getenv("XDG_DATA_HOME");
  const std::string saved = old ? old : "";
  ::setenv("XDG_DATA_HOME", "/tmp/xdg-here", 1);
  EXPECT_EQ(default_queue_path(), "/tmp/xdg-here/penscript/queue.db");
  if (old)
    ::setenv("XDG_DATA_HOME", saved.c_str(), 1);
  else
    ::unsetenv("XDG_DATA_HOME");
}

}  // namespace
}  // namespace fleet
