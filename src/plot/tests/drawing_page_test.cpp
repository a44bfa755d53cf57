#include "plot/drawing_page.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "ink/deviation.h"
#include "plot/page_json.h"
#include "plot/placement.h"

namespace {

using plot::Placement;

ink::Ink square(double x, double y, double side) {
  ink::Ink i;
  i.strokes = {{{x, y, 0}, {x + side, y, 0}, {x + side, y + side, 0}, {x, y + side, 0}, {x, y, 0}}};
  return i;
}

void expect_box(const ink::Ink& i, double x0, double y0, double x1, double y1) {
  const ink::Box b = ink::bounds(i);
  EXPECT_NEAR(b.min_x, x0, 1e-9);
  EXPECT_NEAR(b.min_y, y0, 1e-9);
  EXPECT_NEAR(b.max_x, x1, 1e-9);
  EXPECT_NEAR(b.max_y, y1, 1e-9);
}

TEST(Placement, MovesTheBoundsCornerToAt) {
  Placement p;
  p.at = {30, 40};
  expect_box(plot::place(square(5, 5, 10), p), 30, 40, 40, 50);
  p.scale = 2;
  expect_box(plot::place(square(5, 5, 10), p), 30, 40, 50, 60);
}

TEST(Placement, RotatesThenPlaces) {
  Placement p;
  p.at = {0, 0};
  p.rotate_degrees = 45;
  const double d = 10 * std::sqrt(2.0);
  expect_box(plot::place(square(0, 0, 10), p), 0, 0, d, d);
  // A 90 degree turn moves (10, 0) - (0, 0) to vertical; x toward y.
  ink::Ink line;
  line.strokes = {{{0, 0, 0}, {10, 0, 0}}};
  p.rotate_degrees = 90;
  p.at = {5, 5};
  const ink::Ink r = plot::place(line, p);
  EXPECT_NEAR(r.strokes[0][0].x, 5, 1e-9);
  EXPECT_NEAR(r.strokes[0][1].y - r.strokes[0][0].y, 10, 1e-9);
}

TEST(Placement, FitScalesIntoTheBoxAndCentres) {
  Placement p;
  p.at = {10, 10};
  p.fit = plot::Vec2{100, 50};
  ink::Ink wide;  // 20 x 10
  wide.strokes = {{{0, 0, 0}, {20, 10, 0}}};
  expect_box(plot::place(wide, p), 10, 10, 110, 60);  // scale 5 fills both
  p.fit = plot::Vec2{100, 100};
  expect_box(plot::place(wide, p), 10, 35, 110, 85);  // scale 5, centred vertically
}

TEST(Placement, DocumentAnchorKeepsTheDrawingsOrigin) {
  Placement p;
  p.at = {10, 0};
  p.anchor = Placement::Anchor::kDocument;
  expect_box(plot::place(square(5, 5, 10), p), 15, 5, 25, 15);
}

TEST(Placement, BadValuesAreRefused) {
  Placement p;
  p.scale = 0;
  EXPECT_THROW(plot::place(square(0, 0, 1), p), std::invalid_argument);
  p.scale = 1;
  p.fit = plot::Vec2{0, 5};
  EXPECT_THROW(plot::place(square(0, 0, 1), p), std::invalid_argument);
  EXPECT_THROW(plot::parse_pair("3", "--at"), std::invalid_argument);
  EXPECT_THROW(plot::parse_pair("3,b", "--at"), std::invalid_argument);
  EXPECT_DOUBLE_EQ(plot::parse_pair("40x30", "--fit").y, 30);
}

// A writer that writes each line as one horizontal stroke as long as the line, so placement and
// line spacing can be checked exactly.
class RulerWriter : public plot::TextWriter {
 public:
  ink::Ink write(const plot::TextBlock& b) override {
    ink::Ink out;
    double y = 0;
    size_t start = 0;
    const double spacing = b.line_spacing_mm > 0 ? b.line_spacing_mm : 3.2 * b.x_height_mm;
    while (start <= b.text.size()) {
      size_t end = b.text.find('\n', start);
      if (end == std::string::npos) end = b.text.size();
      out.strokes.push_back({{0, y, 0}, {double(end - start), y, 0}});
      y += spacing;
      start = end + 1;
    }
    return out;
  }
};

TEST(Compose, TextAndDrawingsMergeInOrderOnThePage) {
  plot::Page page;
  plot::PageItem text;
  text.kind = plot::PageItem::Kind::kText;
  text.text.text = "abcd\nab";
  text.text.at = {20, 30};
  text.text.line_spacing_mm = 8;
  page.items.push_back(text);
  plot::PageItem drawing;
  drawing.drawing.source = "square";
  drawing.drawing.drawing.ink = square(0, 0, 10);
  drawing.drawing.placement.at = {100, 100};
  page.items.push_back(drawing);
  RulerWriter writer;
  const plot::Composition c = plot::compose(page, &writer);
  ASSERT_EQ(c.ink.strokes.size(), 3u);
  EXPECT_DOUBLE_EQ(c.ink.strokes[0][0].x, 20);
  EXPECT_DOUBLE_EQ(c.ink.strokes[0][1].x, 24);
  EXPECT_DOUBLE_EQ(c.ink.strokes[1][0].y, 38);
  expect_box(ink::Ink{"", {c.ink.strokes[2]}}, 100, 100, 110, 110);
  EXPECT_EQ(c.ink.text, "abcd\nab");
  EXPECT_TRUE(c.notes.empty());
  // Text without a writer is an error, not a silent blank.
  EXPECT_THROW(plot::compose(page, nullptr), std::invalid_argument);
}

TEST(Compose, NotesWhatReachesOffThePage) {
  plot::Page page;
  page.width_mm = 50;
  page.height_mm = 50;
  plot::PageItem drawing;
  drawing.drawing.source = "big";
  drawing.drawing.drawing.ink = square(0, 0, 10);
  drawing.drawing.placement.at = {45, 10};
  page.items.push_back(drawing);
  const plot::Composition c = plot::compose(page, nullptr);
  ASSERT_EQ(c.notes.size(), 1u);
  EXPECT_NE(c.notes[0].find("outside"), std::string::npos);
}

TEST(Compose, DrawingsAreOrderedFromWhereThePenIs) {
  plot::Page page;
  plot::PageItem drawing;
  drawing.drawing.source = "lines";
  for (int i = 9; i >= 0; --i)
    drawing.drawing.drawing.ink.strokes.push_back({{i * 10.0, 0, 0}, {i * 10.0 + 5, 0, 0}});
  drawing.drawing.placement.anchor = Placement::Anchor::kDocument;
  page.items.push_back(drawing);
  plot::Composition c = plot::compose(page, nullptr);
  EXPECT_LT(c.pen_up_after_mm, c.pen_up_before_mm);
  EXPECT_DOUBLE_EQ(c.ink.strokes[0][0].x, 0);
  page.items[0].drawing.order = plot::Order::kNone;
  c = plot::compose(page, nullptr);
  EXPECT_DOUBLE_EQ(c.ink.strokes[0][0].x, 90);
  EXPECT_DOUBLE_EQ(c.pen_up_after_mm, c.pen_up_before_mm);
}

std::string write_temp(const std::string& name, const std::string& content) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << content;
  return path;
}

TEST(PageJson, ReadsTextAndDrawings) {
  write_temp("plot_page_sq.gcode", "G0 X0 Y0\nG1 Z-1\nG1 X10\nG1 Y10\nG0 Z1\n");
  const plot::Page page = plot::parse_page(R"({"page": "A4", "items": [
      {"text": "hello", "at": [10, 20], "size": 3, "seed": 4, "engine": "font"},
      {"drawing": "plot_page_sq.gcode", "at": [50, 60], "scale": 2, "rotate": 90, "order": "2opt"}]})",
                                           ::testing::TempDir());
  EXPECT_DOUBLE_EQ(page.width_mm, 210);
  ASSERT_EQ(page.items.size(), 2u);
  EXPECT_EQ(page.items[0].kind, plot::PageItem::Kind::kText);
  EXPECT_DOUBLE_EQ(page.items[0].text.x_height_mm, 3);
  EXPECT_EQ(page.items[0].text.seed, 4u);
  const plot::PlacedDrawing& d = page.items[1].drawing;
  EXPECT_EQ(d.drawing.kind, plot::Drawing::Kind::kGcode);
  EXPECT_EQ(d.drawing.ink.strokes.size(), 1u);
  EXPECT_DOUBLE_EQ(d.placement.scale, 2);
  EXPECT_EQ(d.order, plot::Order::kTwoOpt);
}

TEST(PageJson, BadDescriptionsNameTheKey) {
  auto message = [](const std::string& json) {
    try {
      plot::parse_page(json, ".");
    } catch (const plot::PageError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(message("{").find("JSON"), std::string::npos);
  EXPECT_NE(message(R"({"items": 3})").find("items"), std::string::npos);
  EXPECT_NE(message(R"({"items": [{"text": "a", "at": [1]}]})").find("items[0].at"),
            std::string::npos);
  EXPECT_NE(message(R"({"items": [{"text": "a", "colour": 1}]})").find("items[0].colour"),
            std::string::npos);
  EXPECT_NE(message(R"({"items": [{"drawing": "x.svg", "text": "a"}]})").find("either"),
            std::string::npos);
  EXPECT_NE(message(R"({"page": "B9", "items": []})").find("B9"), std::string::npos);
  EXPECT_NE(message(R"({"items": [{"drawing": "x.svg", "order": "best"}]})").find("order"),
            std::string::npos);
  EXPECT_NE(message(R"({"items": [{"drawing": "x.svg", "scale": -1}]})").find("scale"),
            std::string::npos);
  EXPECT_THROW(plot::parse_page(R"({"items": [{"drawing": "/nonexistent.svg"}]})", "."),
               std::runtime_error);
}

TEST(Deviation, MeasuresBothWays) {
  const ink::Ink intended = square(0, 0, 10);
  ink::Ink drawn = square(0, 0, 10);
  ink::DeviationReport d = ink::measure_deviation(intended, drawn);
  EXPECT_NEAR(d.drawn_to_intended_max_mm, 0, 1e-9);
  ink::translate(drawn, 0.3, 0);
  d = ink::measure_deviation(intended, drawn);
  EXPECT_NEAR(d.drawn_to_intended_max_mm, 0.3, 1e-9);
  EXPECT_NEAR(d.intended_to_drawn_max_mm, 0.3, 1e-9);
  // A missing stroke shows only from the intended side.
  ink::Ink more = intended;
  more.strokes.push_back({{5, 30, 0}, {6, 30, 0}});
  d = ink::measure_deviation(more, intended);
  EXPECT_NEAR(d.drawn_to_intended_max_mm, 0, 1e-9);
  EXPECT_NEAR(d.intended_to_drawn_max_mm, 20, 1e-9);
}

}  // namespace
