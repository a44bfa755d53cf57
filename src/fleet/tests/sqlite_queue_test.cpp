// What only the SQLite store has: a file that may be anything, and workers in separate processes.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <set>

#include "backends.h"
#include "fleet/queue.h"

namespace fleet {
namespace {

using ::testing::HasSubstr;

std::string path_of(const std::string& url) {
  return url.substr(7);
}

TEST(SqliteQueue, BrokenFileIsRefusedAndLeftAsItWas) {
  const std::string url = testing::fresh_url(testing::Backend::sqlite, "broken_file");
  const std::string garbage(4096, 'x');
  std::ofstream(path_of(url), std::ios::binary) << garbage;
  try {
    open_queue(url);
    FAIL() << "a file that is no database was opened";
  } catch (const QueueError& e) {
    EXPECT_THAT(e.what(), HasSubstr("is not an SQLite database"));
  }
  std::ifstream in(path_of(url), std::ios::binary);
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(in), {}), garbage);
}

TEST(SqliteQueue, DirectoryIsCreated) {
  const std::string url = testing::fresh_url(testing::Backend::sqlite, "nested");
  const std::string nested = path_of(url) + ".d/more/queue.db";
  open_queue("sqlite:" + nested)->add_batch({{"t", "{}", 1}});
  EXPECT_EQ(open_queue("sqlite:" + nested)->jobs().size(), 1u);
}

// Several processes, each with its own connection, claim from one file: every job once.
TEST(SqliteQueue, ProcessesNeverClaimTheSameJob) {
  constexpr int kJobs = 40, kProcesses = 4;
  const std::string url = testing::fresh_url(testing::Backend::sqlite, "processes");
  {
    std::vector<NewJob> batch;
    for (int i = 0; i < kJobs; ++i) batch.push_back({"p" + std::to_string(i), "{}", i});
    open_queue(url)->add_batch(batch);
  }
  std::vector<pid_t> children;
  for (int p = 0; p < kProcesses; ++p) {
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      int rc = 0;
      try {
        auto q = open_queue(url);
        const std::string me = "proc" + std::to_string(p);
        std::ofstream taken(path_of(url) + "." + me);
        while (auto j = q->claim(me)) {
          taken << j->id << "\n" << std::flush;
          q->start(j->id, me);
          q->finish(j->id, me);
        }
      } catch (const std::exception& e) {
        std::fprintf(stderr, "child %d: %s\n", p, e.what());
        rc = 1;
      }
      std::_Exit(rc);  // no gtest teardown in the child
    }
    children.push_back(pid);
  }
  for (pid_t pid : children) {
    int status = 0;
    ASSERT_EQ(::waitpid(pid, &status, 0), pid);
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  }
  std::multiset<int64_t> taken;
  for (int p = 0; p < kProcesses; ++p) {
    std::ifstream in(path_of(url) + ".proc" + std::to_string(p));
    for (int64_t id; in >> id;) taken.insert(id);
  }
  EXPECT_EQ(taken.size(), static_cast<size_t>(kJobs));
  EXPECT_EQ(std::set<int64_t>(taken.begin(), taken.end()).size(), taken.size())
      << "a job taken twice";
  for (const Job& j : open_queue(url)->jobs()) EXPECT_EQ(j.state, JobState::done) << j.id;
}

}  // namespace
}  // namespace fleet
