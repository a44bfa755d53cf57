// The Queue page's API (queue_api.h) against a running server on its own SQLite queue: the list,
// a merge added whole or not at all, a person's decisions on jobs and machines, the ids and names
// it refuses, and the request checks every other route has.
#include <gtest/gtest.h>
#include <httplib.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "api_calls.h"
#include "fleet/queue.h"
#include "server/server.h"

namespace {

using nlohmann::json;

const char* const kCard = "Dear {{first}},\nthank you.\n";

class QueueApiTest : public ::testing::Test, protected server::test::ApiCalls {
 protected:
  static void SetUpTestSuite() {
    queue_path_ = "/tmp/penscript-queue-api-test-" + std::to_string(getpid()) + "-queue.db";
    std::remove(queue_path_.c_str());
    server::ServerOptions o = server::test::suite_options();
    o.queue_url = "sqlite:" + queue_path_;
    server_ = std::make_unique<server::test::TestServer>("queue-api-test", o);
  }
  static void TearDownTestSuite() {
    server_.reset();
    std::remove(queue_path_.c_str());
  }

  static std::unique_ptr<fleet::Queue> queue() {
    return fleet::open_queue("sqlite:" + queue_path_);
  }

  int api_port() const override { return server_->port(); }
  json merge_body(const std::string& csv) {
    return {{"template", kCard},   {"csv", csv},       {"csv_name", "guests.csv"},
            {"format", "card-a6"}, {"engine", "font"}, {"seed", 7}};
  }
  std::vector<int64_t> add_merge(const std::string& csv) {
    const json r = post("/api/queue/merge", merge_body(csv));
    return r.is_object() && r.contains("ids") ? r["ids"].get<std::vector<int64_t>>()
                                              : std::vector<int64_t>{};
  }
  static json job_in(const json& list, int64_t id) {
    for (const json& j : list["jobs"])
      if (j["id"] == id) return j;
    return nullptr;
  }

  inline static std::unique_ptr<server::test::TestServer> server_;
  inline static std::string queue_path_;
};

TEST_F(QueueApiTest, ListHasJobsMachinesAndTheMergeFormats) {
  const json l = get("/api/queue");
  ASSERT_TRUE(l["jobs"].is_array()) << l.dump();
  ASSERT_TRUE(l["machines"].is_array());
  bool envelope = false;
  for (const json& f : l["formats"]) envelope = envelope || f["name"] == "envelope-c6";
  EXPECT_TRUE(envelope) << l["formats"].dump();
}

TEST_F(QueueApiTest, AMergeAddsOneWaitingJobPerRowEachWithItsOwnSeed) {
  const std::vector<int64_t> ids = add_merge("first\nAda\nAlan\nGrace\n");
  ASSERT_EQ(ids.size(), 3u);
  const json l = get("/api/queue");
  std::set<int64_t> seeds;
  for (int64_t id : ids) {
    const json j = job_in(l, id);
    ASSERT_TRUE(j.is_object()) << id;
    EXPECT_EQ(j["state"], "waiting");
    seeds.insert(j["seed"].get<int64_t>());
  }
  EXPECT_EQ(seeds.size(), 3u);
  EXPECT_NE(job_in(l, ids[1])["title"].get<std::string>().find("Dear Alan"), std::string::npos);
  const json doc = json::parse(queue()->job(ids[0]).document);
  EXPECT_EQ(doc["format"], "card-a6");
  EXPECT_EQ(doc["engine"], "font");
}

TEST_F(QueueApiTest, AMergeWithOneBadRowAddsNothingAndNamesTheRow) {
  const size_t before = queue()->jobs().size();
  const json r = post("/api/queue/merge", merge_body("first\nAda\n\"\"\nGrace\n"), 400);
  const std::string error = r.value("error", "");
  EXPECT_NE(error.find("line 3, column 'first'"), std::string::npos) << r.dump();
  ASSERT_TRUE(r["problems"].is_array());
  EXPECT_EQ(r["total"], 1);
  EXPECT_EQ(queue()->jobs().size(), before);

  const json broken = post("/api/queue/merge", merge_body("first\nAda\n\"Alan\n"), 400);
  EXPECT_NE(broken.value("error", "").find("guests.csv"), std::string::npos) << broken.dump();
  EXPECT_EQ(queue()->jobs().size(), before);
}

TEST_F(QueueApiTest, AMergeRefusesBadFieldsAndTooMuchData) {
  json b = merge_body("first\nAda\n");
  b["format"] = "napkin";
  EXPECT_NE(post("/api/queue/merge", b, 400)["error"].get<std::string>().find("'format'"),
            std::string::npos);
  b = merge_body("first\nAda\n");
  b["style"] = "../../etc/passwd";
  post("/api/queue/merge", b, 400);
  b = merge_body("first\nAda\n");
  b["seed"] = 1.5;
  post("/api/queue/merge", b, 400);
  b = merge_body("first\n" + std::string(600 * 1024, 'a') + "\n");
  post("/api/queue/merge", b, 413);
}

TEST_F(QueueApiTest, CancelAndRequeueChangeTheJobsState) {
  const std::vector<int64_t> ids = add_merge("first\nAda\n");
  ASSERT_EQ(ids.size(), 1u);
  const std::string job = "/api/queue/jobs/" + std::to_string(ids[0]);
  EXPECT_EQ(post(job + "/cancel", json::object())["state"], "cancelled");
  EXPECT_EQ(job_in(get("/api/queue"), ids[0])["state"], "cancelled");
  EXPECT_EQ(post(job + "/requeue", json::object())["state"], "waiting");
  EXPECT_EQ(queue()->job(ids[0]).state, fleet::JobState::waiting);
  // A waiting job does not need confirming: refused, with the queue's reason.
  const json r = post(job + "/confirm", json::object(), 409);
  EXPECT_NE(r["error"].get<std::string>().find("waiting"), std::string::npos) << r.dump();
}

TEST_F(QueueApiTest, UnknownAndHugeIdsAreNotFoundNeverAnInternalError) {
  EXPECT_EQ(post("/api/queue/jobs/987654/cancel", json::object(), 404)["error"], "no job 987654");
  post("/api/queue/jobs/9999999999999999999999999/requeue", json::object(), 404);
  post("/api/queue/jobs/999999999999999999/confirm", json::object(), 404);  // 18 digits
  post("/api/queue/jobs/-1/cancel", json::object(), 404);
  post("/api/queue/jobs/1/explode", json::object(), 404);
}

TEST_F(QueueApiTest, PauseShowsInTheListAndUnpauseUndoesIt) {
  queue()->heartbeat("vm-pause");
  EXPECT_EQ(post("/api/queue/machines/vm-pause/pause", json::object())["state"], "paused");
  bool paused = false;
  const json list = get("/api/queue");
  for (const json& m : list["machines"])
    paused = paused || (m["name"] == "vm-pause" && m["state"] == "paused");
  EXPECT_TRUE(paused);
  EXPECT_EQ(queue()->heartbeat("vm-pause"), fleet::MachineState::paused);
  EXPECT_EQ(post("/api/queue/machines/vm-pause/unpause", json::object())["state"], "idle");
  // A name with a colon, as a worker's default HOST:PORT, sent percent-encoded.
  queue()->heartbeat("desk:ttyACM0");
  EXPECT_EQ(post("/api/queue/machines/desk%3AttyACM0/pause", json::object())["state"], "paused");

  const json r = post("/api/queue/machines/nobody/pause", json::object(), 404);
  EXPECT_NE(r["error"].get<std::string>().find("no machine nobody"), std::string::npos);
  post("/api/queue/machines/" + std::string(120, 'm') + "/pause", json::object(), 400);
  post("/api/queue/machines/bad%01name/pause", json::object(), 400);
}

TEST_F(QueueApiTest, CrossOriginAndTokenlessRequestsAreRefusedAndAddNothing) {
  const size_t before = queue()->jobs().size();
  const std::string body = merge_body("first\nAda\n").dump();
  httplib::Client evil("127.0.0.1", server_->port());
  server::test::authorize(evil);
  auto r =
      evil.Post("/api/queue/merge", {{"Origin", "http://evil.example"}}, body, "application/json");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 403);
  httplib::Client anonymous("127.0.0.1", server_->port());
  r = anonymous.Post("/api/queue/merge", body, "application/json");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 401);
  r = anonymous.Get("/api/queue");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 401);
  queue()->heartbeat("vm-guarded");
  r = anonymous.Post("/api/queue/machines/vm-guarded/pause", "{}", "application/json");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 401);
  EXPECT_EQ(queue()->jobs().size(), before);
  EXPECT_EQ(queue()->heartbeat("vm-guarded"), fleet::MachineState::idle);
}

// A queue that cannot be opened (here a file that is not a database) is an error on the Queue's
// routes only.
TEST(QueueApiUnopened, TheQueueRoutesSayWhyAndTheRestStillWorks) {
  const std::string base = "/tmp/penscript-queue-api-unopened-" + std::to_string(getpid());
  const std::string db = base + ".db", broken = base + "-queue.db";
  std::ofstream(broken) << "this is not an SQLite database, and much longer than its header......"
                           "..............................................................\n";
  server::ServerOptions o;
  o.port = 0;
  o.token = server::test::kToken;
  o.vm_speed = 400;
  o.database = db;
  o.queue_url = "sqlite:" + broken;
  server::Server srv(o);
  const int port = srv.start();
  httplib::Client c("127.0.0.1", port);
  server::test::authorize(c);
  auto r = c.Get("/api/queue");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 503);
  EXPECT_NE(r->body.find("the queue cannot be opened"), std::string::npos) << r->body;
  r = c.Post("/api/queue/jobs/1/cancel", "{}", "application/json");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 503);
  r = c.Get("/api/status");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 200);
  srv.stop();
  std::remove(db.c_str());
  std::remove(broken.c_str());
}

}  // namespace
