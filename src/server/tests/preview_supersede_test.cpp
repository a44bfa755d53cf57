// Previews against a running server with the network engine: a page's newer preview supersedes
// its older one still being sampled (409, the newer one 200), a preview that arrives after a newer
// one answers 409 at once, and a preview is not held behind a Write's sampling (its own lane).
// Statuses and the order of answers are asserted, never times.
#include <gtest/gtest.h>
#include <httplib.h>
#include <unistd.h>

#include <atomic>
#include <future>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>

#include "api_calls.h"
#include "server/server.h"

namespace {

using nlohmann::json;

struct Answer {
  int status = 0;
  json body;
  int order = 0;  // 1 for the first answer the test received, 2 for the next, ...
};

class PreviewSupersedeTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    server::ServerOptions o = server::test::suite_options();
    server_ = std::make_unique<server::test::TestServer>("preview-test", o);
  }
  static void TearDownTestSuite() { server_.reset(); }

  Answer post(const std::string& path, const json& body) {
    httplib::Client c("127.0.0.1", server_->port());
    server::test::authorize(c);
    c.set_read_timeout(300, 0);
    httplib::Result r = c.Post(path, body.dump(), "application/json");
    Answer a;
    a.order = ++answered_;
    EXPECT_TRUE(r) << path;
    if (!r) return a;
    a.status = r->status;
    a.body = json::parse(r->body, nullptr, false);
    return a;
  }
  std::future<Answer> post_async(const std::string& path, const json& body) {
    return std::async(std::launch::async, [this, path, body] { return post(path, body); });
  }

  // Lines for the network: seconds of sampling each, where the short text is a fraction of one.
  static std::string long_text(int lines) {
    std::string text;
    for (int i = 1; i <= lines; ++i) text += "Line " + std::to_string(i) + " of a long letter.\n";
    return text;
  }
  static json preview(const std::string& text, const std::string& page, int seq) {
    return {{"text", text}, {"engine", "rnn"}, {"preview_page", page}, {"preview_seq", seq}};
  }

  std::atomic<int> answered_{0};
  inline static std::unique_ptr<server::test::TestServer> server_;
};

TEST_F(PreviewSupersedeTest, ANewerPreviewOfThePageSupersedesTheLongOne) {
  std::future<Answer> long_one = post_async("/api/preview", preview(long_text(30), "page-a", 1));
  // Whether the long one has begun sampling or not, seq 2 is newer: the long one answers 409.
  const Answer short_one = post("/api/preview", preview("Short.", "page-a", 2));
  const Answer superseded = long_one.get();
  EXPECT_EQ(short_one.status, 200) << short_one.body.dump();
  EXPECT_EQ(short_one.body["lines"], 1) << short_one.body.dump();
  ASSERT_EQ(superseded.status, 409) << superseded.body.dump();
  EXPECT_EQ(superseded.body["error"], "superseded by a newer preview");

  // An older number arriving late is stale: 409 without any work; a newer one is written.
  EXPECT_EQ(post("/api/preview", preview("Late.", "page-a", 1)).status, 409);
  EXPECT_EQ(post("/api/preview", preview("Newer.", "page-a", 3)).status, 200);
  // Another page's numbers are its own.
  EXPECT_EQ(post("/api/preview", preview("Other.", "page-b", 1)).status, 200);
}

TEST_F(PreviewSupersedeTest, APreviewIsNotHeldBehindAWritesSampling) {
  // The Write samples its ten lines in its request; the preview, asked for after it, answers
  // first (before the lanes it waited for the whole Write's sampling).
  std::future<Answer> write =
      post_async("/api/write", {{"text", long_text(10)}, {"engine", "rnn"}});
  const Answer shown = post("/api/preview", preview("Short.", "page-c", 1));
  const Answer written = write.get();
  EXPECT_EQ(shown.status, 200) << shown.body.dump();
  EXPECT_EQ(written.status, 200) << written.body.dump();
  EXPECT_LT(shown.order, written.order);
  // Stop the job on the virtual machine, so the server ends at once.
  httplib::Client c("127.0.0.1", server_->port());
  server::test::authorize(c);
  c.Post("/api/job/stop", "{}", "application/json");
}

}  // namespace
