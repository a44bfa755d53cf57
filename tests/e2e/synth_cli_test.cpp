// penscript synth from the command line: the text given, or read from a file or standard input.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "command_run.h"
#include "ink/ink_json.h"
#include "temp_dir.h"

namespace {

namespace fs = std::filesystem;

class SynthCli : public ::testing::Test {
 protected:
  e2e::CommandRun synth(const std::string& args) {
    return e2e::run_logged(std::string(PENSCRIPT_BIN) + " synth --engine font " + args,
                           dir_ / "log.txt");
  }
  e2e::TempDir tmp_{"penscript-synth-cli"};
  const fs::path dir_ = tmp_.path();
};

TEST_F(SynthCli, ReadsTheTextFromAFileLineByLine) {
  // CRLF line ends, and the file's last newline starts no line of its own.
  std::ofstream(dir_ / "note.txt") << "Dear Anna,\r\nsee you soon\r\n";
  const std::string out = (dir_ / "note.json").string();
  e2e::CommandRun r = synth("--file " + (dir_ / "note.txt").string() + " -o " + out);
  ASSERT_EQ(r.rc, 0) << r.output;
  EXPECT_NE(r.output.find("2 line(s)"), std::string::npos) << r.output;
  EXPECT_EQ(ink::load_json(out).text, "Dear Anna,\r\nsee you soon\r\n");

  // The same from standard input, and the same ink (same seed).
  const std::string piped = (dir_ / "piped.json").string();
  e2e::CommandRun p =
      e2e::run_logged("printf 'Dear Anna,\\nsee you soon\\n' | " + std::string(PENSCRIPT_BIN) +
                          " synth --engine font -f - -o " + piped,
                      dir_ / "log.txt");
  ASSERT_EQ(p.rc, 0) << p.output;
  EXPECT_EQ(ink::load_json(piped).strokes.size(), ink::load_json(out).strokes.size());
}

TEST_F(SynthCli, RefusesNoTextBothTextAndFileAndAMissingFile) {
  const std::string out = " -o " + (dir_ / "x.json").string();
  e2e::CommandRun none = synth("''" + out);
  EXPECT_NE(none.rc, 0);
  EXPECT_NE(none.output.find("no text to write"), std::string::npos) << none.output;
  std::ofstream(dir_ / "t.txt") << "hello";
  e2e::CommandRun both = synth("hello --file " + (dir_ / "t.txt").string() + out);
  EXPECT_NE(both.rc, 0);
  EXPECT_NE(both.output.find("not both"), std::string::npos) << both.output;
  e2e::CommandRun missing = synth("--file " + (dir_ / "nope.txt").string() + out);
  EXPECT_NE(missing.rc, 0);
  EXPECT_NE(missing.output.find("cannot read"), std::string::npos) << missing.output;
  EXPECT_FALSE(fs::exists(dir_ / "x.json"));
}

}  // namespace
