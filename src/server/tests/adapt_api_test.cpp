// Post-training from the Styles page through the API, on a tiny network (seconds, also under the
// sanitizers): lines captured and stored, adapted with progress on /api/events, the style file
// loaded by the network and written with; one run at a time (409); cancel keeps the best so far,
// or nothing and whatever file was there; too few lines and unreadable lines refused. The server
// runs on a data folder of its own (PENSCRIPT_DATA) whose models/handwriting.psrnn is the tiny
// network, so the style files go to its models/styles/ and the shipped model is never trained.
#include <gtest/gtest.h>
#include <httplib.h>
#include <unistd.h>

#include <cmath>
#include <condition_variable>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <future>
#include <mutex>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "api_calls.h"
#include "server/server.h"
#include "synth/rnn/model_file.h"
#include "synth/rnn/rnn_engine.h"
#include "synth/rnn/style_file.h"
#include "synth/rnn/trainer.h"

namespace {

using nlohmann::json;
namespace fs = std::filesystem;

using server::test::strokes_for;

// A random network that knows " abc", as in src/synth/rnn/tests/adapt_test.cpp, with a
// fast-moving attention so that it finishes its lines when it writes; with `points_per_second`,
// one trained on lines sampled in time at that rate.
void write_tiny_model(const std::string& path, double points_per_second = 0) {
  synth::rnn::ModelInfo info;
  info.sizes = {12, 2, 2, 3};
  info.alphabet = " abc";
  info.norm.mean = {0.3f, 0.0f};
  info.norm.std = {0.4f, 0.4f};
  synth::rnn::ModelFile file = synth::rnn::initial_model(info, 3);
  for (int j = 0; j < 2; ++j) file.tensors.at("p/win_b").data[size_t(4 + j)] = -1.0f;
  if (points_per_second > 0) file.header["points_per_second"] = points_per_second;
  synth::rnn::save_model_file(file, path);
}

std::string file_bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The "adapt" events of one style from /api/events, from before a run starts to its end.
class AdaptEvents {
 public:
  AdaptEvents(int port, std::string style) : style_(std::move(style)) {
    std::promise<void> subscribed;
    std::future<void> ready = subscribed.get_future();
    thread_ = std::thread([this, port, p = std::move(subscribed)]() mutable {
      httplib::Client c("127.0.0.1", port);
      server::test::authorize(c);
      c.set_read_timeout(300, 0);
      std::string buffer;
      bool told = false;
      auto tell = [&] {
        if (!told) p.set_value();
        told = true;
      };
      // The server subscribes before it sends the headers: once they are here, no event is missed.
      c.Get(
          "/api/events", httplib::Headers{},
          [&](const httplib::Response&) {
            tell();
            return true;
          },
          [&](const char* data, size_t n) {
            buffer.append(data, n);
            for (size_t end; (end = buffer.find("\n\n")) != std::string::npos;) {
              const std::string block = buffer.substr(0, end);
              buffer.erase(0, end + 2);
              if (block.find("event: adapt\n") == std::string::npos) continue;
              json e = json::parse(block.substr(block.find("data: ") + 6));
              if (e["style"] != style_) continue;
              std::lock_guard<std::mutex> lock(mu_);
              events_.push_back(e);
              if (e["state"] != "running") finished_ = true;
              changed_.notify_all();
              if (finished_) return false;
            }
            return true;
          });
      tell();  // the request failed: the waits below then fail instead of hanging
      std::lock_guard<std::mutex> lock(mu_);
      finished_ = true;
      changed_.notify_all();
    });
    ready.wait();
  }
  ~AdaptEvents() { thread_.join(); }

  // Waits for an event `pred` holds for (true), or for the run's end (false if none did).
  bool wait_for(const std::function<bool(const json&)>& pred) {
    std::unique_lock<std::mutex> lock(mu_);
    size_t seen = 0;
    for (;;) {
      for (; seen < events_.size(); ++seen)
        if (pred(events_[seen])) return true;
      if (finished_) return false;
      changed_.wait(lock);
    }
  }
  // Every event, once the run has ended.
  std::vector<json> all() {
    wait_for([](const json&) { return false; });
    std::lock_guard<std::mutex> lock(mu_);
    return events_;
  }
  json last() { return all().back(); }

 private:
  std::string style_;
  std::mutex mu_;
  std::condition_variable changed_;
  std::vector<json> events_;
  bool finished_ = false;
  std::thread thread_;
};

class AdaptApiTest : public ::testing::Test, protected server::test::ApiCalls {
 protected:
  static void SetUpTestSuite() {
    data_ = fs::temp_directory_path() / ("penscript-adapt-api-" + std::to_string(getpid()));
    fs::remove_all(data_);
    fs::create_directories(data_ / "models");
    for (const char* shipped : {"profiles", "data", "web"})
      fs::create_directory_symlink(fs::path(PENSCRIPT_SOURCE_DIR) / shipped, data_ / shipped);
    write_tiny_model(model_file().string());
    setenv("PENSCRIPT_DATA", data_.c_str(), 1);
    server::ServerOptions o;
    o.port = 0;
    o.token = server::test::kToken;
    o.vm_speed = 400;
    o.database = (data_ / "test.db").string();
    server_ = new server::Server(o);
    port_ = server_->start();
  }
  static void TearDownTestSuite() {
    delete server_;
    unsetenv("PENSCRIPT_DATA");
    fs::remove_all(data_);
  }

  int api_port() const override { return port_; }

  json adapt(const std::string& style, const json& body, int expect = 200) {
    return post("/api/styles/" + style + "/adapt", body, expect);
  }
  // Captures the lines into `style` as the Styles page does, and returns what was stored.
  json capture(const std::string& style, const std::vector<std::string>& texts) {
    for (const std::string& text : texts)
      post("/api/samples", {{"style", style}, {"text", text}, {"strokes", strokes_for(text)}});
    return get("/api/samples?style=" + style);
  }
  static fs::path model_file() { return data_ / "models" / "handwriting.psrnn"; }
  static fs::path style_file(const std::string& style) {
    return data_ / "models" / "styles" / (style + ".psstyle");
  }

  static fs::path data_;
  static server::Server* server_;
  static int port_;
};
fs::path AdaptApiTest::data_;
server::Server* AdaptApiTest::server_ = nullptr;
int AdaptApiTest::port_ = 0;

const std::vector<std::string> kTexts = {"abc cab", "bca ab", "cab bac", "ab ca"};
// Short and quick, with an evaluation every few steps and a learning rate the tiny network
// learns at.
const json kQuick = {
    {"steps", 12}, {"validate_every", 3}, {"learning_rate", 0.01}, {"trainable", "top"}};

bool running_step(const json& e) {
  return e["state"] == "running" && e["step"].get<int>() >= 1;
}

TEST_F(AdaptApiTest, CaptureStoreAdaptThenTheStyleLoadsAndWrites) {
  const json stored = capture("mine", kTexts);
  ASSERT_EQ(stored["samples"].size(), kTexts.size());
  const json before = get("/api/styles/mine/adapt");
  EXPECT_EQ(before["state"], "idle");
  EXPECT_EQ(before["available"], true) << before.dump();
  EXPECT_EQ(before["adapted"], false);

  AdaptEvents events(port_, "mine");
  const json started = adapt("mine", kQuick);
  EXPECT_EQ(started["state"], "running") << started.dump();
  EXPECT_EQ(started["lines"], 4);
  EXPECT_EQ(started["total"], 12);
  const std::vector<json> all = events.all();
  const json& last = all.back();
  ASSERT_EQ(last["state"], "done") << last.dump();
  EXPECT_TRUE(last["saved"].get<bool>());
  EXPECT_EQ(last["train_lines"], 3);
  EXPECT_EQ(last["heldout_lines"], 1);
  EXPECT_EQ(fs::path(last["file"].get<std::string>()), style_file("mine"));
  // Progress: every step in order, of 12, the held-out loss on the evaluated ones.
  int step = 0, evaluated = 0;
  for (const json& e : all) {
    if (!running_step(e)) continue;
    EXPECT_EQ(e["step"], ++step);
    EXPECT_EQ(e["total"], 12);
    EXPECT_TRUE(std::isfinite(e["train_loss"].get<double>()));
    EXPECT_GE(e["seconds"].get<double>(), 0.0);
    if (e["step"].get<int>() % 3 == 0) {
      ++evaluated;
      EXPECT_TRUE(e.contains("heldout_loss")) << e.dump();
      EXPECT_LE(e["best_heldout"].get<double>(), e["heldout_loss"].get<double>());
    }
  }
  EXPECT_EQ(step, 12);
  EXPECT_EQ(evaluated, 4);
  // The tiny network learns the writer at this rate: the file holds parameters better than the
  // pretrained ones on the held-out line.
  EXPECT_GT(last["best_step"].get<int>(), 0) << last.dump();
  EXPECT_LT(last["heldout_after"].get<double>(), last["heldout_before"].get<double>());

  const json status = get("/api/styles/mine/adapt");
  EXPECT_EQ(status["state"], "done");
  EXPECT_EQ(status["adapted"], true);
  EXPECT_TRUE(status["running"].is_null());
  bool listed = false;
  const json styles = get("/api/styles");
  for (const json& s : styles["styles"])
    if (s["style"] == "mine") listed = s["adapted"] == true;
  EXPECT_TRUE(listed) << "GET /api/styles marks the style adapted, for the Write page";

  // The style file belongs to the base network and holds the adapted parameters.
  const synth::rnn::ModelFile base = synth::rnn::load_model_file(synth::rnn::default_model_path());
  const synth::rnn::StyleFile file = synth::rnn::load_style_file(style_file("mine"), base);
  EXPECT_EQ(file.name, "mine");
  EXPECT_FALSE(file.parameters.empty());
  EXPECT_FALSE(file.priming.line.offsets.empty());
  // And writes: the Write page's preview with the style, as `penscript write --style mine`; the
  // adapted network and its priming line write otherwise than the base network (a random tiny
  // network's ink is no handwriting, so only that it moves and differs is checked). One word of 18
  // characters, so the engine writes it whole: this tiny network ends a text of 14 characters
  // (or a piece of a longer line, line_pieces.h) at its first point.
  const json styled =
      post("/api/preview", {{"text", "abcbaacababcabbcab"}, {"engine", "rnn"}, {"style", "mine"}});
  const json plain =
      post("/api/preview", {{"text", "abcbaacababcabbcab"}, {"engine", "rnn"}, {"style", "none"}});
  ASSERT_EQ(styled["pages"].size(), 1u) << styled.dump();
  ASSERT_EQ(plain["pages"].size(), 1u) << plain.dump();
  EXPECT_GT(styled["moves"].get<int>(), 10) << styled.dump();
  EXPECT_GT(styled["pen_down_mm"].get<double>(), 0.0);
  EXPECT_NE(styled["pages"][0]["svg"], plain["pages"][0]["svg"]);

  // The lines the user stored are as they were.
  EXPECT_EQ(get("/api/samples?style=mine"), stored);
}

TEST_F(AdaptApiTest, OneAtATimeAndCancelKeepsNothingOrTheBest) {
  capture("long", kTexts);
  capture("other", kTexts);
  // A first, finished run leaves a style file.
  {
    AdaptEvents events(port_, "long");
    adapt("long", {{"steps", 2}});
    ASSERT_EQ(events.last()["state"], "done");
  }
  const std::string first = file_bytes(style_file("long"));
  ASSERT_FALSE(first.empty());

  // A run that would go on for long and evaluates only at its end: cancelled, nothing beat the
  // pretrained network, so nothing is written and the first file stays.
  {
    AdaptEvents events(port_, "long");
    adapt("long", {{"steps", 5000}, {"validate_every", 1000000}});
    ASSERT_TRUE(events.wait_for(running_step));
    const json busy = adapt("other", kQuick, 409);
    EXPECT_NE(busy["error"].get<std::string>().find("'long' is being post-trained"),
              std::string::npos)
        << busy.dump();
    adapt("long", kQuick, 409);
    post("/api/styles/other/adapt/cancel", json::object(), 409);
    EXPECT_EQ(get("/api/styles/other/adapt")["running"], "long");
    const json cancelling = post("/api/styles/long/adapt/cancel", json::object());
    EXPECT_EQ(cancelling["cancelling"], true);
    const json last = events.last();
    EXPECT_EQ(last["state"], "cancelled") << last.dump();
    EXPECT_FALSE(last["saved"].get<bool>());
    EXPECT_NE(last["message"].get<std::string>().find("nothing was written"), std::string::npos);
    EXPECT_LT(last["steps"].get<int>(), 5000);
  }
  EXPECT_EQ(file_bytes(style_file("long")), first) << "the earlier style file is untouched";
  post("/api/styles/long/adapt/cancel", json::object(), 409);  // none runs now

  // Cancelled once the held-out loss has improved: the best so far is saved.
  {
    AdaptEvents events(port_, "other");
    adapt("other", {{"steps", 5000},
                    {"validate_every", 1},
                    {"patience", 1000000},
                    {"learning_rate", 0.01},
                    {"trainable", "all"}});
    ASSERT_TRUE(events.wait_for([](const json& e) { return e.value("best_step", 0) > 0; }));
    post("/api/styles/other/adapt/cancel", json::object());
    const json last = events.last();
    EXPECT_EQ(last["state"], "cancelled") << last.dump();
    EXPECT_TRUE(last["saved"].get<bool>());
    EXPECT_GT(last["best_step"].get<int>(), 0);
    EXPECT_LT(last["heldout_after"].get<double>(), last["heldout_before"].get<double>());
  }
  const synth::rnn::ModelFile base = synth::rnn::load_model_file(synth::rnn::default_model_path());
  EXPECT_FALSE(synth::rnn::load_style_file(style_file("other"), base).parameters.empty());
}

TEST_F(AdaptApiTest, RefusesWhatItCannotAdaptAndTouchesNothing) {
  const json none = adapt("nobody", json::object(), 404);
  EXPECT_NE(none["error"].get<std::string>().find("has no lines"), std::string::npos);

  const json one = capture("solo", {"abc cab"});
  const json few = adapt("solo", json::object(), 422);
  EXPECT_NE(few["error"].get<std::string>().find("needs at least 2 lines"), std::string::npos)
      << few.dump();
  EXPECT_EQ(get("/api/styles/solo/adapt")["state"], "idle");

  // A line with a character the network does not know is named before any training.
  const json odd = capture("odd", {"abc cab", "bad cab"});
  const json unknown = adapt("odd", json::object(), 422);
  EXPECT_NE(unknown["error"].get<std::string>().find("\"bad cab\""), std::string::npos)
      << unknown.dump();

  adapt("solo", {{"steps", 0}}, 400);
  adapt("solo", {{"learning_rate", "fast"}}, 400);
  adapt("solo", {{"trainable", "everything"}}, 400);
  adapt("solo", {{"rehearsal", -1}}, 400);
  adapt("solo", {{"l2_sp", "strong"}}, 400);
  adapt("solo", {{"l2_sp", -0.5}}, 400);
  post("/api/samples", {{"style", "default"}, {"text", "abc"}, {"strokes", strokes_for("abc")}});
  post("/api/samples", {{"style", "default"}, {"text", "cab"}, {"strokes", strokes_for("cab")}});
  const json reserved = adapt("default", json::object(), 400);  // the name of the shipped style
  EXPECT_NE(reserved["error"].get<std::string>().find("not 'none' or 'default'"), std::string::npos)
      << reserved.dump();
  post("/api/styles/solo/adapt/cancel", json::object(), 409);

  EXPECT_FALSE(fs::exists(style_file("solo")));
  EXPECT_FALSE(fs::exists(style_file("odd")));
  EXPECT_EQ(get("/api/samples?style=solo"), one);
  EXPECT_EQ(get("/api/samples?style=odd"), odd);
}

// A network trained in time reads a line resampled in time: a line written slowly (half a second
// between points, 6 s a character) is far too much ink for it at 40 points per second, though
// resampled in space, as a network trained in space reads it, it is an ordinary line. It is
// refused at once, naming the line, before any training starts.
TEST_F(AdaptApiTest, LinesAreCheckedAtTheBaseNetworksPointDensity) {
  for (const char* text : {"abc cab", "bca ab"})
    post("/api/samples",
         {{"style", "slow"}, {"text", text}, {"strokes", strokes_for(text, 12, 0.5)}});
  write_tiny_model(model_file().string(), 40);
  const json refused = adapt("slow", kQuick, 422);
  write_tiny_model(model_file().string());  // the other tests' network again
  const std::string error = refused["error"].get<std::string>();
  EXPECT_NE(error.find("too much ink"), std::string::npos) << error;
  EXPECT_NE(error.find("\"abc cab\""), std::string::npos) << error;
  EXPECT_EQ(get("/api/styles/slow/adapt")["state"], "idle");
  EXPECT_FALSE(fs::exists(style_file("slow")));
}

}  // namespace
