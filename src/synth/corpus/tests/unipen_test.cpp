// The UNIPEN reader on small files made here: each keyword, both component numberings, broken
// files refused with file and line, the cleaning rules one by one, tokenisation undone, and the
// corpus writer deterministic.
#include "synth/corpus/unipen.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "synth/corpus/detokenize.h"
#include "synth/corpus/unipen_corpus.h"
#include "synth/corpus/unipen_lines.h"

namespace fs = std::filesystem;
using namespace synth::corpus;
using namespace synth::corpus::unipen;

namespace {

// A temporary UNIPEN release: DIR/data/8/<site>/... and DIR/include/<site>/...
struct Release {
  fs::path root;
  Release() {
    root = fs::temp_directory_path() /
           ("unipen-test-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
            "-" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(root);
    fs::create_directories(root / "data" / "8");
    fs::create_directories(root / "include");
  }
  ~Release() { fs::remove_all(root); }
  void write(const std::string& rel, const std::string& text) const {
    fs::create_directories((root / rel).parent_path());
    std::ofstream(root / rel) << text;
  }
  std::string include() const { return (root / "include").string(); }
};

// One stroke of handwriting-like ink: a run of loops `chars` characters long, each about one
// x-height (h units) tall and 1.4 x-heights wide, sampled at `rate` points per second, with an
// ascender every third loop so the tablet's up direction can be told.
std::string loops(int chars, double h, bool y_up, int x0 = 0, int points_per_char = 24) {
  std::ostringstream s;
  const double pi = std::acos(-1.0);
  for (int c = 0; c < chars; ++c) {
    for (int i = 0; i < points_per_char; ++i) {
      const double a = 2 * pi * i / points_per_char;
      double x = x0 + h * (1.4 * c + 0.7 * (1 - std::cos(a / 2)));
      double up = h * 0.5 * (1 - std::cos(a));  // 0..h above the baseline
      if (c % 3 == 0) up *= 2.2;                // an ascender
      const double y = y_up ? up : -up;
      s << long(std::lround(x)) << " " << long(std::lround(y + (y_up ? 0 : 5000))) << "\n";
    }
  }
  return s.str();
}

std::string site_doc(const std::string& extra = "") {
  return ".VERSION 1.0\n.COMMENT a test site\n  more comment text\n.X_POINTS_PER_INCH 254\n"
         ".Y_POINTS_PER_INCH 254\n.POINTS_PER_SECOND 100\n.COORD X Y\n" +
         extra;
}

}  // namespace

TEST(Detokenize, UndoesUnipenTokenisation) {
  EXPECT_EQ(detokenize("In my freshman year , I almost failed physics ."),
            "In my freshman year, I almost failed physics.");
  EXPECT_EQ(detokenize("I wasn ' t there"), "I wasn't there");
  EXPECT_EQ(detokenize("he ' s , she ' ll"), "he's, she'll");
  EXPECT_EQ(detokenize("call ( 709 ) now !"), "call (709) now!");
  EXPECT_EQ(detokenize("he said \" yes \" and left"), "he said \"yes\" and left");
  EXPECT_EQ(detokenize("it costs $ 5 , 20 %"), "it costs $5, 20%");
  EXPECT_EQ(detokenize("don't  touch: (this)"), "don't touch: (this)");  // already plain
}

TEST(UnipenReader, ReadsKeywordsIncludesAndSegments) {
  Release r;
  r.write("include/s/s.doc", site_doc());
  r.write("include/s/data/w1.dat",
          ".WRITER_ID alice\n.PEN_DOWN\n10 20\n11 21\n.PEN_UP\n12 22\n.DT 250\n.PEN_DOWN\n"
          "13 23\n\n14 24\n.X_POINTS_PER_MM 20\n.PEN_DOWN\n1 2\n");
  const std::string dat =
      ".VERSION 1.0\n.INCLUDE s/s.doc\n.INCLUDE s/data/w1.dat\n"
      ".SEGMENT TEXT 0-2 GOOD \"a \\\"b\\\" c\"\n.SEGMENT TEXT 1:1-3 ? \"x\"\n"
      ".SEGMENT TEXT 3 OK\n";
  File f = parse(dat, "w1-seg.dat", r.include());
  ASSERT_EQ(f.components.size(), 4u);
  EXPECT_TRUE(f.components[0].pen_down);
  EXPECT_FALSE(f.components[1].pen_down);
  EXPECT_EQ(f.components[0].writer, "alice");
  EXPECT_EQ(f.components[2].xy.size(), 2u);  // the blank line is not a sample
  EXPECT_DOUBLE_EQ(f.components[2].dt_before_ms, 250);
  EXPECT_DOUBLE_EQ(f.components[0].settings.x_points_per_mm, 10);  // 254 per inch
  EXPECT_DOUBLE_EQ(f.components[3].settings.x_points_per_mm, 20);  // changed mid-file
  EXPECT_DOUBLE_EQ(f.components[0].settings.points_per_second, 100);
  ASSERT_EQ(f.segments.size(), 3u);
  EXPECT_EQ(f.segments[0].text, "a \"b\" c");
  EXPECT_EQ(f.segments[0].quality, "GOOD");
  EXPECT_EQ(f.segments[1].ranges[0][0].point, 1);
  EXPECT_EQ(f.segments[2].quality, "OK");
  EXPECT_EQ(f.segments[2].text, "");
  EXPECT_EQ(f.segments[0].where, "w1-seg.dat:4");
}

TEST(UnipenReader, BothComponentNumberings) {
  Release r;
  r.write("include/s/data/w.dat",
          site_doc() +
              ".PEN_DOWN\n0 0\n1 1\n.PEN_UP\n2 2\n.PEN_DOWN\n3 3\n4 4\n5 5\n.PEN_UP\n"
              "6 6\n.PEN_DOWN\n7 7\n");
  File f = parse(".INCLUDE s/data/w.dat\n.SEGMENT TEXT 1-2 ? \"t\"\n", "x.dat", r.include());
  // Counting every block, 1-2 is the pen-up block 1 and the pen-down block 2.
  auto all = segment_strokes(f, f.segments[0], Numbering::AllBlocks);
  ASSERT_EQ(all.size(), 1u);
  EXPECT_EQ(all[0].xy.size(), 3u);
  // Counting pen-down blocks only, 1-2 is the second and third pen-down blocks.
  auto down = segment_strokes(f, f.segments[0], Numbering::PenDownOnly);
  ASSERT_EQ(down.size(), 2u);
  EXPECT_EQ(down[1].xy[0][0], 7);
  // A point range cuts the components it names (points counted from 0, the end inclusive).
  File g = parse(".INCLUDE s/data/w.dat\n.SEGMENT TEXT 2:1-2:1 ? \"t\"\n", "y.dat", r.include());
  auto cut = segment_strokes(g, g.segments[0], Numbering::AllBlocks);
  ASSERT_EQ(cut.size(), 1u);
  ASSERT_EQ(cut[0].xy.size(), 1u);
  EXPECT_EQ(cut[0].xy[0][0], 4);
  File h = parse(".INCLUDE s/data/w.dat\n.SEGMENT TEXT 3-9 ? \"t\"\n", "z.dat", r.include());
  EXPECT_THROW(segment_strokes(h, h.segments[0], Numbering::PenDownOnly), CorpusError);
}

TEST(UnipenReader, RefusesBrokenFilesWithFileAndLine) {
  Release r;
  auto message = [&](const std::string& text) {
    try {
      parse(text, "bad.dat", r.include());
    } catch (const CorpusError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(message(".PEN_DOWN\n1 2\n1 x\n"), "bad.dat:3: a sample must be numbers, not \"1 x\"");
  EXPECT_EQ(message(".PEN_DOWN\n7\n"), "bad.dat:2: a sample needs x and y, not \"7\"");
  EXPECT_EQ(message("\n.FROBNICATE 3\n"), "bad.dat:2: unknown keyword .FROBNICATE");
  EXPECT_EQ(message(".SEGMENT TEXT 3-1 OK \"x\"\n"),
            "bad.dat:1: the .SEGMENT range \"3-1\" runs backwards");
  EXPECT_EQ(message(".SEGMENT TEXT a-b OK \"x\"\n"),
            "bad.dat:1: a .SEGMENT range needs component numbers, not \"a\"");
  EXPECT_EQ(message(".SEGMENT TEXT 1 OK \"open\n"),
            "bad.dat:1: .SEGMENT's label has no closing quote");
  EXPECT_EQ(message(".INCLUDE nowhere.doc\n").rfind("bad.dat:1: .INCLUDE nowhere.doc: no such", 0),
            0u);
  EXPECT_EQ(message(".INCLUDE ../../etc/passwd\n"),
            "bad.dat:1: .INCLUDE ../../etc/passwd leaves the include folder");
  EXPECT_EQ(message(".X_POINTS_PER_INCH -3\n"),
            "bad.dat:1: .X_POINTS_PER_INCH must be a positive resolution");
  EXPECT_EQ(message(".COORD P Q\n"), "bad.dat:1: .COORD must begin with X Y, not \" P Q\"");
  // An include that includes itself stops at the depth limit instead of recursing forever.
  r.write("include/loop.doc", ".INCLUDE loop.doc\n");
  EXPECT_NE(message(".INCLUDE loop.doc\n").find("nested too deep"), std::string::npos);
}

TEST(UnipenReader, TimeColumnIsRead) {
  Release r;
  File f = parse(".COORD X Y T\n.PEN_DOWN\n1 2 1000\n3 4 1010\n", "t.dat", r.include());
  ASSERT_EQ(f.components[0].t.size(), 2u);
  EXPECT_EQ(f.components[0].t[1], 1010);
}

namespace {

// The loops as strokes of three characters each, the pen lifted between them.
std::vector<Component> line_strokes(int chars, bool y_up, double rate = 100) {
  Component c;
  c.settings.x_points_per_mm = c.settings.y_points_per_mm = 10;
  c.settings.points_per_second = rate;
  std::vector<Component> out;
  std::istringstream in(loops(chars, 25, y_up));
  for (double x, y; in >> x >> y;) {
    c.xy.push_back({x, y});
    if (c.xy.size() == 3 * 24) {
      out.push_back(c);
      c.xy.clear();
    }
  }
  if (!c.xy.empty()) out.push_back(c);
  return out;
}

}  // namespace

TEST(UnipenCleaning, KeepsALineNormalisedAndResampledInTime) {
  LineOptions o;
  o.rate_hz = 50;
  const auto strokes = line_strokes(12, /*y_up=*/false);
  CleanLine line = clean_line(strokes, "abcdef ghijk", "OK", false, o);
  ASSERT_EQ(line.drop, Drop::Kept) << drop_name(line.drop);
  // Four strokes of 72 samples at 100 Hz (0.71 s each); at 50 Hz 37 points a stroke, its last
  // point kept.
  EXPECT_NEAR(double(line.record.points.size()), 4 * 37, 2);
  EXPECT_EQ(line.record.points.back()[2], 1.0f);
  // Baseline at 0, y down: the loops rise to negative y.
  float min_y = 0;
  for (const auto& p : line.record.points) min_y = std::min(min_y, p[1]);
  EXPECT_LT(min_y, -2.0f);
  // Time stamps in the ink increase at the resampled rate.
  const auto& s = line.ink.strokes[0];
  EXPECT_NEAR(s[1].t - s[0].t, 0.02, 1e-9);
  for (size_t i = 1; i < s.size(); ++i) EXPECT_GT(s[i].t, s[i - 1].t);
}

// A line of capitals is the same ink as a line of small letters to the scale estimate: it comes
// out kCapitalsInXHeights taller, its capitals as tall as capitals beside small letters.
TEST(UnipenCleaning, ALineOfCapitalsStandsAtCapitalsHeight) {
  LineOptions o;
  const auto strokes = line_strokes(12, false);
  const CleanLine small = clean_line(strokes, "abcdef ghijk", "OK", false, o);
  const CleanLine capitals = clean_line(strokes, "ABCDEF GHIJK", "OK", false, o);
  ASSERT_EQ(small.drop, Drop::Kept) << drop_name(small.drop);
  ASSERT_EQ(capitals.drop, Drop::Kept) << drop_name(capitals.drop);
  EXPECT_NEAR(ink::bounds(capitals.ink).height() / ink::bounds(small.ink).height(),
              kCapitalsInXHeights, 1e-6);
}

TEST(UnipenCleaning, EachRuleDropsWithItsReason) {
  LineOptions o;
  const auto good = line_strokes(12, false);
  EXPECT_EQ(clean_line(good, "abcdef ghijk", "BAD", false, o).drop, Drop::LabelBad);
  auto one_stroke = good;
  for (size_t i = 1; i < one_stroke.size(); ++i)
    one_stroke[0].xy.insert(one_stroke[0].xy.end(), one_stroke[i].xy.begin(),
                            one_stroke[i].xy.end());
  one_stroke.resize(1);
  EXPECT_EQ(clean_line(one_stroke, "abcdef ghijk", "OK", false, o).drop, Drop::NoPenLifts);
  EXPECT_EQ(clean_line(good, "caf\xc3\xa9 noir ok", "OK", false, o).drop, Drop::NotPrintable);
  EXPECT_EQ(clean_line(good, "ab", "OK", false, o).drop, Drop::TooShort);
  EXPECT_EQ(clean_line({}, "abcdef ghijk", "OK", false, o).drop, Drop::NoInk);
  auto no_rate = good;
  no_rate[0].settings.points_per_second = 0;
  EXPECT_EQ(clean_line(no_rate, "abcdef ghijk", "OK", false, o).drop, Drop::NoRate);
  EXPECT_EQ(clean_line(line_strokes(12, false, 10), "abcdef ghijk", "OK", false, o).drop,
            Drop::TooSparse);
  // The same ink labelled with far more or far fewer characters than it holds.
  EXPECT_EQ(clean_line(good, std::string(60, 'a'), "OK", false, o).drop, Drop::TooNarrow);
  EXPECT_EQ(clean_line(line_strokes(40, false), "abcdefg", "OK", false, o).drop, Drop::TooWide);
  // A dot far below the line.
  auto stray = good;
  Component dot = stray[0];
  dot.xy = {{400, 5000 + 400}};  // at the end of the line, 16 x-heights below it
  stray.push_back(dot);
  EXPECT_EQ(clean_line(stray, "abcdef ghijk", "OK", false, o).drop, Drop::StrayPoints);
  // Two lines, one under the other.
  auto two = good;
  Component second = two[0];
  for (auto& p : second.xy) p[1] += 250;  // 10 x-heights lower
  two.push_back(second);
  EXPECT_EQ(clean_line(two, "abcdef ghijk abcdef ghijk", "OK", false, o).drop, Drop::NotOneLine);
}

TEST(UnipenCleaning, VotesTheTabletsUpDirection) {
  EXPECT_EQ(vote_y_down(line_strokes(12, false)), +1);
  EXPECT_EQ(vote_y_down(line_strokes(12, true)), -1);
  // A y-up line read as y-up comes out the same way up as a y-down line.
  LineOptions o;
  CleanLine up = clean_line(line_strokes(12, true), "abcdef ghijk", "OK", true, o);
  CleanLine down = clean_line(line_strokes(12, false), "abcdef ghijk", "OK", false, o);
  ASSERT_EQ(up.drop, Drop::Kept);
  ASSERT_EQ(down.drop, Drop::Kept);
  ASSERT_EQ(up.record.points.size(), down.record.points.size());
  for (size_t i = 0; i < up.record.points.size(); i += 17)
    EXPECT_NEAR(up.record.points[i][1], down.record.points[i][1],
                0.1);  // rounding of the raw units
}

TEST(UnipenCorpus, WritesSplitsByWriterDeterministically) {
  Release r;
  r.write("include/s/s.doc", site_doc());
  for (int w = 0; w < 12; ++w) {
    const std::string name = "w" + std::to_string(w);
    std::string pen = ".WRITER_ID " + name + "\n";
    // Three lines of three words, each word a stroke (components 0-2, 3-5, 6-8).
    for (int l = 0; l < 3; ++l)
      for (int word = 0; word < 3; ++word)
        pen += ".PEN_DOWN\n" + loops(4, 25, false, word * 200, 20);
    r.write("include/s/data/" + name + ".dat", pen);
    r.write(
        "data/8/s/" + name + ".dat",
        ".VERSION 1.0\n.INCLUDE s/s.doc\n.INCLUDE s/data/" + name +
            ".dat\n.SEGMENT TEXT 0-2 OK \"line one , ok\"\n.SEGMENT TEXT 3-5 BAD \"line two ok\"\n"
            ".SEGMENT TEXT 6-8 ? \"x\"\n");
  }
  r.write("data/8/s/broken.dat", ".INCLUDE s/s.doc\n.PEN_DOWN\n1 one\n");
  CorpusOptions o;
  o.root = r.root.string();
  o.out_dir = (r.root / "out").string();
  o.valid_fraction = 0.25;
  o.test_fraction = 0.25;
  o.sheet_dir = (r.root / "sheets").string();
  CorpusReport rep = build_corpus(o);
  ASSERT_EQ(rep.sites.size(), 1u);
  const SiteReport& s = rep.sites[0];
  EXPECT_EQ(s.files, 13u);
  EXPECT_EQ(s.broken_files, 1u);
  ASSERT_EQ(rep.errors.size(), 1u);
  EXPECT_NE(rep.errors[0].find("broken.dat:3"), std::string::npos);
  EXPECT_EQ(s.kept(), 12u);
  EXPECT_EQ(s.lines[size_t(Drop::LabelBad)], 12u);
  EXPECT_EQ(s.lines[size_t(Drop::TooShort)], 12u);
  EXPECT_EQ(rep.meta.train_lines + rep.meta.valid_lines + rep.meta.test_lines, 12u);
  EXPECT_GT(rep.meta.valid_lines, 0u);
  EXPECT_GT(rep.meta.test_lines, 0u);
  EXPECT_EQ(rep.meta.writers, 12u);
  auto read_all = [&](const std::string& name) {
    std::ifstream in(r.root / "out" / name);
    std::ostringstream b;
    b << in.rdbuf();
    return b.str();
  };
  const std::string train = read_all("train.jsonl"), meta = read_all("meta.json");
  EXPECT_NE(train.find("\"text\":\"line one, ok\""), std::string::npos);  // detokenised
  EXPECT_NE(meta.find("CC BY 4.0"), std::string::npos);
  EXPECT_TRUE(fs::exists(r.root / "sheets" / "s.svg"));
  // The same options write the same bytes.
  build_corpus(o);
  EXPECT_EQ(read_all("train.jsonl"), train);
  // No writer is in two splits.
  Meta m = read_meta((r.root / "out" / "meta.json").string());
  for (int w : m.valid_writers)
    EXPECT_EQ(std::count(m.test_writers.begin(), m.test_writers.end(), w), 0);
}

TEST(UnipenCorpus, RefusesAFolderThatIsNotARelease) {
  CorpusOptions o;
  o.root = fs::temp_directory_path().string() + "/no-such-unipen";
  o.out_dir = o.root + "/out";
  EXPECT_THROW(build_corpus(o), CorpusError);
}
