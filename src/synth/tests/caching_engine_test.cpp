// The caching engine answers a repeat from memory and writes again whenever anything that shapes
// the ink differs: the lines, an option, or the files behind the style.
#include "synth/caching_engine.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <condition_variable>
#include <filesystem>
#include <fstream>
#include <future>
#include <memory>
#include <mutex>
#include <vector>

namespace synth {
namespace {

// Writes one point per line at x = the number of calls so far, so a test can tell a fresh answer
// from a remembered one; "!" it cannot write.
class CountingEngine : public Engine {
 public:
  explicit CountingEngine(int* calls) : calls_(calls) {}
  std::string name() const override { return "counting"; }
  std::string unsupported(const std::string& text) const override {
    return text.find('!') == std::string::npos ? "" : "!";
  }
  std::vector<ink::Ink> write_lines(const std::vector<std::string>& lines,
                                    const Options&) override {
    for (const std::string& l : lines)
      if (!unsupported(l).empty()) throw UnsupportedText("cannot write '!'", "!");
    ++*calls_;
    std::vector<ink::Ink> out(lines.size());
    for (size_t i = 0; i < lines.size(); ++i) {
      out[i].text = lines[i];
      out[i].strokes.push_back({{static_cast<double>(*calls_), static_cast<double>(i)}});
    }
    return out;
  }

 private:
  int* calls_;
};

TEST(CachingEngine, ARepeatIsAnsweredFromMemoryWithTheSameInk) {
  int calls = 0;
  CachingEngine engine(std::make_unique<CountingEngine>(&calls));
  const std::vector<ink::Ink> first = engine.write_lines({"Thank you,", "Ada"}, Options{});
  const std::vector<ink::Ink> again = engine.write_lines({"Thank you,", "Ada"}, Options{});
  EXPECT_EQ(calls, 1);
  EXPECT_EQ(engine.hits(), 1u);
  EXPECT_EQ(engine.misses(), 1u);
  ASSERT_EQ(again.size(), 2u);
  EXPECT_EQ(again[1].text, "Ada");
  EXPECT_EQ(again[1].strokes[0][0].x, first[1].strokes[0][0].x);
  EXPECT_EQ(engine.name(), "counting");
}

TEST(CachingEngine, AnyDifferenceInLinesOrOptionsWritesAgain) {
  int calls = 0;
  CachingEngine engine(std::make_unique<CountingEngine>(&calls));
  engine.write_lines({"ab", "c"}, Options{});
  engine.write_lines({"a", "bc"}, Options{});  // the same letters, split differently
  // Each option changed on its own from the defaults.
  const std::vector<void (*)(Options&)> changes = {
      [](Options& o) { o.seed = 2; },           [](Options& o) { o.bias += 1e-7; },
      [](Options& o) { o.x_height_mm = 3; },    [](Options& o) { o.temperature = 0.5; },
      [](Options& o) { o.style = "writer=3"; }, [](Options& o) { o.writer = "random"; },
      [](Options& o) { o.writer_seed = 2; },
  };
  for (auto change : changes) {
    Options o;
    change(o);
    engine.write_lines({"ab", "c"}, o);
  }
  EXPECT_EQ(calls, 9);
  EXPECT_EQ(engine.hits(), 0u);
}

TEST(CachingEngine, OnlyTheMostRecentlyUsedAreKept) {
  int calls = 0;
  CachingEngine engine(std::make_unique<CountingEngine>(&calls), 2);
  engine.write_lines({"one"}, Options{});
  engine.write_lines({"two"}, Options{});
  engine.write_lines({"one"}, Options{});    // used again: now the most recent
  engine.write_lines({"three"}, Options{});  // pushes out "two"
  EXPECT_EQ(calls, 3);
  engine.write_lines({"one"}, Options{});
  EXPECT_EQ(calls, 3);
  engine.write_lines({"two"}, Options{});
  EXPECT_EQ(calls, 4);
}

TEST(CachingEngine, AnErrorIsNotRemembered) {
  int calls = 0;
  CachingEngine engine(std::make_unique<CountingEngine>(&calls));
  EXPECT_THROW(engine.write_lines({"hi!"}, Options{}), UnsupportedText);
  EXPECT_THROW(engine.write_lines({"hi!"}, Options{}), UnsupportedText);
  EXPECT_EQ(engine.misses(), 2u);
  EXPECT_EQ(engine.unsupported("hi!"), "!");
}

TEST(CachingEngine, AStyleFileRewrittenIsWrittenAgain) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("penscript-cache-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string style = (dir / "mine.json").string();
  std::ofstream(style) << "first";
  int calls = 0;
  CachingEngine engine(std::make_unique<CountingEngine>(&calls));
  Options o;
  o.style = style;
  engine.write_lines({"hello"}, o);
  engine.write_lines({"hello"}, o);
  EXPECT_EQ(calls, 1);
  std::ofstream(style) << "second, longer";  // a new size, whatever the clock's resolution
  engine.write_lines({"hello"}, o);
  EXPECT_EQ(calls, 2);
  std::filesystem::remove_all(dir);
}

TEST(FileRevision, NamesAFileBySizeAndTimeAndIsEmptyForNoFile) {
  EXPECT_EQ(file_revision(""), "");
  EXPECT_EQ(file_revision("/nonexistent/penscript/style.json"), "");
  EXPECT_EQ(file_revision(std::filesystem::temp_directory_path().string()), "");
}

// Writes "slow" only when released, so a test can ask for something else meanwhile.
class GatedEngine : public CountingEngine {
 public:
  explicit GatedEngine(int* calls) : CountingEngine(calls) {}
  std::vector<ink::Ink> write_lines(const std::vector<std::string>& lines,
                                    const Options& options) override {
    if (!lines.empty() && lines[0] == "slow") {
      std::unique_lock<std::mutex> lock(mu);
      started = true;
      changed.notify_all();
      changed.wait(lock, [&] { return released; });
    }
    return CountingEngine::write_lines(lines, options);
  }
  std::mutex mu;
  std::condition_variable changed;
  bool started = false, released = false;
};

TEST(CachingEngine, ARememberedAnswerDoesNotWaitForAnotherTextBeingWritten) {
  int calls = 0;
  auto gated = std::make_unique<GatedEngine>(&calls);
  GatedEngine& gate = *gated;
  CachingEngine engine(std::move(gated));
  engine.write_lines({"short"}, Options{});
  auto slow =
      std::async(std::launch::async, [&] { return engine.write_lines({"slow"}, Options{}); });
  {
    std::unique_lock<std::mutex> lock(gate.mu);
    gate.changed.wait(lock, [&] { return gate.started; });
  }
  // The slow text is being written; the remembered one is answered meanwhile.
  auto again =
      std::async(std::launch::async, [&] { return engine.write_lines({"short"}, Options{}); });
  EXPECT_EQ(again.wait_for(std::chrono::seconds(5)), std::future_status::ready);
  {
    std::lock_guard<std::mutex> lock(gate.mu);
    gate.released = true;
  }
  gate.changed.notify_all();
  EXPECT_EQ(slow.get()[0].text, "slow");
  EXPECT_EQ(again.get()[0].text, "short");
  EXPECT_EQ(engine.hits(), 1u);
}

// Cancellable work (a preview) has its own lane: it is written while a job's text still is.
TEST(CachingEngine, APreviewDoesNotWaitForAJobBeingWritten) {
  int calls = 0;
  auto gated = std::make_unique<GatedEngine>(&calls);
  GatedEngine& gate = *gated;
  CachingEngine engine(std::move(gated));
  auto job =
      std::async(std::launch::async, [&] { return engine.write_lines({"slow"}, Options{}); });
  {
    std::unique_lock<std::mutex> lock(gate.mu);
    gate.changed.wait(lock, [&] { return gate.started; });
  }
  CancelToken token;
  Options preview;
  preview.cancel = &token;
  auto shown =
      std::async(std::launch::async, [&] { return engine.write_lines({"typed"}, preview); });
  // Generous: the preview's own writing is instant; without its lane it would wait for ever.
  const std::future_status preview_done = shown.wait_for(std::chrono::seconds(20));
  const std::future_status job_done = job.wait_for(std::chrono::seconds(0));
  {
    std::lock_guard<std::mutex> lock(gate.mu);
    gate.released = true;
  }
  gate.changed.notify_all();
  EXPECT_EQ(preview_done, std::future_status::ready);
  EXPECT_EQ(job_done, std::future_status::timeout);  // the job was still being written
  EXPECT_EQ(shown.get()[0].text, "typed");
  EXPECT_EQ(job.get()[0].text, "slow");
}

TEST(CachingEngine, ACancelledWriteIsNotWrittenNorRemembered) {
  int calls = 0;
  CachingEngine engine(std::make_unique<CountingEngine>(&calls));
  CancelToken token;
  token.cancel();
  Options o;
  o.cancel = &token;
  EXPECT_THROW(engine.write_lines({"hello"}, o), Cancelled);
  EXPECT_EQ(calls, 0);
  // The same text and options otherwise: the token is no part of the key, and nothing was kept.
  engine.write_lines({"hello"}, Options{});
  EXPECT_EQ(calls, 1);
  EXPECT_EQ(engine.hits(), 0u);
  CancelToken fresh;
  o.cancel = &fresh;
  engine.write_lines({"hello"}, o);
  EXPECT_EQ(engine.hits(), 1u);
}

// A preview superseded while it waited behind the previous preview does not write at all.
TEST(CachingEngine, APreviewCancelledWhileWaitingForItsLaneWritesNothing) {
  int calls = 0;
  auto gated = std::make_unique<GatedEngine>(&calls);
  GatedEngine& gate = *gated;
  CachingEngine engine(std::move(gated));
  CancelToken first, second;
  Options o1, o2;
  o1.cancel = &first;
  o2.cancel = &second;
  auto running = std::async(std::launch::async, [&] { return engine.write_lines({"slow"}, o1); });
  {
    std::unique_lock<std::mutex> lock(gate.mu);
    gate.changed.wait(lock, [&] { return gate.started; });
  }
  auto waiting = std::async(std::launch::async, [&] { return engine.write_lines({"next"}, o2); });
  second.cancel();
  {
    std::lock_guard<std::mutex> lock(gate.mu);
    gate.released = true;
  }
  gate.changed.notify_all();
  EXPECT_EQ(running.get()[0].text, "slow");
  EXPECT_THROW(waiting.get(), Cancelled);
  EXPECT_EQ(calls, 1);
}

}  // namespace
}  // namespace synth
