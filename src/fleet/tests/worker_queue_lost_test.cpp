// The worker when its queue cannot be reached (a PostgreSQL server restarting): it takes no new
// job until the queue answers, and a letter it is writing stops with the pen lifted and goes on
// from its journal once the queue is back, so that the letter is written once, to the end.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <functional>
#include <thread>

#include "fleet/queue.h"
#include "fleet/worker.h"
#include "journal/journal.h"
#include "pipeline/run.h"
#include "vm/in_process_transport.h"

namespace fleet {
namespace {

namespace link = penscript::link;
using ::testing::Contains;
using ::testing::HasSubstr;

// A real SQLite queue that goes away on cue: from the `down_from`-th call on, `down_for` calls
// fail as a server that is down fails them.
class FlakyQueue : public Queue {
 public:
  explicit FlakyQueue(std::unique_ptr<Queue> q) : q_(std::move(q)) {}
  int calls = 0, down_from = -1, down_for = 0, failed = 0;
  // Calls by name, while the queue was up.
  std::vector<std::string> answered;

  std::vector<int64_t> add_batch(const std::vector<NewJob>& j) override { return q_->add_batch(j); }
  std::optional<Job> claim(const std::string& m) override {
    gate("claim");
    return q_->claim(m);
  }
  void start(int64_t id, const std::string& m) override {
    gate("start");
    q_->start(id, m);
  }
  std::function<void()> on_progress;  // runs before each progress report is answered

  bool progress(int64_t id, const std::string& m, int64_t d, int64_t t,
                const std::string& r) override {
    if (on_progress) on_progress();
    gate("progress");
    return q_->progress(id, m, d, t, r);
  }
  void finish(int64_t id, const std::string& m) override {
    gate("finish");
    q_->finish(id, m);
  }
  void fail(int64_t id, const std::string& m, const std::string& e) override {
    gate("fail");
    q_->fail(id, m, e);
  }
  void needs_attention(int64_t id, const std::string& m, const std::string& r,
                       const std::string& e) override {
    gate("needs_attention");
    q_->needs_attention(id, m, r, e);
  }
  void confirm(int64_t id) override { q_->confirm(id); }
  void cancel(int64_t id) override { q_->cancel(id); }
  void requeue(int64_t id) override { q_->requeue(id); }
  void pause(const std::string& m) override { q_->pause(m); }
  void unpause(const std::string& m) override { q_->unpause(m); }
  MachineState heartbeat(const std::string& m) override {
    gate("heartbeat");
    return q_->heartbeat(m);
  }
  Reaped reap(int64_t t) override {
    gate("reap");
    return q_->reap(t);
  }
  Job job(int64_t id) override {
    gate("job");
    return q_->job(id);
  }
  std::vector<Job> jobs() override { return q_->jobs(); }
  std::vector<Machine> machines() override { return q_->machines(); }
  int64_t now_ms() override { return q_->now_ms(); }

 private:
  void gate(const std::string& what) {
    if (down_from >= 0 && calls++ >= down_from && failed < down_for) {
      ++failed;
      throw QueueUnreachable("queue: cannot reach the PostgreSQL server (test)");
    }
    answered.push_back(what);
  }
  std::unique_ptr<Queue> q_;
};

class WorkerQueueLost : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    dir_ = std::filesystem::path(FLEET_TEST_TMP) / (name + "-" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
    queue_ = std::make_unique<FlakyQueue>(open_queue("sqlite:" + (dir_ / "q.db").string()));
    options_.machine = "vm";
    options_.until_empty = true;
    options_.poll_s = 0.05;
    options_.heartbeat_s = 0;  // a report after every move, so that the loss lands mid-letter
    options_.offline_after_s = 0;
    options_.speed = 1e6;  // the in-process machine never waits for the wall clock
    options_.stop_for_sheets = false;
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  WorkerSummary run() {
    const machine::Profile profile = machine::default_profile();
    vm::VmOptions vo;
    vo.profile = profile;
    vm::InProcessTransport transport(vo);
    link::Streamer streamer(transport, pipeline::stream_options(profile));
    pipeline::connect_machine(streamer, profile);
    journal::Journal journal((dir_ / "journal.db").string());
    return run_worker(*queue_, streamer, profile, journal, options_,
                      [this](const std::string& line) { log_.push_back(line); });
  }
  std::string log() const {
    std::string all;
    for (const std::string& l : log_) all += l + "\n";
    return all;
  }

  std::filesystem::path dir_;
  std::unique_ptr<FlakyQueue> queue_;
  WorkerOptions options_;
  std::vector<std::string> log_;
};

const char* const kLetter = R"({"text": "Hi Ada", "engine": "font"})";

TEST_F(WorkerQueueLost, BetweenJobsItWaitsForTheQueueAndTakesTheJobOnceItAnswers) {
  queue_->add_batch({{"a", kLetter, 1}});
  queue_->down_from = 0;  // down from the first claim, for three tries
  queue_->down_for = 3;
  const WorkerSummary s = run();
  EXPECT_EQ(s.done, 1) << log();
  EXPECT_EQ(queue_->failed, 3);
  EXPECT_EQ(queue_->jobs().at(0).state, JobState::done);
  EXPECT_THAT(log(), HasSubstr("the queue cannot be reached; waiting for it"));
  EXPECT_THAT(log(), HasSubstr("the queue answers again"));
}

TEST_F(WorkerQueueLost, MidLetterItStopsPenLiftedAndContinuesFromItsJournalOnceItAnswers) {
  queue_->add_batch({{"a", kLetter, 1}, {"b", kLetter, 2}});
  // The claim, start and first progress reports get through; then the queue is gone for a while.
  queue_->down_from = 8;
  queue_->down_for = 4;
  const WorkerSummary s = run();
  EXPECT_EQ(s.done, 2) << log();
  EXPECT_EQ(s.need_attention, 0);
  EXPECT_EQ(queue_->failed, 4);
  for (const Job& j : queue_->jobs()) {
    EXPECT_EQ(j.state, JobState::done) << j.id;
    EXPECT_EQ(j.moves_done, j.moves_total) << j.id;
  }
  EXPECT_THAT(log(), HasSubstr("stopped with the pen lifted until the queue answers"));
  EXPECT_THAT(log(), HasSubstr("continuing from move"));
  // The first letter was continued, never started again: one "writing" line for each job.
  int writing = 0;
  for (const std::string& l : log_) writing += l.find(": writing ") != std::string::npos;
  EXPECT_EQ(writing, 2) << log();
  // No new job was claimed while the first was stopped.
  EXPECT_EQ(std::count(queue_->answered.begin(), queue_->answered.end(), "claim"), 3);
}

// A queue server slow to answer (a PostgreSQL host gone from the network waits out its connect
// timeout) does not hold up the moves, which would leave the pen resting on the paper: the letter
// is written to its last move while the first report from the writing still waits for its answer.
TEST_F(WorkerQueueLost, ASlowQueueDoesNotHoldUpTheMoves) {
  queue_->add_batch({{"a", kLetter, 1}});
  options_.home_check = false;
  bool written_while_waiting = false, waited = false;
  int reports = 0;
  queue_->on_progress = [&] {
    // The first report is the job's start, before any move; the second comes from the writing.
    if (++reports != 2) return;
    waited = true;
    journal::Journal journal((dir_ / "journal.db").string());
    for (int i = 0; i < 400 && !written_while_waiting; ++i) {
      const std::vector<journal::JobEntry> last = journal.recent(1);
      written_while_waiting = !last.empty() && last[0].moves_total() > 0 &&
                              last[0].moves_done() == last[0].moves_total();
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
  };
  const WorkerSummary s = run();
  EXPECT_TRUE(waited);
  EXPECT_TRUE(written_while_waiting) << "the moves waited for the queue's answer";
  EXPECT_EQ(s.done, 1) << log();
  EXPECT_EQ(queue_->jobs().at(0).state, JobState::done);
  EXPECT_EQ(queue_->jobs().at(0).moves_done, queue_->jobs().at(0).moves_total);
}

}  // namespace
}  // namespace fleet
