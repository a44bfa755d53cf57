// End to end: `penscript write --port` gives a machine its profile's firmware settings. A
// `penscript vm` started with the default profile is written to with a calibrated profile, and
// its CONFIG listing then shows the profile's values; a profile the firmware refuses stops the
// job before anything moves, naming the setting and the key.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "child_process.h"
#include "command_run.h"
#include "line_reader.h"
#include "link/posix_io.h"
#include "temp_dir.h"

namespace {

namespace fs = std::filesystem;

using e2e::read_line;

// The machine's settings as CONFIG lists them, asked over the pseudo-terminal as a person would.
std::vector<std::string> listing(const std::string& pty) {
  const int fd = posix_io::open_serial(pty, 115200).fd;
  if (fd < 0) return {"cannot open " + pty};
  const std::string ask = "CONFIG\n";
  std::vector<std::string> lines;
  if (::write(fd, ask.data(), ask.size()) == static_cast<ssize_t>(ask.size())) {
    std::string buf;
    for (std::string l = read_line(fd, 30, buf); !l.empty(); l = read_line(fd, 30, buf)) {
      if (l.find('=') != std::string::npos) lines.push_back(l);
      if (l.rfind("OK", 0) == 0 || l.rfind("ERR", 0) == 0) break;
    }
  }
  close(fd);
  return lines;
}

bool listed(const std::vector<std::string>& lines, const std::string& setting) {
  for (const std::string& l : lines) {
    if (l == setting) return true;
  }
  return false;
}

using e2e::CommandRun;

class WriteConfig : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_EQ(vm_.start({PENSCRIPT_BIN, "vm", "--speed", "1000", "--start", "12,15,4"}), "");
    // Generous: the full binary (libtorch, ASan) can take many seconds to start when loaded.
    const std::string first = vm_.read_line(90);
    ASSERT_EQ(first.rfind("serial: /dev/pts/", 0), 0u) << "first line: " << first;
    pty_ = first.substr(8);
  }

  // The default profile with `changes` merged in, as a file.
  std::string profile(const nlohmann::json& changes) {
    std::ifstream in(std::string(PENSCRIPT_SOURCE_DIR) + "/profiles/default.json");
    nlohmann::json p = nlohmann::json::parse(in);
    p.merge_patch(changes);
    const fs::path path = dir_ / ("profile-" + std::to_string(++profiles_) + ".json");
    std::ofstream(path) << p.dump();
    return path.string();
  }

  CommandRun write(const std::string& profile_path) {
    return e2e::run_logged(std::string(PENSCRIPT_BIN) + " write --port " + pty_ + " --profile " +
                               profile_path + " --journal " + (dir_ / "journal.db").string() +
                               " --engine font --margin 40 'Hi'",
                           dir_ / "log.txt");
  }

  e2e::TempDir tmp_{"penscript-write-config"};
  const fs::path dir_ = tmp_.path();
  e2e::ChildProcess vm_;
  std::string pty_;
  int profiles_ = 0;
};

TEST_F(WriteConfig, TheProfilesSettingsReachTheMachine) {
  EXPECT_TRUE(listed(listing(pty_), "X.MAX_RATE=1150")) << "the VM starts with the default";
  const CommandRun ok =
      write(profile({{"axes", {{"x", {{"max_rate", 900}}}, {"y", {{"jerk", 250}}}}},
                     {"firmware", {{"compensate_backlash", true}, {"junction", "both"}}}}));
  ASSERT_EQ(ok.rc, 0) << ok.output;
  EXPECT_NE(ok.output.find("the profile's settings set"), std::string::npos) << ok.output;
  const std::vector<std::string> after = listing(pty_);
  EXPECT_TRUE(listed(after, "X.MAX_RATE=900"));
  EXPECT_TRUE(listed(after, "Y.JERK=250"));
  EXPECT_TRUE(listed(after, "X.BACKLASH=41")) << "0.12 mm at 339.65 steps/mm";
  EXPECT_TRUE(listed(after, "JUNCTION=BOTH"));

  // A value the firmware refuses: the job stops at connect, before the job is even announced;
  // that setting keeps its value (the lines pushed before the refused one did take effect).
  const CommandRun refused = write(profile({{"axes", {{"y", {{"max_rate", 50000}}}}}}));
  EXPECT_NE(refused.rc, 0) << refused.output;
  EXPECT_NE(refused.output.find("Y.MAX_RATE=50000"), std::string::npos) << refused.output;
  EXPECT_NE(refused.output.find("axes.y.max_rate"), std::string::npos) << refused.output;
  EXPECT_NE(refused.output.find("Nothing moved"), std::string::npos) << refused.output;
  EXPECT_EQ(refused.output.find("connected:"), std::string::npos) << refused.output;
  EXPECT_TRUE(listed(listing(pty_), "Y.MAX_RATE=1150"));
}

}  // namespace
