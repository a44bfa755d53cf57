// End to end: `penscript queue` adds, lists and decides on jobs in an SQLite queue, and says
// clearly what it refuses.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "fleet/queue.h"
#include "merge/merge.h"

namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

struct Result {
  int status = -1;
  std::string out;  // stdout and stderr
};

class QueueCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(QUEUE_CLI_TMP) /
           (std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "-" +
            std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    url_ = "sqlite:" + (dir_ / "queue.db").string();
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string file(const std::string& name, const std::string& text) {
    const fs::path p = dir_ / name;
    std::ofstream(p) << text;
    return p.string();
  }
  Result run(const std::string& args) {
    const std::string cmd = std::string(PENSCRIPT_BIN) + " queue " + args + " 2>&1";
    Result r;
    FILE* p = ::popen(cmd.c_str(), "r");
    if (!p) return r;
    char buf[4096];
    for (size_t n; (n = std::fread(buf, 1, sizeof buf, p)) > 0;) r.out.append(buf, n);
    const int st = ::pclose(p);
    r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
    return r;
  }
  std::string q() const { return " --queue " + url_; }

  fs::path dir_;
  std::string url_;
};

TEST_F(QueueCli, AddPrintsIdsAndListShowsTheJobs) {
  const Result add =
      run("add " + file("ada.txt", "Dear Ada") + " " + file("alan.txt", "Dear Alan") + q());
  ASSERT_EQ(add.status, 0) << add.out;
  EXPECT_EQ(add.out, "1\n2\n");
  const Result docs = run("add --documents " +
                          file("d.json", R"([{"title":"to Grace","text":"Hi","seed":5}])") + q());
  ASSERT_EQ(docs.status, 0) << docs.out;
  EXPECT_EQ(docs.out, "3\n");

  auto queue = fleet::open_queue(url_);
  queue->claim("left-desk");
  const Result list = run("list" + q());
  ASSERT_EQ(list.status, 0) << list.out;
  EXPECT_THAT(list.out, HasSubstr("ada.txt"));
  EXPECT_THAT(list.out, HasSubstr("to Grace"));
  EXPECT_THAT(list.out, HasSubstr("claimed  left-desk"));
  EXPECT_THAT(list.out, ::testing::ContainsRegex("left-desk +idle +[0-9]+ s ago +1"));

  const Result js = run("list --json" + q());
  ASSERT_EQ(js.status, 0) << js.out;
  const nlohmann::json j = nlohmann::json::parse(js.out);
  EXPECT_EQ(j["jobs"].size(), 3u);
  EXPECT_EQ(j["jobs"][2]["seed"], 5);
  EXPECT_EQ(j["machines"][0]["name"], "left-desk");
}

TEST_F(QueueCli, OneBadFileAddsNothing) {
  const Result r =
      run("add " + file("good.txt", "Dear Ada") + " " + file("empty.txt", "  \n") + q());
  EXPECT_EQ(r.status, 1);
  EXPECT_THAT(r.out, HasSubstr("empty.txt has no text"));
  EXPECT_TRUE(fleet::open_queue(url_)->jobs().empty());
}

// `queue add --template --data`: one job per row, each with its letter's own seed from the base
// seed, as `penscript merge` derives it; one bad row and nothing is added.
TEST_F(QueueCli, AddMergeMakesOneJobPerRowOrNone) {
  const std::string card = file("card.txt", "Dear {{first}},\nthank you.\n");
  const Result add =
      run("add --template " + card + " --data " + file("guests.csv", "first\nAda\nAlan\nGrace\n") +
          " --format card-a6 --engine font --seed 7" + q());
  ASSERT_EQ(add.status, 0) << add.out;
  EXPECT_EQ(add.out, "1\n2\n3\n");
  const std::vector<fleet::Job> jobs = fleet::open_queue(url_)->jobs();
  ASSERT_EQ(jobs.size(), 3u);
  for (size_t i = 0; i < jobs.size(); ++i) {
    EXPECT_EQ(jobs[i].state, fleet::JobState::waiting);
    EXPECT_EQ(static_cast<uint64_t>(jobs[i].seed), merge::letter_seed(7, i + 1));
    const nlohmann::json doc = nlohmann::json::parse(jobs[i].document);
    EXPECT_EQ(doc["format"], "card-a6");
    EXPECT_EQ(doc["engine"], "font");
    EXPECT_EQ(doc["seed"], jobs[i].seed);
  }
  EXPECT_THAT(jobs[1].title, HasSubstr("Dear Alan"));

  const Result bad = run("add --template " + card + " --data " +
                         file("bad.csv", "first\nAda\n\"\"\nGrace\n") + " --engine font" + q());
  EXPECT_EQ(bad.status, 1);
  EXPECT_THAT(bad.out, HasSubstr("nothing was added"));
  EXPECT_THAT(bad.out, HasSubstr("line 3, column 'first'"));
  EXPECT_EQ(fleet::open_queue(url_)->jobs().size(), 3u);
}

TEST_F(QueueCli, DecisionsAndTheirRefusals) {
  ASSERT_EQ(run("add " + file("a.txt", "A") + " " + file("b.txt", "B") + q()).status, 0);
  Result r = run("cancel 1 99" + q());
  EXPECT_EQ(r.status, 1);
  EXPECT_THAT(r.out, HasSubstr("cancelled job 1"));
  EXPECT_THAT(r.out, HasSubstr("no job 99"));
  r = run("requeue 1" + q());
  EXPECT_EQ(r.status, 0) << r.out;
  r = run("confirm 2" + q());
  EXPECT_EQ(r.status, 1);
  EXPECT_THAT(r.out, HasSubstr("cannot confirm job 2: it is waiting"));
  r = run("pause nobody" + q());
  EXPECT_EQ(r.status, 1);
  EXPECT_THAT(r.out, HasSubstr("no machine nobody"));
  fleet::open_queue(url_)->heartbeat("left");
  EXPECT_EQ(run("pause left" + q()).status, 0);
  EXPECT_EQ(fleet::open_queue(url_)->machines().at(0).state, fleet::MachineState::paused);
}

TEST_F(QueueCli, BadUrlAndBrokenDatabaseAreNamed) {
  Result r = run("list --queue mysql://x/y");
  EXPECT_EQ(r.status, 1);
  EXPECT_THAT(r.out, HasSubstr("unknown queue URL"));
  r = run("list --queue " + file("x.db", std::string(2048, 'x')));
  EXPECT_EQ(r.status, 1);
  EXPECT_THAT(r.out, HasSubstr("unknown queue URL"));  // a path alone is no URL
  r = run("list --queue sqlite:" + file("y.db", std::string(2048, 'x')));
  EXPECT_EQ(r.status, 1);
  EXPECT_THAT(r.out, HasSubstr("is not an SQLite database"));
  r = run("list --queue 'postgresql://u@/q?host=/nonexistent-penscript-socket-dir'");
  EXPECT_EQ(r.status, 1);
  EXPECT_THAT(r.out, HasSubstr("cannot reach the PostgreSQL server"));
}

}  // namespace
