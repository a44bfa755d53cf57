// penscript write without a machine: the dry run's files, and the errors a user meets first.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "command_run.h"
#include "ink/ink_json.h"
#include "temp_dir.h"

namespace {

namespace fs = std::filesystem;

using e2e::CommandRun;

CommandRun penscript(const std::string& args, const fs::path& dir) {
  return e2e::run_logged(std::string(PENSCRIPT_BIN) + " write " + args, dir / "log.txt");
}

class WriteCli : public ::testing::Test {
 protected:
  e2e::TempDir tmp_{"penscript-write-cli"};
  const fs::path dir_ = tmp_.path();
};

TEST_F(WriteCli, DryRunWritesPreviewGcodeAndJob) {
  CommandRun r =
      penscript("--dry-run 'Two words' --svg " + (dir_ / "p.svg").string() + " --gcode " +
                    (dir_ / "p.gcode").string() + " --job " + (dir_ / "p.json").string() +
                    " --ink " + (dir_ / "ink.json").string() + " --show-travel",
                dir_);
  ASSERT_EQ(r.rc, 0) << r.output;
  EXPECT_NE(r.output.find("1 lines on 1 A5 page"), std::string::npos) << r.output;
  std::ifstream svg(dir_ / "p.svg");
  std::string svg_text((std::istreambuf_iterator<char>(svg)), std::istreambuf_iterator<char>());
  EXPECT_NE(svg_text.find("stroke-dasharray"), std::string::npos);
  std::ifstream gcode(dir_ / "p.gcode");
  std::string first;
  std::getline(gcode, first);
  EXPECT_EQ(first.rfind("; penscript job", 0), 0u) << first;
  EXPECT_FALSE(ink::load_json((dir_ / "ink.json").string()).strokes.empty());
  EXPECT_TRUE(fs::file_size(dir_ / "p.json") > 100);
}

TEST_F(WriteCli, RefusesWhatCannotBeWrittenWithAClearMessage) {
  CommandRun empty = penscript("--dry-run '   '", dir_);
  EXPECT_NE(empty.rc, 0);
  EXPECT_NE(empty.output.find("no text to write"), std::string::npos) << empty.output;

  // Wider than the paper's machine (160 mm of X): refused before anything is sent, point named.
  CommandRun wide = penscript(
      "--dry-run --page A4 --margin 5 --x-height 4 "
      "'a line of text long enough to run off the side of the machine'",
      dir_);
  EXPECT_NE(wide.rc, 0);
  EXPECT_NE(wide.output.find("outside the X travel"), std::string::npos) << wide.output;
  EXPECT_NE(wide.output.find("mm on the page is at machine X:"), std::string::npos) << wide.output;

  CommandRun nowhere = penscript("'hello'", dir_);
  EXPECT_NE(nowhere.rc, 0);
  EXPECT_NE(nowhere.output.find("--port"), std::string::npos) << nowhere.output;

  CommandRun missing = penscript("--port /dev/ttyPENSCRIPT-none 'hello'", dir_);
  EXPECT_NE(missing.rc, 0);
  EXPECT_NE(missing.output.find("no such device"), std::string::npos) << missing.output;
}

}  // namespace
