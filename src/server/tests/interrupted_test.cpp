// A server that starts on a database with a job left running (the server died mid-job): the job is
// marked interrupted, the Write page is offered it, and resuming it homes and completes it from the
// journal; a job built for another machine profile is refused, and can be discarded.
#include <gtest/gtest.h>
#include <httplib.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <thread>

#include "api_calls.h"
#include "journal/journal.h"
#include "machine/transform.h"
#include "server/server.h"
#include "server/store.h"

namespace {

using nlohmann::json;

machine::Job small_page() {
  ink::Ink page;
  page.strokes = {{{10, 20, 0}, {14, 21, 0}, {15, 26, 0}},
                  {{30, 30, 0}, {34, 31, 0}},
                  {{40, 20, 0}, {41, 28, 0}}};
  return machine::Transform(machine::default_profile()).build_job(page);
}

class Interrupted : public ::testing::Test, protected server::test::ApiCalls {
 protected:
  void SetUp() override {
    db_ = (std::filesystem::temp_directory_path() /
           ("penscript-interrupted-" + std::to_string(::getpid()) + ".db"))
              .string();
    for (const char* ext : {"", "-wal", "-shm"}) std::filesystem::remove(db_ + ext);
  }
  void TearDown() override {
    server_.reset();
    for (const char* ext : {"", "-wal", "-shm"}) std::filesystem::remove(db_ + ext);
  }
  void start() {
    server::ServerOptions o;
    o.port = 0;
    o.token = server::test::kToken;
    o.vm_speed = 400;
    o.database = db_;
    server_ = std::make_unique<server::Server>(o);
    port_ = server_->start();
  }
  int api_port() const override { return port_; }

  std::string db_;
  std::unique_ptr<server::Server> server_;
  int port_ = 0;
};

TEST_F(Interrupted, AJobLeftRunningIsOfferedAndResumedToTheEnd) {
  const machine::Job page = small_page();
  int64_t other = 0, left = 0, record = 0;
  {
    // What a server that died mid-job leaves behind: its store row and journal job "running".
    server::Store store(db_);
    journal::Journal j(db_);
    other = j.begin(R"({"text":"for another machine"})", R"({"name":"another machine"})", {page});
    j.set_state(other, journal::kStopped, "stopped by the user");
    record = store.add_job(R"({"text":"abc"})", static_cast<int64_t>(page.moves.size()));
    store.update_job(record, "running", 7);
    left = j.begin(json{{"text", "abc"}, {"store_job", record}}.dump(),
                   machine::profile_to_json(machine::default_profile()), {page});
    j.save_progress(left, 0, {page.moves.size(), 9, 8, 7});
  }
  start();
  json s = wait_idle();
  ASSERT_TRUE(s["interrupted"].is_object()) << s.dump();
  EXPECT_EQ(s["interrupted"]["id"], left);
  EXPECT_EQ(s["interrupted"]["state"], "interrupted");
  EXPECT_EQ(s["interrupted"]["moves_done"], 7);
  EXPECT_EQ(s["interrupted"]["text"], "abc");
  EXPECT_EQ(s["interrupted"]["refusal"], "");
  const json jobs = get("/api/jobs");
  ASSERT_FALSE(jobs["jobs"].empty());
  EXPECT_EQ(jobs["jobs"][0]["id"], record);
  EXPECT_EQ(jobs["jobs"][0]["state"], "interrupted");

  const json r = post("/api/interrupted/resume", {{"id", left}}, 200);
  EXPECT_EQ(r["job_id"], record);
  s = wait_idle();
  EXPECT_EQ(s["job"]["state"], "done") << s.dump();
  EXPECT_EQ(s["job"]["moves_done"], page.moves.size());
  EXPECT_TRUE(s["homed"].get<bool>()) << "the resume homes first";
  {
    journal::Journal j(db_);
    EXPECT_EQ(j.job(left)->state, journal::kDone);
    EXPECT_EQ(j.job(left)->moves_done(), page.moves.size());
  }
  EXPECT_EQ(get("/api/jobs")["jobs"][0]["state"], "done");
  post("/api/interrupted/resume", {{"id", left}}, 409);  // finished: nothing to resume

  // Next on offer: the job for another profile, which cannot be resumed, only discarded.
  s = get("/api/status");
  ASSERT_TRUE(s["interrupted"].is_object()) << s.dump();
  EXPECT_EQ(s["interrupted"]["id"], other);
  EXPECT_NE(s["interrupted"]["refusal"].get<std::string>().find("profile changed"),
            std::string::npos);
  const json refused = post("/api/interrupted/resume", {{"id", other}}, 409);
  EXPECT_NE(refused["error"].get<std::string>().find("profile changed"), std::string::npos);
  post("/api/interrupted/discard", {{"id", other}}, 200);
  EXPECT_TRUE(get("/api/status")["interrupted"].is_null());
  post("/api/interrupted/resume", {{"id", 12345}}, 404);
}

}  // namespace
