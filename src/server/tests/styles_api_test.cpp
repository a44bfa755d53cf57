// The Styles API against a running server: capture a line, store it, list it, export the style,
// import the export into another style, delete; bad samples refused with their reason; the network
// primed from a stored line.
#include <gtest/gtest.h>
#include <httplib.h>
#include <unistd.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "api_calls.h"
#include "server/server.h"

namespace {

using nlohmann::json;

using server::test::strokes_for;

class StylesApiTest : public ::testing::Test, protected server::test::ApiCalls {
 protected:
  static void SetUpTestSuite() {
    server::ServerOptions o = server::test::suite_options();
    server_ = std::make_unique<server::test::TestServer>("styles-api-test", o);
  }
  static void TearDownTestSuite() { server_.reset(); }

  int api_port() const override { return server_->port(); }

  // The style's entry in GET /api/styles, or null.
  json style_entry(const std::string& name) {
    const json all = get("/api/styles");
    for (const json& s : all["styles"])
      if (s["style"] == name) return s;
    return nullptr;
  }

  inline static std::unique_ptr<server::test::TestServer> server_;
};

TEST_F(StylesApiTest, CaptureStoreListExportImportRoundTrip) {
  const std::string text = "Pack my box with five dozen liquor jugs!";
  json saved =
      post("/api/samples", {{"style", "ada"}, {"text", text}, {"strokes", strokes_for(text)}});
  ASSERT_TRUE(saved.contains("id")) << saved.dump();
  const int64_t id = saved["id"];
  EXPECT_EQ(saved["points"], 33 * 12);

  json entry = style_entry("ada");
  ASSERT_TRUE(entry.is_object());
  EXPECT_EQ(entry["samples"], 1);
  EXPECT_EQ(entry["lines"][0]["id"], id);
  EXPECT_EQ(entry["lines"][0]["text"], text);

  json listed = get("/api/samples?style=ada");
  ASSERT_EQ(listed["samples"].size(), 1u);
  EXPECT_EQ(listed["samples"][0]["ink"]["strokes"].size(), 8u);  // eight words, eight pen lifts
  EXPECT_EQ(listed["samples"][0]["ink"]["text"], text);

  httplib::Client c("127.0.0.1", server_->port());
  server::test::authorize(c);
  auto exported = c.Get("/api/samples/export?style=ada");
  ASSERT_TRUE(exported);
  ASSERT_EQ(exported->status, 200) << exported->body;
  EXPECT_NE(exported->get_header_value("Content-Disposition").find("ada-samples.json"),
            std::string::npos);
  json doc = json::parse(exported->body);
  ASSERT_EQ(doc["samples"].size(), 1u);
  EXPECT_EQ(doc["samples"][0]["text"], text);
  EXPECT_EQ(doc["samples"][0]["units"], "mm");

  json imported =
      post("/api/samples/import",
           {{"style", "ada-copy"}, {"name", "ada-samples.json"}, {"content", exported->body}});
  EXPECT_EQ(imported["imported"], 1) << imported.dump();
  json copy = get("/api/samples?style=ada-copy");
  ASSERT_EQ(copy["samples"].size(), 1u);
  EXPECT_EQ(copy["samples"][0]["ink"], listed["samples"][0]["ink"]);

  // One line's own ink JSON file, which `penscript adapt --samples DIR` reads.
  auto one = c.Get("/api/samples/" + std::to_string(id) + "/ink");
  ASSERT_TRUE(one);
  EXPECT_EQ(json::parse(one->body), listed["samples"][0]["ink"]);

  const int64_t copy_id = copy["samples"][0]["id"];
  del("/api/samples/" + std::to_string(copy_id));
  EXPECT_TRUE(style_entry("ada-copy").is_null());
  del("/api/samples/" + std::to_string(copy_id), 404);
}

TEST_F(StylesApiTest, BadSamplesAreRefusedWithTheProblemNamed) {
  const std::string text = "The quick brown fox jumps over the lazy dog.";
  json empty =
      post("/api/samples", {{"style", "bad"}, {"text", text}, {"strokes", json::array()}}, 422);
  EXPECT_EQ(empty["error"], "the canvas is empty: write the line, then save it");

  json few = post("/api/samples",
                  {{"style", "bad"},
                   {"text", "hello"},
                   {"strokes", json::array({json::array({{0, 0, 0}, {5, -2, 0.1}, {9, 0, 0.2}})})}},
                  422);
  EXPECT_NE(few["error"].get<std::string>().find("too few points: 3"), std::string::npos)
      << few.dump();

  json part = post("/api/samples",
                   {{"style", "bad"}, {"text", text}, {"strokes", strokes_for("fox", 40)}}, 422);
  EXPECT_NE(part["error"].get<std::string>().find("too narrow for its text: 44 characters"),
            std::string::npos)
      << part.dump();

  json notext =
      post("/api/samples", {{"style", "bad"}, {"text", ""}, {"strokes", strokes_for("x")}}, 422);
  EXPECT_NE(notext["error"].get<std::string>().find("no text"), std::string::npos);

  json name = post("/api/samples",
                   {{"style", "../etc"}, {"text", "hi"}, {"strokes", strokes_for("hi")}}, 400);
  EXPECT_NE(name["error"].get<std::string>().find("may hold only letters"), std::string::npos);

  json broken =
      post("/api/samples", {{"style", "bad"}, {"text", "hi"}, {"strokes", {{{0, "x"}}}}}, 400);
  EXPECT_TRUE(broken.contains("error"));

  // A file with one bad line among good ones: refused whole, the line named, nothing stored.
  json file = {{"samples",
                {{{"text", "good line"}, {"strokes", strokes_for("good line")}},
                 {{"text", text}, {"strokes", strokes_for("fox", 40)}}}}};
  json refused = post("/api/samples/import",
                      {{"style", "bad"}, {"name", "two.json"}, {"content", file.dump()}}, 422);
  EXPECT_NE(refused["error"].get<std::string>().find("two.json line 2: the writing is too narrow"),
            std::string::npos)
      << refused.dump();
  json notink =
      post("/api/samples/import", {{"style", "bad"}, {"name", "x.txt"}, {"content", "hello"}}, 422);
  EXPECT_NE(notink["error"].get<std::string>().find("x.txt: neither ink JSON nor IAM-OnDB XML"),
            std::string::npos);
  EXPECT_TRUE(style_entry("bad").is_null()) << "nothing of the refused samples was stored";
}

TEST_F(StylesApiTest, IamOnDbXmlImportsWithTheTextGiven) {
  std::string xml = "<?xml version=\"1.0\"?><WhiteboardCaptureSession><StrokeSet>";
  for (int w = 0; w < 3; ++w) {
    xml += "<Stroke>";
    for (int i = 0; i < 40; ++i) {
      xml += "<Point x=\"" + std::to_string(1000 + w * 700 + i * 15) + "\" y=\"" +
             std::to_string(2000 + static_cast<int>(120 * std::sin(i * 0.7))) + "\" time=\"" +
             std::to_string(10.0 + w + i * 0.01) + "\"/>";
    }
    xml += "</Stroke>";
  }
  xml += "</StrokeSet></WhiteboardCaptureSession>";
  json missing =
      post("/api/samples/import", {{"style", "iam"}, {"name", "a01.xml"}, {"content", xml}}, 422);
  EXPECT_NE(missing["error"].get<std::string>().find("does not hold its text"), std::string::npos);
  json ok = post("/api/samples/import",
                 {{"style", "iam"}, {"name", "a01.xml"}, {"content", xml}, {"text", "a MOVE to"}});
  EXPECT_EQ(ok["imported"], 1) << ok.dump();
  json listed = get("/api/samples?style=iam");
  ASSERT_EQ(listed["samples"].size(), 1u);
  EXPECT_EQ(listed["samples"][0]["text"], "a MOVE to");
  EXPECT_EQ(listed["samples"][0]["ink"]["strokes"].size(), 3u);
}

TEST_F(StylesApiTest, PreviewPrimedFromAStoredLine) {
  const std::string text = "Ada wrote this";
  json saved =
      post("/api/samples", {{"style", "primed"}, {"text", text}, {"strokes", strokes_for(text)}});
  const std::string style = "sample:" + std::to_string(saved["id"].get<int64_t>());
  json engines = get("/api/engines");
  bool has_rnn = false;
  for (const json& e : engines["engines"]) has_rnn |= e == "rnn";
#ifdef PENSCRIPT_TEST_HAS_RNN
  ASSERT_TRUE(has_rnn) << "built with the network, but the server does not offer it: " << engines;
#else
  ASSERT_FALSE(has_rnn) << engines;
  GTEST_SKIP() << "this build has no network engine (PENSCRIPT_TORCH=OFF)";
#endif
  json p = post("/api/preview", {{"text", "hi"}, {"engine", "rnn"}, {"style", style}});
  ASSERT_EQ(p["pages"].size(), 1u) << p.dump();
  EXPECT_GT(p["pen_down_mm"].get<double>(), 1.0);
  json font = post("/api/preview", {{"text", "hi"}, {"engine", "font"}, {"style", style}}, 400);
  EXPECT_NE(font["error"].get<std::string>().find("needs the network engine"), std::string::npos);
  post("/api/preview", {{"text", "hi"}, {"engine", "rnn"}, {"style", "sample:999999"}}, 404);
}

}  // namespace
