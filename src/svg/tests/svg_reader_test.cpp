#include "svg/svg_reader.h"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using svg::read_svg;
using svg::SvgError;
using svg::SvgReading;

// A document in millimetres: 100 x 100 user units on a 100 mm page, so user units are mm.
std::string doc(const std::string& body) {
  return "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"100mm\" height=\"100mm\" viewBox=\"0 0 "
         "100 100\">" +
         body + "</svg>";
}

SvgReading read(const std::string& body) {
  return read_svg(doc(body));
}

void expect_point(const ink::Point& p, double x, double y, double eps = 1e-9) {
  EXPECT_NEAR(p.x, x, eps) << "y " << p.y;
  EXPECT_NEAR(p.y, y, eps) << "x " << p.x;
}

void expect_on_circle(const ink::Stroke& s, double cx, double cy, double r, double eps = 1e-9) {
  for (const ink::Point& p : s) EXPECT_NEAR(std::hypot(p.x - cx, p.y - cy), r, eps);
}

TEST(SvgReader, Line) {
  SvgReading r = read(R"(<line x1="1" y1="2" x2="30" y2="40" stroke="black"/>)");
  ASSERT_EQ(r.ink.strokes.size(), 1u);
  ASSERT_EQ(r.ink.strokes[0].size(), 2u);
  expect_point(r.ink.strokes[0][0], 1, 2);
  expect_point(r.ink.strokes[0][1], 30, 40);
  EXPECT_EQ(r.shapes_drawn, 1u);
}

TEST(SvgReader, PolylineAndPolygon) {
  SvgReading r = read(R"(<polyline points="0,0 10,0 10,10" stroke="#000" fill="none"/>
                         <polygon points="20 20, 30 20 ,25 30" style="stroke:red"/>)");
  ASSERT_EQ(r.ink.strokes.size(), 2u);
  EXPECT_EQ(r.ink.strokes[0].size(), 3u);
  ASSERT_EQ(r.ink.strokes[1].size(), 4u);  // closed: back to the first point
  expect_point(r.ink.strokes[1][3], 20, 20);
  EXPECT_THROW(read(R"(<polyline points="0,0 10" stroke="black"/>)"), SvgError);
  EXPECT_THROW(read(R"(<polygon points="0,0 a b" stroke="black"/>)"), SvgError);
}

TEST(SvgReader, Rect) {
  SvgReading r = read(R"(<rect x="10" y="20" width="30" height="40" stroke="black" fill="none"/>)");
  ASSERT_EQ(r.ink.strokes.size(), 1u);
  const ink::Stroke& s = r.ink.strokes[0];
  ASSERT_EQ(s.size(), 5u);
  expect_point(s[0], 10, 20);
  expect_point(s[1], 40, 20);
  expect_point(s[2], 40, 60);
  expect_point(s[3], 10, 60);
  expect_point(s[4], 10, 20);
  EXPECT_TRUE(read(R"(<rect width="0" height="5" stroke="black"/>)").ink.strokes.empty());
}

TEST(SvgReader, RoundedRectCorners) {
  SvgReading r = read(R"(<rect x="0" y="0" width="40" height="20" rx="5" stroke="black"/>)");
  const ink::Stroke& s = r.ink.strokes.at(0);
  expect_point(s.front(), 5, 0);
  expect_point(s.back(), 5, 0);
  ink::Box b = ink::bounds(r.ink);
  EXPECT_NEAR(b.min_x, 0, 1e-9);
  EXPECT_NEAR(b.max_x, 40, 1e-9);
  EXPECT_NEAR(b.max_y, 20, 1e-9);
  // The top-right corner is a quarter circle about (35, 5); no point is outside the rounded shape.
  for (const ink::Point& p : s) {
    if (p.x > 35 && p.y < 5) {
      EXPECT_NEAR(std::hypot(p.x - 35, p.y - 5), 5, 1e-9);
    }
    EXPECT_GT(std::hypot(p.x - 0, p.y - 0), 5 * (std::sqrt(2.0) - 1) - 0.03);  // corner cut off
  }
  // ry alone sets rx too; radii beyond half the side are clamped.
  SvgReading e = read(R"(<rect width="10" height="10" ry="50" stroke="black"/>)");
  expect_on_circle(e.ink.strokes.at(0), 5, 5, 5, 0.02);
}

TEST(SvgReader, CircleAndEllipse) {
  SvgReading r = read(R"(<circle cx="50" cy="40" r="10" stroke="black"/>
                         <ellipse cx="20" cy="20" rx="10" ry="5" stroke="black"/>)");
  ASSERT_EQ(r.ink.strokes.size(), 2u);
  expect_on_circle(r.ink.strokes[0], 50, 40, 10);
  expect_point(r.ink.strokes[0].front(), 60, 40);
  expect_point(r.ink.strokes[0].back(), 60, 40);
  for (const ink::Point& p : r.ink.strokes[1]) {
    EXPECT_NEAR((p.x - 20) * (p.x - 20) / 100 + (p.y - 20) * (p.y - 20) / 25, 1, 1e-9);
  }
  ink::Box b = ink::bounds(r.ink);
  EXPECT_NEAR(b.max_x, 60, 1e-9);
  EXPECT_NEAR(b.min_x, 10, 1e-9);
}

TEST(SvgReader, PathCommands) {
  SvgReading r = read(R"(<path d="M10 10 h20 v20 h-20 z m40 0 c0 10 10 10 10 0 s10 -10 10 0
                                  q5 10 10 0 t10 0 a5 5 0 0 1 10 0" stroke="black"/>)");
  ASSERT_EQ(r.ink.strokes.size(), 2u);
  expect_point(r.ink.strokes[0].back(), 10, 10);
  expect_point(r.ink.strokes[1].front(), 50, 10);
  expect_point(r.ink.strokes[1].back(), 100, 10);
  EXPECT_THROW(read(R"(<path d="M10 10 L" stroke="black"/>)"), SvgError);
}

TEST(SvgReader, EachTransform) {
  struct Case {
    const char* transform;
    double x, y;  // where (10, 0) lands
  } cases[] = {
      {"translate(5 7)", 15, 7},           {"scale(2 3)", 20, 0}, {"rotate(90)", 0, 10},
      {"rotate(180 10 5)", 10, 10},        {"skewY(45)", 10, 10}, {"matrix(0 1 -1 0 3 4)", 3, 14},
      {"skewX(45) translate(0 2)", 12, 2},
  };
  for (const Case& c : cases) {
    SvgReading r = read(
        std::string("<line x1=\"0\" y1=\"0\" x2=\"10\" y2=\"0\" stroke=\"black\" transform=\"") +
        c.transform + "\"/>");
    ASSERT_EQ(r.ink.strokes.size(), 1u) << c.transform;
    expect_point(r.ink.strokes[0][1], c.x, c.y);
  }
  EXPECT_THROW(read(R"svg(<line x2="10" stroke="black" transform="rotate(1 2)"/>)svg"), SvgError);
}

TEST(SvgReader, GroupTransformsNestAndStylesInherit) {
  SvgReading r = read(R"svg(<g transform="translate(10 10)" stroke="black">
                           <g transform="scale(2)"><line x1="1" y1="1" x2="2" y2="1"/></g>
                           <line x1="0" y1="0" x2="1" y2="0" transform="rotate(90)"/>
                           <line x1="0" y1="0" x2="1" y2="0" stroke="none"/>
                         </g>)svg");
  ASSERT_EQ(r.ink.strokes.size(), 2u);
  expect_point(r.ink.strokes[0][0], 12, 12);
  expect_point(r.ink.strokes[0][1], 14, 12);
  expect_point(r.ink.strokes[1][1], 10, 11);
  EXPECT_EQ(r.invisible_skipped, 1u);
}

TEST(SvgReader, ViewBoxAndUnits) {
  struct Case {
    const char* size;
    double mm_per_unit;
  } cases[] = {
      {R"(width="200mm" height="200mm")", 2},
      {R"(width="10cm" height="10cm")", 1},
      {R"(width="1in" height="1in")", 0.254},
      {R"(width="72pt" height="72pt")", 0.254},
      {R"(width="96px" height="96px")", 0.254},
      {R"(width="96" height="96")", 0.254},
      {R"(width="1in")", 0.254},  // height follows from the viewBox's aspect
      {"", 25.4 / 96},            // no size: the viewBox is in pixels
  };
  for (const Case& c : cases) {
    const std::string svg =
        std::string("<svg xmlns=\"http://www.w3.org/2000/svg\" ") + c.size +
        R"( viewBox="0 0 100 100"><line x1="0" y1="0" x2="100" y2="50" stroke="black"/></svg>)";
    SvgReading r = read_svg(svg);
    ASSERT_EQ(r.ink.strokes.size(), 1u) << c.size;
    expect_point(r.ink.strokes[0][1], 100 * c.mm_per_unit, 50 * c.mm_per_unit, 1e-9);
    EXPECT_NEAR(r.width_mm, 100 * c.mm_per_unit, 1e-9) << c.size;
    EXPECT_NEAR(r.height_mm, 100 * c.mm_per_unit, 1e-9) << c.size;
  }
}

TEST(SvgReader, ViewBoxOffsetAndAspectRatio) {
  // A 100 x 50 viewBox starting at (-50, -25) on a 100 mm square page: meet scales by 1 and centres
  // vertically (25 mm down).
  const char* line = R"(<line x1="-50" y1="-25" x2="50" y2="25" stroke="black"/>)";
  auto with = [&](const std::string& par) {
    return read_svg(std::string(R"(<svg width="100mm" height="100mm" viewBox="-50 -25 100 50" )") +
                    par + ">" + line + "</svg>");
  };
  SvgReading meet = with("");
  expect_point(meet.ink.strokes.at(0)[0], 0, 25);
  expect_point(meet.ink.strokes.at(0)[1], 100, 75);
  SvgReading none = with(R"(preserveAspectRatio="none")");
  expect_point(none.ink.strokes.at(0)[1], 100, 100);
  SvgReading top = with(R"(preserveAspectRatio="xMinYMin meet")");
  expect_point(top.ink.strokes.at(0)[0], 0, 0);
  SvgReading slice = with(R"(preserveAspectRatio="xMidYMid slice")");
  expect_point(slice.ink.strokes.at(0)[0], -50, 0);
  EXPECT_THROW(with(R"(preserveAspectRatio="middle")"), SvgError);
}

TEST(SvgReader, NoViewBoxMeansPixels) {
  SvgReading r = read_svg(
      R"(<svg width="96" height="48"><line x1="0" y1="0" x2="96" y2="0" stroke="k"/></svg>)");
  expect_point(r.ink.strokes.at(0)[1], 25.4, 0);
  EXPECT_NEAR(r.height_mm, 12.7, 1e-9);
  // Lengths with units inside the drawing are converted to user units.
  SvgReading u = read(R"(<line x1="0" y1="0" x2="1in" y2="0" stroke="black"/>)");
  expect_point(u.ink.strokes.at(0)[1], 96, 0);  // 1in is 96 user units; here a unit is a mm
}

TEST(SvgReader, FilledShapesWithoutStrokeAreCountedNotDrawn) {
  const std::string body = R"(<rect width="10" height="10"/><circle r="3" fill="red"/>
                              <circle r="3" fill="none"/><rect width="5" height="5" stroke="blue"/>)";
  SvgReading r = read(body);
  EXPECT_EQ(r.ink.strokes.size(), 1u);
  EXPECT_EQ(r.filled_skipped, 2u);
  EXPECT_EQ(r.invisible_skipped, 1u);
  ASSERT_FALSE(r.notes.empty());
  EXPECT_NE(r.notes[0].find("2 filled shapes"), std::string::npos) << r.notes[0];
  svg::SvgReadOptions outlines;
  outlines.outline_fills = true;
  EXPECT_EQ(read_svg(doc(body), outlines).ink.strokes.size(), 3u);
}

TEST(SvgReader, StyleAttributeAndCssClasses) {
  SvgReading r = read(R"(<style>/* pens */ .pen { stroke: #000; fill: none } #off { stroke: none }
                                 line.thin { stroke-width: 0 } g > path { stroke: red }</style>
                         <path class="pen" d="M0 0 L1 1"/>
                         <path class="pen" id="off" d="M0 0 L1 1"/>
                         <path d="M0 0 L1 1" fill="none" style="stroke: black"/>
                         <path d="M0 0 L1 1" stroke="black" style="stroke:none"/>
                         <line class="pen thin" x2="3"/>
                         <path d="M0 0 L1 1" stroke="black" style="display:none"/>
                         <g style="visibility:hidden"><path d="M0 0 L1 1" stroke="black"/></g>)");
  EXPECT_EQ(r.ink.strokes.size(), 2u);
  bool noted = false;
  for (const std::string& n : r.notes) noted = noted || n.find("CSS") != std::string::npos;
  EXPECT_TRUE(noted);  // the "g > path" rule is beyond what is understood, and says so
}

TEST(SvgReader, UseAndSymbolsAndDefs) {
  SvgReading r = read(R"(<defs><line id="l" x1="0" y1="0" x2="5" y2="0"/></defs>
                         <symbol id="s"><circle cx="0" cy="0" r="1"/></symbol>
                         <use href="#l" x="10" y="10" stroke="black"/>
                         <use xlink:href="#s" x="50" y="50" stroke="black" xmlns:xlink="http://www.w3.org/1999/xlink"/>
                         <use href="#missing"/>)");
  ASSERT_EQ(r.ink.strokes.size(), 2u);
  expect_point(r.ink.strokes[0][0], 10, 10);
  expect_point(r.ink.strokes[0][1], 15, 10);
  expect_on_circle(r.ink.strokes[1], 50, 50, 1);
  // A reference loop is refused, not followed forever.
  EXPECT_THROW(read(R"(<g id="a" stroke="black"><line x2="1"/><use href="#a"/></g>)"), SvgError);
}

TEST(SvgReader, UseFanOutIsRefusedWithinItsBudget) {
  // 15 levels of 10 <use> each: 10^15 elements to draw from a 3 kB file.
  std::string defs = R"(<path id="l0" d="M0 0 L1 1" stroke="black"/>)";
  for (int level = 1; level <= 15; ++level) {
    defs += "<g id=\"l" + std::to_string(level) + "\">";
    for (int i = 0; i < 10; ++i) defs += "<use href=\"#l" + std::to_string(level - 1) + "\"/>";
    defs += "</g>";
  }
  svg::SvgReadOptions small;
  small.max_visits = 5000;
  const std::string svg = R"(<svg xmlns="http://www.w3.org/2000/svg"><defs>)" + defs +
                          R"(</defs><use href="#l15"/></svg>)";
  try {
    svg::read_svg(svg, small);
    FAIL() << "the fan-out was read";
  } catch (const svg::SvgError& e) {
    EXPECT_NE(std::string(e.what()).find("more than 5000 elements to draw"), std::string::npos)
        << e.what();
  }
  // Three levels (1000 lines) are within it.
  const std::string three = R"(<svg xmlns="http://www.w3.org/2000/svg"><defs>)" + defs +
                            R"(</defs><use href="#l3"/></svg>)";
  EXPECT_EQ(svg::read_svg(three, small).ink.strokes.size(), 1000u);
}

TEST(SvgReader, EntityExpansionIsBoundedAtAFewTimesTheFile) {
  // 300 kB of references to a 1 kB entity: 100 MB expanded, refused long before.
  std::string refs;
  for (int i = 0; i < 1000; ++i) refs += "&e;";
  std::string paths;
  for (int i = 0; i < 100; ++i) paths += "<path stroke=\"black\" d=\"" + refs + "\"/>";
  std::string entity;
  for (int i = 0; i < 100; ++i) entity += "M0 0 L1 1 ";
  const std::string svg = "<?xml version=\"1.0\"?><!DOCTYPE svg [<!ENTITY e \"" + entity +
                          "\">]><svg xmlns=\"http://www.w3.org/2000/svg\">" + paths + "</svg>";
  try {
    svg::read_svg(svg);
    FAIL() << "the entities were expanded";
  } catch (const svg::SvgError& e) {
    EXPECT_NE(std::string(e.what()).find("amplification"), std::string::npos) << e.what();
  }
  // An entity used as Illustrator uses one, for a namespace, is fine.
  const std::string named =
      R"(<?xml version="1.0"?><!DOCTYPE svg [<!ENTITY ns "http://www.w3.org/2000/svg">]>)"
      R"(<svg xmlns="&ns;"><line x2="5" stroke="black"/></svg>)";
  EXPECT_EQ(svg::read_svg(named).ink.strokes.size(), 1u);
}

TEST(SvgReader, TextAndImagesAreNotedNotDrawn) {
  SvgReading r = read(
      R"(<text x="1" y="1" stroke="black">hi</text><image href="a.png" width="5" height="5"/>)");
  EXPECT_TRUE(r.ink.strokes.empty());
  EXPECT_EQ(r.text_skipped, 1u);
  EXPECT_EQ(r.images_skipped, 1u);
  EXPECT_EQ(r.notes.size(), 2u);
}

TEST(SvgReader, NestedSvgIsAViewport) {
  SvgReading r = read(R"(<svg x="10" y="10" width="20" height="20" viewBox="0 0 2 2">
                           <line x1="0" y1="0" x2="2" y2="2" stroke="black"/></svg>)");
  expect_point(r.ink.strokes.at(0)[0], 10, 10);
  expect_point(r.ink.strokes.at(0)[1], 30, 30);
}

int error_line(const std::string& svg, const svg::SvgReadOptions& options = {}) {
  try {
    read_svg(svg, options);
  } catch (const svg::SvgError& e) {
    EXPECT_GT(std::string(e.what()).size(), 10u);
    return e.line;
  }
  ADD_FAILURE() << "accepted: " << svg.substr(0, 80);
  return -1;
}

TEST(SvgReader, MalformedFilesAreRefusedWithALine) {
  EXPECT_EQ(error_line("<svg>\n<line x2='1' stroke='black'>\n</svg>"), 3);  // mismatched tag
  EXPECT_EQ(error_line(""), 1);
  EXPECT_EQ(error_line("not xml at all"), 1);
  EXPECT_EQ(error_line("<html><body/></html>"), 1);  // not an SVG
  EXPECT_EQ(error_line("<svg viewBox='0 0 0 10'/>"), 1);
  EXPECT_EQ(error_line("<svg viewBox='0 0 10'/>"), 1);
  EXPECT_EQ(error_line("<svg width='ten'/>"), 1);
  EXPECT_EQ(error_line("<svg>\n\n<circle r='-1' stroke='black'/></svg>"), 3);
  EXPECT_EQ(error_line("<svg><rect width='-1' height='1' stroke='black'/></svg>"), 1);
  EXPECT_EQ(error_line("<svg>\n<path d='M 0 0 L 1e400 0' stroke='black'/></svg>"), 2);
  // A transform that throws the drawing a million kilometres away.
  EXPECT_GT(error_line("<svg><line x2='1' stroke='k' transform='scale(1e12)'/></svg>"), 0);
}

TEST(SvgReader, HugeFilesAreRefusedByTheLimits) {
  svg::SvgReadOptions small;
  small.max_bytes = 1000;
  EXPECT_EQ(error_line(doc(std::string(2000, ' ')), small), 0);
  svg::SvgReadOptions few;
  few.max_elements = 50;
  std::string many;
  for (int i = 0; i < 60; ++i) many += "<g/>";
  EXPECT_GT(error_line(doc(many), few), 0);
  // Nesting a thousand deep.
  std::string deep;
  for (int i = 0; i < 1000; ++i) deep += "<g>";
  for (int i = 0; i < 1000; ++i) deep += "</g>";
  EXPECT_GT(error_line(doc(deep)), 0);
  // Points after flattening: a fine tolerance on a huge circle.
  svg::SvgReadOptions points;
  points.max_points = 1000;
  EXPECT_THROW(read_svg(doc(R"(<circle r="5000" stroke="black"/>)"), points), SvgError);
  // The billion laughs: entity expansion is bounded by Expat.
  const std::string laughs =
      "<?xml version='1.0'?><!DOCTYPE svg [<!ENTITY a 'aaaaaaaaaa'>"
      "<!ENTITY b '&a;&a;&a;&a;&a;&a;&a;&a;&a;&a;'><!ENTITY c '&b;&b;&b;&b;&b;&b;&b;&b;&b;&b;'>"
      "<!ENTITY d '&c;&c;&c;&c;&c;&c;&c;&c;&c;&c;'><!ENTITY e '&d;&d;&d;&d;&d;&d;&d;&d;&d;&d;'>"
      "<!ENTITY f '&e;&e;&e;&e;&e;&e;&e;&e;&e;&e;'><!ENTITY g '&f;&f;&f;&f;&f;&f;&f;&f;&f;&f;'>"
      "<!ENTITY h '&g;&g;&g;&g;&g;&g;&g;&g;&g;&g;'><!ENTITY i '&h;&h;&h;&h;&h;&h;&h;&h;&h;&h;'>]>"
      "<svg><desc>&i;</desc></svg>";
  EXPECT_THROW(read_svg(laughs), SvgError);
}

TEST(SvgReader, TheTestCardReads) {
  SvgReading r = svg::load_svg(std::string(PENSCRIPT_PLOT_DATA) + "/test-card.svg");
  EXPECT_NEAR(r.width_mm, 100, 1e-9);
  EXPECT_NEAR(r.height_mm, 100, 1e-9);
  EXPECT_GT(r.ink.strokes.size(), 20u);
  EXPECT_EQ(r.filled_skipped, 0u);
  ink::Box b = ink::bounds(r.ink);
  EXPECT_GE(b.min_x, 0);
  EXPECT_LE(b.max_x, 100);
  EXPECT_GE(b.min_y, 0);
  EXPECT_LE(b.max_y, 100);
  EXPECT_THROW(svg::load_svg("/nonexistent.svg"), SvgError);
}

}  // namespace
