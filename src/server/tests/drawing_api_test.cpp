// Drawings through the HTTP API, against a running server with the virtual machine at a high
// speed-up: uploads (good, malformed, over the limit: the reader's message and line come back and
// nothing is stored), the list and delete, a placed drawing's geometry in the preview, and a write
// that the virtual machine draws where the drawing was placed.
#include <gtest/gtest.h>
#include <httplib.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <thread>

#include "api_calls.h"
#include "server/server.h"
#include "server/store.h"

namespace {

using nlohmann::json;

// One stroked line from (2, 5) to (12, 5) mm, and a filled square a pen cannot fill.
const char* kLineSvg = R"(<svg xmlns="http://www.w3.org/2000/svg" width="20mm" height="10mm"
  viewBox="0 0 20 10">
  <path d="M2 5 H12" stroke="black" fill="none"/>
  <rect x="15" y="1" width="3" height="3" fill="black"/>
</svg>)";

class DrawingApiTest : public ::testing::Test, protected server::test::ApiCalls {
 protected:
  static void SetUpTestSuite() {
    server::ServerOptions o = server::test::suite_options();
    o.max_body_bytes = 64 * 1024;
    o.max_drawing_bytes = 32 * 1024;
    server_ = std::make_unique<server::test::TestServer>("drawing-api-test", o);
  }
  static void TearDownTestSuite() { server_.reset(); }

  void SetUp() override {
    const json list = get("/api/drawings");
    for (const json& d : list["drawings"]) {
      client().Delete("/api/drawings/" + std::to_string(d["id"].get<int64_t>()));
    }
  }

  int api_port() const override { return server_->port(); }
  json upload(const std::string& name, const std::string& content, int expect = 200,
              json extra = json::object()) {
    extra["name"] = name;
    extra["content"] = content;
    return post("/api/drawings", extra, expect);
  }
  size_t stored() { return get("/api/drawings")["drawings"].size(); }

  inline static std::unique_ptr<server::test::TestServer> server_;
};

// The preview's page SVG: every path's points, in page mm.
std::vector<std::vector<std::pair<double, double>>> svg_paths(const std::string& svg) {
  std::vector<std::vector<std::pair<double, double>>> out;
  const std::regex path(R"(<path d="([^"]*)\")"), point(R"([ML](-?[0-9.]+) (-?[0-9.]+))");
  for (auto p = std::sregex_iterator(svg.begin(), svg.end(), path); p != std::sregex_iterator();
       ++p) {
    const std::string d = (*p)[1];
    out.emplace_back();
    for (auto q = std::sregex_iterator(d.begin(), d.end(), point); q != std::sregex_iterator(); ++q)
      out.back().emplace_back(std::stod((*q)[1]), std::stod((*q)[2]));
  }
  return out;
}

// True when some path of the page runs from a to b (either way), its points on the segment.
bool has_segment(const std::string& svg, std::pair<double, double> a, std::pair<double, double> b,
                 double tol = 0.02) {
  auto near = [&](std::pair<double, double> p, std::pair<double, double> q) {
    return std::hypot(p.first - q.first, p.second - q.second) < tol;
  };
  for (const auto& pts : svg_paths(svg)) {
    if (pts.size() < 2) continue;
    if (!((near(pts.front(), a) && near(pts.back(), b)) ||
          (near(pts.front(), b) && near(pts.back(), a))))
      continue;
    return true;
  }
  return false;
}

TEST_F(DrawingApiTest, UploadReadsTheSvgAndNotesTheFillItLeftOut) {
  json d = upload("sig.svg", kLineSvg);
  ASSERT_TRUE(d.contains("id")) << d.dump();
  EXPECT_EQ(d["kind"], "svg");
  EXPECT_EQ(d["name"], "sig.svg");
  EXPECT_EQ(d["strokes"], 1);
  EXPECT_NEAR(d["width_mm"].get<double>(), 10.0, 1e-6);
  EXPECT_NEAR(d["height_mm"].get<double>(), 0.0, 1e-6);
  ASSERT_EQ(d["notes"].size(), 1u) << d.dump();
  EXPECT_NE(d["notes"][0].get<std::string>().find("fill"), std::string::npos) << d.dump();
  json list = get("/api/drawings");
  ASSERT_EQ(list["drawings"].size(), 1u);
  EXPECT_EQ(list["drawings"][0]["id"], d["id"]);
  EXPECT_EQ(list["drawings"][0]["strokes"], 1);
}

TEST_F(DrawingApiTest, MalformedSvgIsRefusedWithItsLineAndNothingIsStored) {
  json e =
      upload("broken.svg",
             "<svg xmlns=\"http://www.w3.org/2000/svg\">\n<g>\n<path d=\"M0 0\">\n</svg>", 400);
  const std::string msg = e["error"];
  EXPECT_EQ(msg.rfind("broken.svg: not a readable SVG", 0), 0u) << msg;
  EXPECT_EQ(e["line"], 4) << e.dump();  // where Expat finds the mismatched tag
  json p = upload("path.svg",
                  "<svg xmlns=\"http://www.w3.org/2000/svg\">\n"
                  "<path id=\"sig\" stroke=\"black\" d=\"M0 0 L 5\"/>\n</svg>",
                  400);
  const std::string pmsg = p["error"];
  EXPECT_NE(pmsg.find("line 2: <path id=\"sig\">"), std::string::npos) << pmsg;
  EXPECT_EQ(p["line"], 2);
  json fills = upload(
      "filled.svg",
      "<svg xmlns=\"http://www.w3.org/2000/svg\"><rect width=\"5\" height=\"5\"/></svg>", 400);
  EXPECT_NE(fills["error"].get<std::string>().find("nothing to draw"), std::string::npos)
      << fills.dump();
  EXPECT_EQ(stored(), 0u);
}

TEST_F(DrawingApiTest, HugeDrawingsAreRefusedBeforeReadingAndNothingIsStored) {
  std::string big = "<svg xmlns=\"http://www.w3.org/2000/svg\">";
  while (big.size() < 40 * 1024) big += "<line x1=\"0\" y1=\"0\" x2=\"1\" y2=\"1\" stroke=\"k\"/>";
  big += "</svg>";
  json e = upload("big.svg", big, 413);
  EXPECT_NE(e["error"].get<std::string>().find("at most 32768 bytes"), std::string::npos)
      << e.dump();
  // Far over even the upload's body limit: refused from its headers.
  json far = upload("far.svg", std::string(200 * 1024, ' '), 413);
  EXPECT_NE(far["error"].get<std::string>().find("drawings may be at most"), std::string::npos)
      << far.dump();
  EXPECT_EQ(stored(), 0u);
}

TEST_F(DrawingApiTest, GcodeIsReadAndUnknownCodesAreRefusedWithTheirLine) {
  json g = upload("square.gcode", "G21 G90\nG0 X0 Y0 Z1\nG1 Z0\nG1 X10\nG1 Y10\nG0 Z1\n");
  EXPECT_EQ(g["kind"], "gcode");
  EXPECT_EQ(g["strokes"], 1);
  EXPECT_NEAR(g["width_mm"].get<double>(), 10.0, 1e-6);
  json e = upload("home.nc", "G21\nG0 X1 Y1\nG28\n", 400);
  EXPECT_EQ(e["line"], 3);
  const std::string msg = e["error"];
  EXPECT_NE(msg.find("home.nc: line 3: unsupported G28"), std::string::npos) << msg;
  EXPECT_EQ(msg.find("--lenient"), std::string::npos) << "a command-line flag, not the web's";
  json lenient = upload("home.nc", "G21\nG0 X1 Y1 Z1\nG28\nG1 Z0\nG1 X5\n", 200,
                        {{"gcode", {{"lenient", true}}}});
  EXPECT_EQ(lenient["strokes"], 1) << lenient.dump();
  upload("bad.gcode", "G1 X1", 400, {{"gcode", {{"flip", true}}}});  // no such option
  EXPECT_EQ(stored(), 2u);
}

TEST_F(DrawingApiTest, DeleteRemovesItAndAPreviewOfItIsA404) {
  const int64_t id = upload("sig.svg", kLineSvg)["id"];
  auto r = client().Delete("/api/drawings/" + std::to_string(id));
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 200) << r->body;
  EXPECT_EQ(stored(), 0u);
  r = client().Delete("/api/drawings/" + std::to_string(id));
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 404);
  json p =
      post("/api/preview", {{"text", "hi"}, {"drawings", {{{"id", id}, {"at", {10, 10}}}}}}, 404);
  EXPECT_EQ(p["error"].get<std::string>().rfind("drawings[0]: no drawing", 0), 0u) << p.dump();
}

TEST_F(DrawingApiTest, UploadsAndDeletesKeepTheSecurityChecks) {
  httplib::Headers evil{{"Origin", "http://evil.example"}};
  json body = {{"name", "sig.svg"}, {"content", kLineSvg}};
  auto r = client().Post("/api/drawings", evil, body.dump(), "application/json");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 403);
  r = client().Post("/api/drawings", body.dump(), "text/plain");  // what a cross-site form sends
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 415);
  EXPECT_EQ(stored(), 0u);
  const int64_t id = upload("sig.svg", kLineSvg)["id"];
  r = client().Delete("/api/drawings/" + std::to_string(id), evil);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 403);
  EXPECT_EQ(stored(), 1u);
}

TEST_F(DrawingApiTest, PreviewPlacesTheDrawingBesideTheText) {
  const int64_t id = upload("sig.svg", kLineSvg)["id"];
  // Scaled 2x with its box's top-left at (30, 150): the line runs from (30, 150) to (50, 150).
  json p = post("/api/preview", {{"text", "Yours,"},
                                 {"drawings", {{{"id", id}, {"at", {30, 150}}, {"scale", 2}}}}});
  ASSERT_EQ(p["pages"].size(), 1u) << p.dump().substr(0, 400);
  ASSERT_EQ(p["drawings"].size(), 1u);
  const json& placed = p["drawings"][0];
  EXPECT_EQ(placed["page"], 1);
  EXPECT_FALSE(placed["off_page"].get<bool>());
  EXPECT_NEAR(placed["box"][0].get<double>(), 30, 1e-6);
  EXPECT_NEAR(placed["box"][1].get<double>(), 150, 1e-6);
  EXPECT_NEAR(placed["box"][2].get<double>(), 50, 1e-6);
  const std::string svg = p["pages"][0]["svg"];
  EXPECT_TRUE(has_segment(svg, {30, 150}, {50, 150})) << svg.substr(0, 2000);
  // The text is there too, above the drawing.
  ASSERT_TRUE(p["pages"][0]["text_box"].is_array());
  EXPECT_LT(p["pages"][0]["text_box"][3].get<double>(), 150);
  EXPECT_GT(svg_paths(svg).size(), 3u);
  // The fill the SVG reader left out is said, with the drawing's name.
  bool noted = false;
  for (const json& w : p["warnings"])
    noted |= w.get<std::string>().find("sig.svg") != std::string::npos;
  EXPECT_TRUE(noted) << p["warnings"].dump();

  // Turned a quarter (clockwise on the page): from (30, 150) down to (30, 170).
  json turned =
      post("/api/preview",
           {{"text", ""},
            {"drawings", {{{"id", id}, {"at", {30, 150}}, {"scale", 2}, {"rotate", 90}}}}});
  EXPECT_TRUE(has_segment(turned["pages"][0]["svg"], {30, 150}, {30, 170}));
  EXPECT_EQ(turned["lines"], 0);
  // Fitted into a 5 mm box at (100, 20): 5 mm long, centred in the box's height.
  json fitted =
      post("/api/preview", {{"drawings", {{{"id", id}, {"at", {100, 20}}, {"fit", {5, 5}}}}}});
  EXPECT_TRUE(has_segment(fitted["pages"][0]["svg"], {100, 22.5}, {105, 22.5}));
}

TEST_F(DrawingApiTest, PlacementsAreCheckedAndOffThePageIsShownButNotWritten) {
  const int64_t id = upload("sig.svg", kLineSvg)["id"];
  json bad =
      post("/api/preview", {{"text", "x"}, {"drawings", {{{"id", id}, {"at", "here"}}}}}, 400);
  EXPECT_EQ(bad["error"], "drawings[0].at: must be [x, y] in mm");
  bad = post("/api/preview",
             {{"text", "x"}, {"drawings", {{{"id", id}, {"at", {1, 1}}, {"page", 2}}}}}, 400);
  EXPECT_EQ(bad["error"], "drawings[0].page: there is 1 page");
  bad = post("/api/preview",
             {{"text", "x"}, {"drawings", {{{"id", id}, {"at", {1, 1}}, {"scale", 0}}}}}, 400);
  EXPECT_NE(bad["error"].get<std::string>().find("drawings[0].scale"), std::string::npos);
  // Half off the right edge of the A5 page: previewed with a warning, refused for writing.
  json request = {{"text", "x"}, {"drawings", {{{"id", id}, {"at", {140, 100}}}}}};
  json p = post("/api/preview", request);
  EXPECT_TRUE(p["drawings"][0]["off_page"].get<bool>());
  json w = post("/api/write", request, 400);
  const std::string msg = w["error"];
  EXPECT_NE(msg.find("drawing 1 (sig.svg) reaches outside the 148.00 x 210.00 mm page"),
            std::string::npos)
      << msg;
  EXPECT_NE(msg.find("nothing was sent"), std::string::npos) << msg;
  EXPECT_FALSE(get("/api/status")["busy"].get<bool>());
}

TEST_F(DrawingApiTest, TheVirtualMachineDrawsTheDrawingWhereItWasPlaced) {
  const int64_t id = upload("sig.svg", kLineSvg)["id"];
  wait_idle();
  json w = post("/api/write",
                {{"text", ""}, {"drawings", {{{"id", id}, {"at", {40, 60}}, {"scale", 3}}}}});
  ASSERT_TRUE(w.contains("job_id")) << w.dump();
  json s = wait_idle();
  EXPECT_EQ(s["job"]["state"], "done") << s.dump();
  EXPECT_EQ(s["job"]["moves_done"], s["job"]["moves_total"]);
  // One stroke from (40, 60) to (70, 60) on the page: the pen ends, lifted, at one of its ends.
  const double x = s["position"]["x"].get<double>() - s["page_origin"][0].get<double>();
  const double y = s["position"]["y"].get<double>() - s["page_origin"][1].get<double>();
  EXPECT_NEAR(y, 60, 0.05) << s.dump();
  EXPECT_TRUE(std::abs(x - 40) < 0.05 || std::abs(x - 70) < 0.05) << x;
  server::Store store(server_->database());
  auto rec = store.job(w["job_id"]);
  ASSERT_TRUE(rec);
  EXPECT_EQ(rec->state, "done");
  EXPECT_NE(rec->request_json.find("\"drawings\""), std::string::npos);
}

}  // namespace
