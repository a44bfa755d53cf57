// End to end, issue 24's batch: forty short letters over four `penscript worker --vm` processes,
// on an SQLite file and on a PostgreSQL server of the test's own. Every letter is written exactly
// once, by one machine; the PostgreSQL server stopped and started again mid-batch loses nothing
// (the workers wait for it, pen lifted, and go on); a worker killed mid-letter leaves that letter
// needing attention on its machine while the other three write the rest.
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <string>
#include <thread>
#include <vector>

#include "backends.h"
#include "fleet/queue.h"
#include "fleet_cli.h"

namespace {

namespace fs = std::filesystem;
using fleet::testing::Backend;

constexpr int kLetters = 40;
constexpr int kMachines = 4;

class FleetBatch : public ::testing::TestWithParam<Backend> {
 protected:
  void SetUp() override {
    std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    for (char& c : name) c = c == '/' ? '-' : c;
    dir_ = fs::path(FLEET_BATCH_TMP) / (name + "-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    ::setenv("XDG_DATA_HOME", (dir_ / "xdg").c_str(), 1);
    if (GetParam() == Backend::sqlite) {
      url_ = "sqlite:" + (dir_ / "queue.db").string();
      return;
    }
    // A server of its own, so that stopping it disturbs no other test.
    // Short: a Unix socket's path has at most 107 bytes.
    pg_dir_ = std::string(FLEET_BATCH_TMP) + "/pg" + std::to_string(::getpid()) + "-" +
              std::to_string(++servers_);
    if (!fleet::testing::pg_server("start", pg_dir_)) {
      if (fleet::testing::tools_required()) FAIL() << "pg_server.sh could not start a server";
      GTEST_SKIP() << "pg_server.sh could not start a server (apt-get install postgresql)";
    }
    url_ = fleet::testing::postgres_url(pg_dir_, "postgres");
  }
  void TearDown() override {
    if (!pg_dir_.empty()) fleet::testing::pg_server("destroy", pg_dir_);
    if (!HasFailure()) fs::remove_all(dir_);
  }

  std::string q() const { return "--queue '" + url_ + "'"; }
  std::string log_of(int w) const { return (dir_ / ("w" + std::to_string(w) + ".log")).string(); }
  std::string name_of(int w) const { return "vm" + std::to_string(w); }

  // Queues the forty letters: `penscript merge --json`, then `queue add --documents`.
  void add_letters() {
    std::ofstream(dir_ / "t.txt") << "Hi {{name}}!\n";
    std::ofstream(dir_ / "d.csv") << e2e::names_csv(kLetters);
    std::string out;
    ASSERT_EQ(e2e::penscript("merge --template " + (dir_ / "t.txt").string() + " --data " +
                                 (dir_ / "d.csv").string() +
                                 " --format card-a7 --engine font --seed 3 --json " +
                                 (dir_ / "docs.json").string(),
                             &out),
              0)
        << out;
    ASSERT_EQ(
        e2e::penscript("queue add --documents " + (dir_ / "docs.json").string() + " " + q(), &out),
        0)
        << out;
  }
  // The queue's jobs, from a connection of their own (a server restart breaks any older one);
  // empty while the server is away.
  std::vector<fleet::Job> jobs() {
    try {
      return fleet::open_queue(url_)->jobs();
    } catch (const fleet::QueueError&) {
      return {};
    }
  }
  int done_count() {
    int n = 0;
    for (const fleet::Job& j : jobs()) n += j.state == fleet::JobState::done;
    return n;
  }
  // Waits (polling the queue) until `ready` holds, at most `polls` times 50 ms.
  template <class F>
  bool wait_until(F ready, int polls = 2400) {
    for (int i = 0; i < polls; ++i) {
      if (ready()) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    return false;
  }
  // Over all workers' logs: how many lines of each job say `what`, and which machine said it.
  void tally(const std::string& what, std::map<int64_t, int>& count,
             std::map<int64_t, std::string>& machine) {
    for (int w = 0; w < kMachines; ++w) {
      for (const auto& [job, n] : e2e::job_lines(e2e::slurp(log_of(w)), what)) {
        count[job] += n;
        machine[job] = name_of(w);
      }
    }
  }
  std::string all_logs() {
    std::string s;
    for (int w = 0; w < kMachines; ++w) s += "--- " + name_of(w) + "\n" + e2e::slurp(log_of(w));
    return s;
  }

  fs::path dir_;
  std::string pg_dir_, url_;
  static inline int servers_ = 0;
};

TEST_P(FleetBatch, FortyLettersOverFourMachinesEachWrittenOnceThroughAServerRestart) {
  ASSERT_NO_FATAL_FAILURE(add_letters());
  std::vector<pid_t> workers;
  for (int w = 0; w < kMachines; ++w)
    workers.push_back(e2e::start_worker(name_of(w), 400, log_of(w), q()));

  bool restarted = false;
  if (GetParam() == Backend::postgres) {
    // Mid-batch: some letters done, most still to come, the workers writing.
    ASSERT_TRUE(wait_until([&] { return done_count() >= 6; })) << all_logs();
    ASSERT_TRUE(fleet::testing::pg_server("stop", pg_dir_));
    std::this_thread::sleep_for(std::chrono::seconds(3));
    ASSERT_TRUE(fleet::testing::pg_server("start", pg_dir_));
    restarted = true;
  }
  for (int w = 0; w < kMachines; ++w) EXPECT_EQ(e2e::wait_for(workers[w]), 0) << all_logs();

  // Each job started once ("writing" is said when a machine begins a job, never when it goes on
  // after the restart) and finished once, both by the machine the queue records.
  std::map<int64_t, int> started, finished;
  std::map<int64_t, std::string> started_by, finished_by;
  tally("): writing ", started, started_by);
  tally("): done", finished, finished_by);
  const std::vector<fleet::Job> all = jobs();
  ASSERT_EQ(all.size(), static_cast<size_t>(kLetters));
  std::map<std::string, int> per_machine;
  for (const fleet::Job& j : all) {
    EXPECT_EQ(j.state, fleet::JobState::done) << "job " << j.id;
    EXPECT_EQ(j.moves_done, j.moves_total) << "job " << j.id;
    EXPECT_GT(j.moves_total, 0) << "job " << j.id;
    EXPECT_EQ(started[j.id], 1) << "job " << j.id << " started " << started[j.id] << " times";
    EXPECT_EQ(finished[j.id], 1) << "job " << j.id << " done " << finished[j.id] << " times";
    EXPECT_EQ(started_by[j.id], j.machine) << "job " << j.id;
    EXPECT_EQ(finished_by[j.id], j.machine) << "job " << j.id;
    ++per_machine[j.machine];
  }
  EXPECT_GE(per_machine.size(), 2u) << "the letters should spread over the machines";
  if (restarted) {
    // Every worker saw the server go and come back, and none gave up.
    int saw = 0, continued = 0;
    for (int w = 0; w < kMachines; ++w) {
      const std::string log = e2e::slurp(log_of(w));
      saw += log.find("the queue answers again") != std::string::npos;
      for (const auto& [job, n] : e2e::job_lines(log, "): continuing from move")) continued += n;
    }
    EXPECT_GE(saw, 1) << all_logs();
    std::cout << saw << " of " << kMachines << " workers waited for the server; " << continued
              << " letter(s) stopped mid-way, pen lifted, and continued\n";
  }
}

// The reaping is the same SQL on both stores (fleet_tests run it on each), so this runs end to end
// on SQLite only, to keep the suite short.
using FleetBatchKill = FleetBatch;

TEST_P(FleetBatchKill, AWorkerKilledMidLetterLeavesItWithItsMachineAndTheOthersWriteTheRest) {
  ASSERT_NO_FATAL_FAILURE(add_letters());
  // vm0 slow enough to be caught mid-letter; the other three fast.
  std::vector<pid_t> workers;
  for (int w = 0; w < kMachines; ++w)
    workers.push_back(e2e::start_worker(name_of(w), w == 0 ? 20 : 400, log_of(w), q()));
  int64_t victim = 0;
  ASSERT_TRUE(wait_until([&] {
    for (const fleet::Job& j : jobs())
      if (j.machine == "vm0" && j.state == fleet::JobState::writing && j.moves_done > 0)
        victim = j.id;
    return victim != 0;
  })) << all_logs();
  ::kill(workers[0], SIGKILL);
  EXPECT_EQ(e2e::wait_for(workers[0]), -1);
  for (int w = 1; w < kMachines; ++w) EXPECT_EQ(e2e::wait_for(workers[w]), 0) << all_logs();

  // Its heartbeat has stopped: once reaped, its letter needs attention and stays on vm0.
  std::string out;
  ASSERT_EQ(e2e::penscript("queue reap --timeout 0 " + q(), &out), 0) << out;
  std::map<int64_t, int> finished;
  std::map<int64_t, std::string> finished_by;
  tally("): done", finished, finished_by);
  for (const fleet::Job& j : jobs()) {
    if (j.id == victim) {
      EXPECT_EQ(j.state, fleet::JobState::needs_attention);
      EXPECT_EQ(j.machine, "vm0");
      EXPECT_LT(j.moves_done, j.moves_total);
      EXPECT_EQ(finished[j.id], 0);
      continue;
    }
    EXPECT_EQ(j.state, fleet::JobState::done) << "job " << j.id << "\n" << all_logs();
    EXPECT_EQ(finished[j.id], 1) << "job " << j.id;
    EXPECT_EQ(finished_by[j.id], j.machine) << "job " << j.id;
  }
}

INSTANTIATE_TEST_SUITE_P(Stores, FleetBatch, ::testing::Values(Backend::sqlite, Backend::postgres),
                         [](const ::testing::TestParamInfo<Backend>& i) {
                           return fleet::testing::backend_name(i.param);
                         });
INSTANTIATE_TEST_SUITE_P(Stores, FleetBatchKill, ::testing::Values(Backend::sqlite),
                         [](const ::testing::TestParamInfo<Backend>& i) {
                           return fleet::testing::backend_name(i.param);
                         });

// The batch's one bad row (an empty name) stops the merge, naming it; the merge writes no
// documents, so `queue add` has nothing to add and the queue stays empty. (The merge's own test
// covers its messages, queue_cli_test an add with one bad file; this is the two in a row.)
TEST(FleetBatchMerge, AMergeWithOneBadRowAddsNothing) {
  const fs::path dir = fs::path(FLEET_BATCH_TMP) / ("merge-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string url = "sqlite:" + (dir / "queue.db").string();
  std::string csv = e2e::names_csv(kLetters);
  csv.replace(csv.find("\nN17\n"), 5, "\n\"\"\n");  // row 18's name empty
  std::ofstream(dir / "t.txt") << "Hi {{name}}!\n";
  std::ofstream(dir / "d.csv") << csv;
  std::string out;
  EXPECT_EQ(
      e2e::penscript("merge --template " + (dir / "t.txt").string() + " --data " +
                         (dir / "d.csv").string() + " --format card-a7 --engine font --json " +
                         (dir / "docs.json").string(),
                     &out),
      1);
  EXPECT_NE(out.find("column 'name': empty"), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(dir / "docs.json"));
  EXPECT_NE(e2e::penscript(
                "queue add --documents " + (dir / "docs.json").string() + " --queue " + url, &out),
            0);
  EXPECT_TRUE(fleet::open_queue(url)->jobs().empty());
  fs::remove_all(dir);
}

}  // namespace
