// The corpus format: records round-trip, broken files fail with the line, IAM-OnDB XML and ink
// JSON read into the same records, and the generator is deterministic and splits by writer.
#include "synth/corpus/corpus.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <set>
#include <sstream>

#include "ink/ink_json.h"
#include "synth/corpus/generate.h"

using namespace synth::corpus;
using ::testing::HasSubstr;

namespace {

// Per process: CTest runs each test in a process of its own, two at a time, and two tests that
// wrote the same word list raced (one read it while the other rewrote it).
std::string temp_path(const std::string& name) {
  return ::testing::TempDir() + "/penscript_corpus_" + std::to_string(::getpid()) + "_" + name;
}

void write_file(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream b;
  b << in.rdbuf();
  return b.str();
}

TEST(CorpusRecord, RoundTripsWithThreeDecimals) {
  Record r{"Hi \"you\"", 17, "EMSAllure", {{0.12345f, -1.5f, 0}, {2, 0.0004f, 1}}};
  std::string line = to_json_line(r);
  EXPECT_EQ(line.find('\n'), std::string::npos);
  EXPECT_THAT(line, HasSubstr("[0.123,-1.5,0]"));
  Record back = parse_json_line(line);
  EXPECT_EQ(back.text, r.text);
  EXPECT_EQ(back.writer, 17);
  EXPECT_EQ(back.font, "EMSAllure");
  ASSERT_EQ(back.points.size(), 2u);
  EXPECT_FLOAT_EQ(back.points[0][0], 0.123f);
  EXPECT_FLOAT_EQ(back.points[1][1], 0.0f);
  EXPECT_FLOAT_EQ(back.points[1][2], 1.0f);
}

TEST(CorpusRecord, BrokenRecordsSayWhat) {
  EXPECT_THROW(parse_json_line("{"), CorpusError);
  EXPECT_THROW(parse_json_line("[]"), CorpusError);
  EXPECT_THROW(parse_json_line(R"({"points":[]})"), CorpusError);                    // no text
  EXPECT_THROW(parse_json_line(R"({"text":"a","points":[[1,2]]})"), CorpusError);    // 2 values
  EXPECT_THROW(parse_json_line(R"({"text":"a","points":[[1,2,5]]})"), CorpusError);  // eos 5
  EXPECT_THROW(parse_json_line(R"({"text":"a","points":[[1,"x",1]]})"), CorpusError);
  EXPECT_THROW(parse_json_line(R"({"text":"a","points":[[1,2,0]]})"), CorpusError);  // open stroke
  EXPECT_THROW(parse_json_line(R"({"text":"a","writer":"x","points":[]})"), CorpusError);
}

TEST(CorpusFile, ReaderNamesTheBrokenLine) {
  std::string path = temp_path("broken.jsonl");
  write_file(path, R"({"text":"a","points":[[0,0,1]]})"
                   "\n\n"
                   R"({"text":"b","points":[[0,0,1]]})"
                   "\n{not json\n");
  try {
    read_corpus(path);
    FAIL() << "no error";
  } catch (const CorpusError& e) {
    EXPECT_THAT(e.what(), HasSubstr(path + ":4:"));
  }
  CorpusReader reader(path);
  Record r;
  ASSERT_TRUE(reader.next(r));
  EXPECT_EQ(r.text, "a");
  ASSERT_TRUE(reader.next(r));  // the blank line is skipped
  EXPECT_EQ(r.text, "b");
  EXPECT_EQ(reader.line_number(), 3u);
  EXPECT_THROW(reader.next(r), CorpusError);
  EXPECT_THROW(read_corpus("/nonexistent/x.jsonl"), CorpusError);
  std::remove(path.c_str());
}

TEST(CorpusInk, RecordsAndInkConvertBothWays) {
  ink::Ink ink;
  ink.text = "ab";
  ink.strokes = {{{0, 0, 0}, {1, 1, 0.01}}, {{2, 0, 0.1}}};
  Record r = record_from_ink(ink, 3, "F");
  ASSERT_EQ(r.points.size(), 3u);
  EXPECT_EQ(r.points[0][2], 0.0f);
  EXPECT_EQ(r.points[1][2], 1.0f);
  EXPECT_EQ(r.points[2][2], 1.0f);
  ink::Ink back = ink_from_record(r);
  ASSERT_EQ(back.strokes.size(), 2u);
  EXPECT_EQ(back.strokes[0].size(), 2u);
  auto off = to_offsets(r);
  EXPECT_FLOAT_EQ(off[1][0], 1);
  EXPECT_FLOAT_EQ(off[2][0], 1);
  EXPECT_FLOAT_EQ(off[2][1], -1);

  std::string path = temp_path("ink.json");
  ink::save_json(ink, path);
  Record from_file = read_ink_json(path, 5);
  EXPECT_EQ(from_file.text, "ab");
  EXPECT_EQ(from_file.points.size(), 3u);
  write_file(path, "{\"strokes\": 3}");
  EXPECT_THROW(read_ink_json(path), CorpusError);
  std::remove(path.c_str());
}

const char* kIamXml = R"(<?xml version="1.0" encoding="ISO-8859-1"?>
<WhiteboardCaptureSession>
  <WhiteboardDescription><SensorLocation corner="top_left"/></WhiteboardDescription>
  <StrokeSet>
    <Stroke colour="black" start_time="10.0" end_time="10.2">
      <Point x="1000" y="2000" time="10.00"/>
      <Point x="1010" y="1990" time="10.01"/>
      <Point x="1020" y="2000" time="10.02"/>
    </Stroke>
    <Stroke colour="black" start_time="10.5" end_time="10.6">
      <Point x="1100" y="1950" time="10.50"/>
      <Point x="1100" y="2000" time="10.60"/>
    </Stroke>
  </StrokeSet>
</WhiteboardCaptureSession>)";

TEST(IamOnDb, ReadsStrokesPointsAndTime) {
  ink::Ink ink = parse_iam_ondb_xml(kIamXml);
  ASSERT_EQ(ink.strokes.size(), 2u);
  EXPECT_EQ(ink.strokes[0].size(), 3u);
  EXPECT_DOUBLE_EQ(ink.strokes[0][1].x, 1010);
  EXPECT_NEAR(ink.strokes[1][1].t, 0.6, 1e-9);  // seconds from the first point
  normalize_line(ink, 2.5);
  auto box = ink::bounds(ink);
  EXPECT_NEAR(box.min_x, 0, 1e-9);
  EXPECT_GT(box.max_y, -0.5);  // the lowest ink lies at about the baseline
  EXPECT_LT(box.max_y, 2.0);
}

TEST(IamOnDb, BrokenFilesNameStrokeAndPoint) {
  EXPECT_THROW(parse_iam_ondb_xml("<a/>"), CorpusError);
  EXPECT_THROW(parse_iam_ondb_xml("<StrokeSet><Stroke>"), CorpusError);
  EXPECT_THROW(parse_iam_ondb_xml("<StrokeSet></StrokeSet>"), CorpusError);
  try {
    parse_iam_ondb_xml(
        "<StrokeSet><Stroke><Point x=\"1\" y=\"2\"/><Point x=\"q\" y=\"2\"/></Stroke></StrokeSet>",
        "line.xml");
    FAIL() << "no error";
  } catch (const CorpusError& e) {
    EXPECT_THAT(e.what(), HasSubstr("line.xml: stroke 1 point 2"));
  }
  EXPECT_THROW(parse_iam_ondb_xml("<StrokeSet><Point x=\"1\" y=\"2\"/></StrokeSet>"), CorpusError);
  EXPECT_THROW(parse_iam_ondb_xml("<StrokeSet><Stroke><Point x=\"1\"/></Stroke></StrokeSet>"),
               CorpusError);
  EXPECT_THROW(read_iam_ondb_xml("/nonexistent.xml"), CorpusError);
  try {  // a quote that never ends: not well-formed XML, named by file and line
    parse_iam_ondb_xml("<StrokeSet>\n<Stroke><Point x=\"1 y='2'/></Stroke></StrokeSet>", "q.xml");
    FAIL() << "no error";
  } catch (const CorpusError& e) {
    EXPECT_THAT(e.what(), HasSubstr("q.xml: line 2: "));
  }
  try {  // a <Point> directly in the <StrokeSet>, named by its line
    parse_iam_ondb_xml("<StrokeSet>\n\n<Point x=\"1\" y=\"2\"/></StrokeSet>", "p.xml");
    FAIL() << "no error";
  } catch (const CorpusError& e) {
    EXPECT_THAT(e.what(), HasSubstr("p.xml: line 3: a <Point> outside any <Stroke>"));
  }
  // Attributes by whole name, either quote, spaces around '='.
  const ink::Ink ink = parse_iam_ondb_xml(
      "<StrokeSet><Stroke><Point xx=\"9\" x = '3' y=\"4\" time=\"1\"/></Stroke></StrokeSet>");
  ASSERT_EQ(ink.strokes.size(), 1u);
  ASSERT_EQ(ink.strokes[0].size(), 1u);
  EXPECT_DOUBLE_EQ(ink.strokes[0][0].x, 3);
  EXPECT_DOUBLE_EQ(ink.strokes[0][0].y, 4);
}

TEST(IamOnDb, TextFromItsTranscriptionAndFormsRefused) {
  const std::string xml = kIamXml;
  const size_t set = xml.find("<StrokeSet>"), set_end = xml.find("</StrokeSet>") + 12;
  const std::string strokes = xml.substr(set, set_end - set);
  EXPECT_EQ(parse_iam_ondb_xml(strokes).text, "");  // a line-stroke file has no text
  const ink::Ink ink = parse_iam_ondb_xml(
      "<Session><Transcription><TextLine text=\"Ada &amp; B&#246;b\"/></Transcription>" + strokes +
      "</Session>");
  EXPECT_EQ(ink.text,
            "Ada & B\xC3\xB6"
            "b");  // entities decoded by the XML parser, as UTF-8
  try {
    parse_iam_ondb_xml(
        "<Session><TextLine text=\"one\"/><TextLine text=\"two\"/>" + strokes + "</Session>",
        "form.xml");
    FAIL() << "a form was read as one line";
  } catch (const CorpusError& e) {
    EXPECT_THAT(e.what(), HasSubstr("form.xml: the file holds 2 lines of a form"));
  }
}

// A small word list keeps the test fast (the full dictionary is 100k words).
std::string small_word_list() {
  std::string path = temp_path("words.txt");
  std::string text;
  const char* base[] = {"apple", "river", "stone", "quiet", "jump",
                        "zebra", "vivid", "box",   "yak",   "kept"};
  for (int i = 0; i < 20; ++i)
    for (const char* b : base)
      text += std::string(b) + std::string(1, static_cast<char>('a' + i)) + "\n";
  write_file(path, text);
  return path;
}

CorpusOptions small_corpus(const std::string& dir) {
  CorpusOptions o;
  o.words_path = small_word_list();
  o.out_dir = temp_path(dir);
  o.lines = 12;
  o.writers = 6;
  o.seed = 7;
  o.min_chars = 6;
  o.max_chars = 14;
  return o;
}

TEST(CorpusGenerator, DeterministicFromTheSeedAndSplitByWriter) {
  CorpusOptions o = small_corpus("gen_a");
  CorpusStats a = generate_corpus(o);
  EXPECT_EQ(a.meta.train_lines + a.meta.valid_lines, 12u);
  std::string train_a = read_file(o.out_dir + "/train.jsonl");
  generate_corpus(o);
  EXPECT_EQ(read_file(o.out_dir + "/train.jsonl"), train_a);
  CorpusOptions other = o;
  other.seed = 8;
  other.out_dir = temp_path("gen_b");
  generate_corpus(other);
  EXPECT_NE(read_file(other.out_dir + "/train.jsonl"), train_a);

  auto train = read_corpus(o.out_dir + "/train.jsonl");
  auto valid = read_corpus(o.out_dir + "/valid.jsonl");
  ASSERT_FALSE(valid.empty());
  std::set<int> train_writers, valid_writers;
  for (auto& r : train) {
    train_writers.insert(r.writer);
    EXPECT_FALSE(r.text.empty());
    ASSERT_FALSE(r.points.empty());
    EXPECT_EQ(r.points.back()[2], 1.0f);
  }
  for (auto& r : valid) valid_writers.insert(r.writer);
  for (int w : valid_writers)
    EXPECT_EQ(train_writers.count(w), 0u) << "writer " << w << " is in both";
  Meta m = read_meta(o.out_dir + "/meta.json");
  EXPECT_EQ(m.seed, 7u);
  EXPECT_EQ(m.train_lines, train.size());
  EXPECT_EQ(std::set<int>(m.valid_writers.begin(), m.valid_writers.end()), valid_writers);
}

TEST(CorpusGenerator, HoldoutFontOnlyInValidation) {
  CorpusOptions o = small_corpus("gen_holdout");
  o.fonts = {"HersheyScripts", "HersheyFutural", "EMSAllure"};
  o.holdout_font = "emsallure";  // names are matched without case
  generate_corpus(o);
  bool seen_in_valid = false;
  for (auto& r : read_corpus(o.out_dir + "/train.jsonl")) EXPECT_NE(r.font, "EMSAllure");
  for (auto& r : read_corpus(o.out_dir + "/valid.jsonl"))
    seen_in_valid = seen_in_valid || r.font == "EMSAllure";
  EXPECT_TRUE(seen_in_valid);
  Meta m = read_meta(o.out_dir + "/meta.json");
  EXPECT_EQ(m.holdout_font, "EMSAllure");
  EXPECT_EQ(m.fonts.size(), 2u);
  o.holdout_font = "NoSuchFont";
  EXPECT_THROW(generate_corpus(o), std::invalid_argument);
}

// normalize_line brings a line of unknown size to the corpus's scale: corpus lines blown up to
// tablet units and moved come back at about their own size.
TEST(NormalizeLine, CorpusLinesOfUnknownSizeComeBackAtTheirSize) {
  CorpusOptions o = small_corpus("normalize");
  o.lines = 60;
  o.writers = 12;
  o.min_chars = 14;
  o.max_chars = 30;
  generate_corpus(o);
  std::vector<double> ratios;
  for (const auto& r : read_corpus(o.out_dir + "/train.jsonl")) {
    const ink::Ink original = ink_from_record(r);
    ink::Ink tablet = original;
    for (auto& s : tablet.strokes)
      for (auto& p : s) p = {p.x * 40 + 100, p.y * 40 + 300, p.t};
    normalize_line(tablet, o.x_height_mm);
    const double h = ink::bounds(original).height();
    ASSERT_GT(h, 0);
    ratios.push_back(ink::bounds(tablet).height() / h);
  }
  ASSERT_GT(ratios.size(), 20u);
  std::sort(ratios.begin(), ratios.end());
  const double median = ratios[ratios.size() / 2];
  EXPECT_GT(median, 0.87);
  EXPECT_LT(median, 1.13);
}

TEST(NormalizeLine, MostlyCapitalsCountsLowerCaseAgainstCapitalsAndDigits) {
  EXPECT_TRUE(mostly_capitals("ABCDE FGHIJ"));
  EXPECT_TRUE(mostly_capitals("TEL 0171 555 2368"));
  EXPECT_TRUE(mostly_capitals("DEAR MOM, xo"));   // 2 of 9 lower case
  EXPECT_FALSE(mostly_capitals("NASA said so"));  // 6 of 10 lower case
  EXPECT_FALSE(mostly_capitals("Hello World"));
  EXPECT_FALSE(mostly_capitals("... ,;!"));  // no letters at all: nothing to correct
}

// The text decides the scale of the same ink: capitals stand 1.5 x-heights tall, not one.
TEST(NormalizeLine, TextLineOfCapitalsIsEnlargedToCapitalsHeight) {
  ink::Ink ink;
  for (int i = 0; i < 8; ++i)  // block letters: a stem and three bars, 2 units wide, 3 tall
    ink.strokes.push_back({{4.0 * i, 0, 0},
                           {4.0 * i, -3, 0},
                           {4.0 * i + 2, -3, 0},
                           {4.0 * i, -1.5, 0},
                           {4.0 * i + 2, -1.5, 0},
                           {4.0 * i, 0, 0},
                           {4.0 * i + 2, 0, 0}});
  ink::Ink plain = ink, lower = ink, capitals = ink;
  normalize_line(plain, 2.5);
  normalize_text_line(lower, "efefefef", 2.5);
  normalize_text_line(capitals, "EFEFEFEF", 2.5);
  const double h = ink::bounds(plain).height();
  ASSERT_GT(h, 0);
  EXPECT_DOUBLE_EQ(ink::bounds(lower).height(), h);
  EXPECT_NEAR(ink::bounds(capitals).height() / h, kCapitalsInXHeights, 1e-9);
  EXPECT_NEAR(ink::bounds(capitals).max_y, ink::bounds(plain).max_y * kCapitalsInXHeights, 1e-9);
}

TEST(CorpusMeta, BrokenMetaThrows) {
  std::string path = temp_path("meta.json");
  write_file(path, "{\"seed\": 1}");
  EXPECT_THROW(read_meta(path), CorpusError);
  write_file(path, "nope");
  EXPECT_THROW(read_meta(path), CorpusError);
  std::remove(path.c_str());
}

}  // namespace
