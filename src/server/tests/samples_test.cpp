// Sample checks and sample files: what is refused and why, and that files read back what export
// wrote.
#include "server/samples.h"

#include <gtest/gtest.h>

#include <cmath>

#include "ink/ink_json.h"

namespace {

using server::SampleError;

// A plausible handwritten line: one loopy stroke per word, each character 2.5 mm wide on an
// x-height of 2.5 mm with ascenders to 6 mm, `points` points per character.
ink::Ink line(const std::string& text, double width_per_char = 2.5, int points = 12) {
  ink::Ink ink;
  ink.text = text;
  double x = 0, t = 0;
  ink::Stroke stroke;
  for (char c : text) {
    if (c == ' ') {
      if (!stroke.empty()) ink.strokes.push_back(stroke);
      stroke.clear();
      x += width_per_char;
      continue;
    }
    for (int i = 0; i < points; ++i) {
      const double a = static_cast<double>(i) / points;
      const double y = i == points / 2 ? -6.0 : -1.25 - 1.25 * std::cos(2 * M_PI * a);
      stroke.push_back({x + a * width_per_char, y, t});
      t += 0.01;
    }
    x += width_per_char;
  }
  if (!stroke.empty()) ink.strokes.push_back(stroke);
  return ink;
}

std::string refusal(const ink::Ink& ink) {
  try {
    server::check_sample(ink);
  } catch (const SampleError& e) {
    return e.what();
  }
  return "";
}

TEST(CheckSample, APlausibleLineIsKept) {
  EXPECT_EQ(refusal(line("The quick brown fox jumps over the lazy dog.")), "");
  EXPECT_EQ(refusal(line("ill.", 1.2)), "");
  EXPECT_EQ(refusal(line("A")), "");
}

TEST(CheckSample, AnEmptyCanvasIsRefused) {
  ink::Ink ink;
  ink.text = "hello";
  EXPECT_NE(refusal(ink).find("the canvas is empty"), std::string::npos) << refusal(ink);
  ink.strokes.push_back({});
  EXPECT_NE(refusal(ink).find("the canvas is empty"), std::string::npos);
}

TEST(CheckSample, TooFewPointsAreRefused) {
  ink::Ink ink = line("hello world");
  ink.strokes = {{{0, 0, 0}, {10, -3, 0.1}, {20, 0, 0.2}, {27, -2, 0.3}}};
  const std::string why = refusal(ink);
  EXPECT_NE(why.find("too few points: 4"), std::string::npos) << why;
  EXPECT_NE(why.find("10 characters need at least 20"), std::string::npos) << why;
}

TEST(CheckSample, AWidthThatDoesNotFitTheTextIsRefused) {
  // A 44-character prompt of which one short word was written (slowly: points enough for all).
  ink::Ink part = line("fox", 2.5, 40);
  part.text = "The quick brown fox jumps over the lazy dog.";
  const std::string narrow = refusal(part);
  EXPECT_NE(narrow.find("too narrow for its text: 44 characters"), std::string::npos) << narrow;
  // A flat scribble: a long horizontal zigzag 0.2 mm tall.
  ink::Ink flat;
  flat.text = "hi";
  flat.strokes.emplace_back();
  for (int i = 0; i < 40; ++i) flat.strokes[0].push_back({i * 2.0, (i % 2) * 0.2, i * 0.01});
  const std::string wide = refusal(flat);
  EXPECT_NE(wide.find("too wide and flat"), std::string::npos) << wide;
}

TEST(CheckSample, TextMustBeOneNonEmptyLine) {
  ink::Ink ink = line("hello");
  ink.text = "  ";
  EXPECT_NE(refusal(ink).find("no text"), std::string::npos);
  ink.text = "hel\nlo";
  EXPECT_NE(refusal(ink).find("line break"), std::string::npos);
  ink = line(std::string(121, 'a'));
  EXPECT_NE(refusal(ink).find("at most 120"), std::string::npos) << refusal(ink);
}

TEST(StyleName, PlainNamesOnly) {
  EXPECT_NO_THROW(server::check_style_name("Ada_Lovelace-2"));
  for (const char* bad : {"", "../x", "a/b", " lead", "-x", "two words", ".hidden"})
    EXPECT_THROW(server::check_style_name(bad), SampleError) << bad;
  EXPECT_THROW(server::check_style_name(std::string(41, 'a')), SampleError);
}

TEST(SampleFile, ExportReadsBack) {
  const std::vector<ink::Ink> lines = {line("first line"), line("second one")};
  const std::string doc = server::export_samples("mine", lines);
  const std::vector<ink::Ink> back = server::read_sample_file("mine.json", doc);
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back[1].text, "second one");
  EXPECT_EQ(ink::point_count(back[0]), ink::point_count(lines[0]));
  EXPECT_NEAR(back[0].strokes[0][3].x, lines[0].strokes[0][3].x, 1e-3);
}

TEST(SampleFile, OneInkJsonLineAndItsText) {
  ink::Ink one = line("ink");
  auto back = server::read_sample_file("one.json", ink::to_json(one));
  ASSERT_EQ(back.size(), 1u);
  EXPECT_EQ(back[0].text, "ink");
  one.text.clear();
  EXPECT_THROW(server::read_sample_file("untitled.json", ink::to_json(one)), SampleError);
  back = server::read_sample_file("untitled.json", ink::to_json(one), "given");
  EXPECT_EQ(back[0].text, "given");
}

TEST(SampleFile, IamOnDbXmlIsScaledAndNeedsItsText) {
  std::string xml = "<WhiteboardCaptureSession><StrokeSet><Stroke>";
  for (int i = 0; i < 60; ++i) {
    xml += "<Point x=\"" + std::to_string(1000 + i * 40) + "\" y=\"" +
           std::to_string(2000 + static_cast<int>(100 * std::sin(i))) + "\" time=\"" +
           std::to_string(100.0 + i * 0.01) + "\"/>";
  }
  xml += "</Stroke></StrokeSet></WhiteboardCaptureSession>";
  try {
    server::read_sample_file("a01-000u-01.xml", xml);
    ADD_FAILURE() << "an IAM file without its text was read";
  } catch (const SampleError& e) {
    EXPECT_NE(std::string(e.what()).find("a01-000u-01.xml"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("does not hold its text"), std::string::npos);
  }
  auto lines = server::read_sample_file("a01-000u-01.xml", xml, "A MOVE to stop");
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_EQ(lines[0].text, "A MOVE to stop");
  EXPECT_EQ(ink::point_count(lines[0]), 60u);
  EXPECT_NEAR(ink::bounds(lines[0]).min_x, 0.0, 1e-9);  // moved to the corpus's frame (mm)
  EXPECT_LT(ink::bounds(lines[0]).height(), 20.0);
  // The same ink said to be capitals is taken to stand at capitals' height, not the x-height.
  const double small = ink::bounds(server::read_sample_file("s.xml", xml, "all small")[0]).height();
  const double capitals =
      ink::bounds(server::read_sample_file("c.xml", xml, "ALL CAPS")[0]).height();
  EXPECT_NEAR(capitals / small, 1.5, 1e-9);
  // IAM-OnDB's original XML names its text in <Transcription><TextLine text="...">.
  const std::string with_text =
      "<WhiteboardCaptureSession><Transcription><TextLine text=\"Ada &amp; Bob\" id=\"x\">"
      "</TextLine></Transcription>" +
      xml.substr(xml.find("<StrokeSet>"));
  EXPECT_EQ(server::read_sample_file("b.xml", with_text)[0].text, "Ada & Bob");
  // A whole form (several text lines over one stroke set) is not one line.
  const std::string form =
      "<Transcription><TextLine text=\"one\"/><TextLine text=\"two\"/>"
      "</Transcription>" +
      xml;
  EXPECT_THROW(server::read_sample_file("form.xml", form), SampleError);
}

TEST(SampleFile, BrokenFilesAreNamed) {
  try {
    server::read_sample_file("notes.txt", "hello there");
    ADD_FAILURE();
  } catch (const SampleError& e) {
    EXPECT_EQ(std::string(e.what()),
              "notes.txt: neither ink JSON nor IAM-OnDB XML (not valid JSON)");
  }
  EXPECT_THROW(server::read_sample_file("e.json", "  "), SampleError);
  EXPECT_THROW(server::read_sample_file("l.json", R"({"samples": []})"), SampleError);
  EXPECT_THROW(server::read_sample_file("s.json", R"({"text":"a","strokes":[[[0,"x"]]]})"),
               SampleError);
}

}  // namespace
