// End to end: `penscript worker` on virtual machines takes the jobs of an SQLite queue. Several
// workers write every letter exactly once between them; a worker killed mid-letter leaves that
// letter needing attention on its machine while the rest flows to the others, and once a person
// confirms it, its machine continues it from its journal; a document it cannot write fails alone.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <string>
#include <thread>

#include "fleet/queue.h"
#include "fleet_cli.h"

namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

// Short letters in the network-free engine, so that a test writes many in seconds.
const char* const kShort = "Hi {{name}}!\n";
// One long enough to be caught in the middle.
const char* const kLong =
    "Dear {{name}},\nthank you for the lovely afternoon, the tea and the cake.\n";

class WorkerCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(WORKER_CLI_TMP) /
           (std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "-" +
            std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    url_ = "sqlite:" + (dir_ / "queue.db").string();
    ::setenv("XDG_DATA_HOME", (dir_ / "xdg").c_str(), 1);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string file(const std::string& name, const std::string& text) {
    const fs::path p = dir_ / name;
    std::ofstream(p) << text;
    return p.string();
  }
  static int run(const std::string& args, std::string* out = nullptr) {
    return e2e::penscript(args, out);
  }
  // Queues `letters` merged letters of `text`.
  void add_letters(int letters, const char* text = kShort) {
    const std::string csv = e2e::names_csv(letters);
    const std::string docs = (dir_ / "docs.json").string();
    ASSERT_EQ(run("merge --template " + file("t.txt", text) + " --data " + file("d.csv", csv) +
                  " --format card-a7 --engine font --seed 3 --json " + docs),
              0);
    std::string out;
    ASSERT_EQ(run("queue add --documents " + docs + q(), &out), 0) << out;
  }
  // A worker in the background; its output goes to `log`.
  pid_t start_worker(const std::string& name, double speed, const std::string& log) {
    return e2e::start_worker(name, speed, log, q());
  }
  static int wait_for(pid_t pid) { return e2e::wait_for(pid); }
  std::unique_ptr<fleet::Queue> queue() { return fleet::open_queue(url_); }
  std::string q() const { return " --queue " + url_; }
  static std::string slurp(const fs::path& p) { return e2e::slurp(p); }

  fs::path dir_;
  std::string url_;
};

TEST_F(WorkerCli, FourWorkersWriteEveryLetterExactlyOnce) {
  add_letters(12);
  std::vector<pid_t> workers;
  for (int w = 0; w < 4; ++w) {
    workers.push_back(start_worker("vm" + std::to_string(w), 400,
                                   (dir_ / ("w" + std::to_string(w) + ".log")).string()));
  }
  for (pid_t p : workers) EXPECT_EQ(wait_for(p), 0);

  std::map<int64_t, int> written;  // job -> how many "done" lines name it, over all workers
  for (int w = 0; w < 4; ++w) {
    for (const auto& [job, n] :
         e2e::job_lines(slurp(dir_ / ("w" + std::to_string(w) + ".log")), "): done"))
      written[job] += n;
  }
  const std::vector<fleet::Job> jobs = queue()->jobs();
  ASSERT_EQ(jobs.size(), 12u);
  std::set<std::string> machines;
  for (const fleet::Job& j : jobs) {
    EXPECT_EQ(j.state, fleet::JobState::done) << "job " << j.id;
    EXPECT_EQ(j.moves_done, j.moves_total) << "job " << j.id;
    EXPECT_EQ(written[j.id], 1) << "job " << j.id << " written " << written[j.id] << " times";
    machines.insert(j.machine);
  }
  EXPECT_GE(machines.size(), 2u) << "the letters should spread over the machines";
}

TEST_F(WorkerCli, AKilledWorkersLetterStaysWithItsMachineAndIsContinuedOnceConfirmed) {
  add_letters(4, kLong);
  const pid_t slow = start_worker("vm-a", 20, (dir_ / "a.log").string());
  // Kill it once it is writing its first letter.
  int64_t victim = 0;
  for (int i = 0; i < 600 && !victim; ++i) {
    for (const fleet::Job& j : queue()->jobs())
      if (j.state == fleet::JobState::writing && j.moves_done > 0) victim = j.id;
    if (!victim) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  ASSERT_NE(victim, 0) << slurp(dir_ / "a.log");
  ::kill(slow, SIGKILL);
  wait_for(slow);

  std::string out;
  ASSERT_EQ(run("queue reap --timeout 0" + q(), &out), 0) << out;
  EXPECT_EQ(queue()->job(victim).state, fleet::JobState::needs_attention);
  EXPECT_EQ(queue()->job(victim).machine, "vm-a");

  // Another machine takes the rest, never the interrupted letter.
  EXPECT_EQ(wait_for(start_worker("vm-b", 400, (dir_ / "b.log").string())), 0);
  for (const fleet::Job& j : queue()->jobs()) {
    if (j.id == victim) continue;
    EXPECT_EQ(j.state, fleet::JobState::done) << "job " << j.id;
    EXPECT_EQ(j.machine, "vm-b");
  }
  EXPECT_EQ(queue()->job(victim).state, fleet::JobState::needs_attention);

  // Confirmed, its own machine continues it from the journal, from where it stopped.
  const int64_t stopped_at = queue()->job(victim).moves_done;
  ASSERT_EQ(run("queue confirm " + std::to_string(victim) + q(), &out), 0) << out;
  EXPECT_EQ(wait_for(start_worker("vm-a", 400, (dir_ / "a2.log").string())), 0)
      << slurp(dir_ / "a2.log");
  const fleet::Job done = queue()->job(victim);
  EXPECT_EQ(done.state, fleet::JobState::done);
  EXPECT_EQ(done.machine, "vm-a");
  EXPECT_THAT(slurp(dir_ / "a2.log"), HasSubstr("continuing from move"));
  EXPECT_GT(stopped_at, 0);
}

TEST_F(WorkerCli, ADocumentItCannotWriteFailsAloneAndNothingMoves) {
  const std::string docs = file("docs.json", R"([{"format": "envelope-moon", "text": "x"},
                                                  {"text": "fine", "engine": "font"}])");
  std::string out;
  ASSERT_EQ(run("queue add --documents " + docs + q(), &out), 0) << out;
  EXPECT_EQ(wait_for(start_worker("vm", 400, (dir_ / "w.log").string())), 1);
  const std::vector<fleet::Job> jobs = queue()->jobs();
  ASSERT_EQ(jobs.size(), 2u);
  int failed = 0;
  for (const fleet::Job& j : jobs) {
    if (j.state == fleet::JobState::failed) {
      ++failed;
      EXPECT_THAT(j.error, HasSubstr("envelope-moon"));
      EXPECT_EQ(j.moves_done, 0);
    }
  }
  EXPECT_EQ(failed, 1) << slurp(dir_ / "w.log");
}

}  // namespace
