// The HTTP API against a running server on a free port, with the virtual machine at a high
// speed-up: the machine operations, the job lifecycle in the store, and the security checks.
#include <gtest/gtest.h>
#include <httplib.h>
#include <unistd.h>

#include <chrono>
#include <nlohmann/json.hpp>
#include <thread>

#include "api_calls.h"
#include "server/server.h"
#include "server/store.h"

namespace {

using nlohmann::json;

class ApiTest : public ::testing::Test, protected server::test::ApiCalls {
 protected:
  static void SetUpTestSuite() {
    server::ServerOptions o = server::test::suite_options();
    o.max_text_chars = 200;
    o.max_body_bytes = 64 * 1024;
    server_ = std::make_unique<server::test::TestServer>("api-test", o);
  }
  static void TearDownTestSuite() { server_.reset(); }

  int api_port() const override { return server_->port(); }

  inline static std::unique_ptr<server::test::TestServer> server_;
};

TEST_F(ApiTest, StatusSaysTheVirtualMachineIsConnected) {
  json s = get("/api/status");
  EXPECT_TRUE(s["connected"].get<bool>()) << s.dump();
  EXPECT_EQ(s["link"], "virtual machine");
  EXPECT_TRUE(s.contains("position"));
}

TEST_F(ApiTest, EnginesListTheDefault) {
  json e = get("/api/engines");
  ASSERT_TRUE(e["engines"].is_array());
  EXPECT_FALSE(e["engines"].empty());
  const std::string def = e["default"];
  EXPECT_NE(std::find(e["engines"].begin(), e["engines"].end(), def), e["engines"].end());
}

TEST_F(ApiTest, StylesListTheStoredSamples) {
  {
    server::Store store(server_->database());
    store.add_sample("mine", "hello", "{}");
  }
  json s = get("/api/styles");
  ASSERT_EQ(s["styles"].size(), 1u) << s.dump();
  EXPECT_EQ(s["styles"][0]["style"], "mine");
  EXPECT_EQ(s["styles"][0]["samples"], 1);
}

TEST_F(ApiTest, PreviewReturnsAnSvgPageWithCounts) {
  json p = post("/api/preview", {{"text", "Hello\nworld"}});
  ASSERT_EQ(p["pages"].size(), 1u);
  const std::string svg = p["pages"][0]["svg"];
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  EXPECT_EQ(p["lines"], 2);
  EXPECT_GT(p["moves"].get<int>(), 20);
  EXPECT_GT(p["pen_down_mm"].get<double>(), 10);
  EXPECT_GT(p["estimate_s"].get<double>(), 0);
}

TEST_F(ApiTest, PreviewsAreShapedAsTheCommandLineDoesAndRepeatable) {
  const json body = {{"text", "Hello\nworld"}, {"engine", "font"}};
  json shaped = post("/api/preview", body);
  json again = post("/api/preview", body);  // remembered: the same ink, the same moves
  EXPECT_EQ(again["pages"][0]["svg"], shaped["pages"][0]["svg"]);
  json raw = body;
  raw["shaping"] = false;
  json unshaped = post("/api/preview", raw);
  // Simplified to the machine's resolution: fewer moves for the same handwriting.
  EXPECT_LT(shaped["moves"].get<int>(), unshaped["moves"].get<int>());
  EXPECT_NEAR(shaped["pen_down_mm"].get<double>(), unshaped["pen_down_mm"].get<double>(), 1.0);
  raw["shaping"] = "no";
  EXPECT_EQ(post("/api/preview", raw, 400)["error"], "'shaping' must be true or false");
}

TEST_F(ApiTest, HomeThenJogMovesThePen) {
  json s = home();
  ASSERT_TRUE(s["homed"].get<bool>()) << s.dump();
  const double x0 = s["position"]["x"];
  post("/api/jog", {{"x", 5.0}, {"y", 2.0}});
  s = wait_idle();
  EXPECT_NEAR(s["position"]["x"].get<double>(), x0 + 5.0, 0.05);
  EXPECT_NEAR(s["position"]["y"].get<double>(), 2.0, 0.05);
}

TEST_F(ApiTest, WriteReachesEveryMoveAndTheStoreSaysDone) {
  home();
  json w = post("/api/write", {{"text", "hi"}, {"size", 2.0}});
  ASSERT_TRUE(w.contains("job_id")) << w.dump();
  const int64_t id = w["job_id"];
  json s = wait_idle();
  EXPECT_EQ(s["job"]["state"], "done") << s.dump();
  EXPECT_EQ(s["job"]["moves_done"], s["job"]["moves_total"]);
  server::Store store(server_->database());
  auto rec = store.job(id);
  ASSERT_TRUE(rec);
  EXPECT_EQ(rec->state, "done");
  EXPECT_EQ(rec->moves_done, rec->moves_total);
  EXPECT_GT(rec->moves_total, 0);
}

TEST_F(ApiTest, PauseResumeThenStopLeavesThePenUp) {
  home();
  json w = post("/api/write", {{"text", "a longer line of text to pause"}, {"size", 4.0}});
  ASSERT_TRUE(w.contains("job_id")) << w.dump();
  EXPECT_EQ(post("/api/job/pause", json::object())["state"], "paused");
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  EXPECT_EQ(get("/api/status")["job"]["state"], "paused");
  EXPECT_EQ(post("/api/job/resume", json::object())["state"], "running");
  post("/api/job/stop", json::object());
  json s = wait_idle();
  EXPECT_EQ(s["job"]["state"], "stopped") << s.dump();
  EXPECT_LT(s["job"]["moves_done"].get<int>(), s["job"]["moves_total"].get<int>());
  // Pen up: Z at or above the profile's travel height (8 mm by default), nowhere near the paper.
  EXPECT_LE(s["position"]["z"].get<double>(), 8.01) << s.dump();
  post("/api/job/stop", json::object(), 409);  // nothing left to stop
}

TEST_F(ApiTest, CalibrateFitsTouchPointsAndSaves) {
  json pts = json::array();
  for (double x : {5.0, 30.0, 60.0, 90.0})
    for (double y : {5.0, 50.0, 90.0}) pts.push_back({{"x", x}, {"y", y}, {"z", 10.0 + 0.01 * x}});
  json fit = post("/api/calibrate/fit", {{"points", pts}});
  ASSERT_TRUE(fit.contains("contact_z_mm")) << fit.dump();
  EXPECT_LT(fit["rms_residual_mm"].get<double>(), 0.2);
  json saved = post("/api/calibrate/save", fit);
  EXPECT_TRUE(saved["saved"].get<bool>());
  EXPECT_NEAR(saved["profile"]["pen"]["contact_z_mm"].get<double>(),
              fit["contact_z_mm"].get<double>(), 1e-6);
  post("/api/calibrate/fit", {{"points", json::array()}}, 400);
}

TEST_F(ApiTest, ForeignOriginIsRefused) {
  httplib::Headers h{{"Origin", "http://evil.example"}};
  auto r = client().Post("/api/home", h, "{}", "application/json");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 403);
  EXPECT_TRUE(json::parse(r->body).contains("error"));
}

TEST_F(ApiTest, WrongHostIsRefused) {
  httplib::Headers h{{"Host", "attacker.example:80"}};
  auto r = client().Get("/api/status", h);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 403);
}

TEST_F(ApiTest, OversizedBodyIsRefused) {
  json big = {{"text", std::string(100 * 1024, 'a')}};
  auto r = client().Post("/api/preview", big.dump(), "application/json");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 413);
}

TEST_F(ApiTest, TextOverTheLimitIsRefused) {
  json r = post("/api/preview", {{"text", std::string(201, 'a')}}, 413);
  EXPECT_TRUE(r.contains("error"));
}

TEST_F(ApiTest, PathsOutsideTheUiFolderAreRefused) {
  for (const char* p : {"/../CMakeLists.txt", "/%2e%2e/CMakeLists.txt", "/..%2fREADME.md"}) {
    auto r = client().Get(p);
    ASSERT_TRUE(r) << p;
    EXPECT_EQ(r->status, 404) << p;
  }
  auto r = client().Get("/index.html");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 200);
}

TEST_F(ApiTest, MalformedJsonIsA400WithAJsonError) {
  auto r = client().Post("/api/preview", "{\"text\": ", "application/json");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 400);
  EXPECT_TRUE(json::parse(r->body).contains("error"));
  json bad = post("/api/preview", {{"text", "x"}, {"size", "big"}}, 400);
  EXPECT_TRUE(bad.contains("error"));
}

}  // namespace
