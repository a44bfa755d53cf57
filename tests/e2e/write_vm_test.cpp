// End to end: `penscript write --vm` on a paragraph, through the real serial path (the VM on a
// pseudo-terminal), and the VM's drawn trace compared with the intended ink stroke by stroke.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <regex>

#include "command_run.h"
#include "ink/ink_json.h"
#include "machine/profile.h"

namespace {

namespace fs = std::filesystem;

double segment_distance(const ink::Point& p, const ink::Point& a, const ink::Point& b) {
  const double dx = b.x - a.x, dy = b.y - a.y, len2 = dx * dx + dy * dy;
  double t = len2 == 0 ? 0 : ((p.x - a.x) * dx + (p.y - a.y) * dy) / len2;
  t = std::max(0.0, std::min(1.0, t));
  return std::hypot(p.x - a.x - t * dx, p.y - a.y - t * dy);
}

double distance_to(const ink::Point& p, const ink::Stroke& s) {
  if (s.size() == 1) return std::hypot(p.x - s[0].x, p.y - s[0].y);
  double best = INFINITY;
  for (size_t i = 0; i + 1 < s.size(); ++i)
    best = std::min(best, segment_distance(p, s[i], s[i + 1]));
  return best;
}

// The larger of the two one-sided distances: every point of each near the other.
double hausdorff(const ink::Stroke& a, const ink::Stroke& b) {
  double worst = 0;
  for (const ink::Point& p : a) worst = std::max(worst, distance_to(p, b));
  for (const ink::Point& p : b) worst = std::max(worst, distance_to(p, a));
  return worst;
}

TEST(WriteE2E, ParagraphOnTheVirtualMachineIsDrawnAsIntended) {
  const fs::path dir =
      fs::temp_directory_path() / ("penscript-write-e2e-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string profile_path = std::string(PENSCRIPT_SOURCE_DIR) + "/profiles/default.json";
  const machine::Profile profile = machine::load_profile(profile_path);
  // The paper's machine as shipped: 0.12 mm of gear backlash on every axis, which the VM
  // simulates and the firmware does not compensate here.
  ASSERT_GT(profile.axes[0].backlash_mm, 0);
  ASSERT_GT(profile.axes[1].backlash_mm, 0);

  // A 68 mm wide column (A5 with 40 mm margins), so the paragraph wraps onto several lines.
  const std::string cmd = std::string(PENSCRIPT_BIN) + " write --vm --vm-speed 1000 --profile " +
                          profile_path + " --margin 40 --ink " + (dir / "ink.json").string() +
                          " --trace " + (dir / "trace.json").string() + " --svg " +
                          (dir / "page.svg").string() + " 'Ink on paper, one stroke at a time.'";
  const e2e::CommandRun run = e2e::run_logged(cmd, dir / "log.txt");
  const std::string& log = run.output;
  ASSERT_EQ(run.rc, 0) << log;

  const ink::Ink intended = ink::load_json((dir / "ink.json").string());
  const ink::Ink drawn = ink::load_json((dir / "trace.json").string());
  EXPECT_NE(intended.text.find('\n'), std::string::npos)
      << "the paragraph should wrap: " << intended.text;

  // Tolerance: per axis the backlash plus half a step of rounding, on X and Y at once, plus the
  // trace's 0.01 mm point merging.
  const double step_x = 1 / profile.axes[0].steps_per_mm(),
               step_y = 1 / profile.axes[1].steps_per_mm();
  const double tol =
      std::hypot(profile.axes[0].backlash_mm + step_x, profile.axes[1].backlash_mm + step_y) + 0.01;
  ASSERT_EQ(drawn.strokes.size(), intended.strokes.size()) << "every stroke drawn, none extra\n"
                                                           << log;
  double worst = 0;
  for (size_t i = 0; i < intended.strokes.size(); ++i) {
    const ink::Stroke& want = intended.strokes[i];
    const ink::Stroke& got = drawn.strokes[i];
    ASSERT_FALSE(got.empty());
    // In order: the i-th drawn stroke starts where the i-th intended one does.
    EXPECT_LE(std::hypot(got.front().x - want.front().x, got.front().y - want.front().y), tol)
        << "stroke " << i;
    const double d = hausdorff(want, got);
    EXPECT_LE(d, tol) << "stroke " << i;
    worst = std::max(worst, d);
  }

  // The command reports the job: every move done, and how long it took on the machine.
  std::smatch m;
  ASSERT_TRUE(std::regex_search(
      log, m, std::regex(R"((\d+) of (\d+) moves done in ([0-9:]+) \(machine time\))")))
      << log;
  EXPECT_EQ(m[1].str(), m[2].str());
  std::smatch planned;
  ASSERT_TRUE(std::regex_search(log, planned, std::regex(R"((\d+) moves, [0-9.]+ mm pen-down)")))
      << log;
  EXPECT_EQ(planned[1].str(), m[2].str());
  // The job ends with the home check, and nothing was lost on a machine without faults.
  EXPECT_NE(log.find("home check: no steps lost (X 0, Y 0, Z 0)"), std::string::npos) << log;
  std::cout << "strokes " << intended.strokes.size() << ", moves " << m[2] << ", job time " << m[3]
            << " (machine), worst stroke distance " << worst << " mm, tolerance " << tol << " mm\n";
  fs::remove_all(dir);
}

// A motor that skips steps on the virtual machine: the job is written, and the home check after
// it names the axes that lost steps and exits with 4.
TEST(WriteE2E, AMotorSkippingStepsIsReportedByTheHomeCheck) {
  const fs::path dir =
      fs::temp_directory_path() / ("penscript-write-skip-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string cmd = std::string(PENSCRIPT_BIN) + " write --vm --vm-speed 1000 --journal " +
                          (dir / "journal.db").string() +
                          " --vm-faults skip=0.001,seed=1 --margin 40 'minimum'";
  const e2e::CommandRun run = e2e::run_logged(cmd, dir / "log.txt");
  const std::string& log = run.output;
  EXPECT_EQ(run.rc, 4) << log;
  EXPECT_TRUE(std::regex_search(log, std::regex(R"(home check: .*[XYZ] lost \d+ steps)"))) << log;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(
      log, m, std::regex(R"((\d+) of (\d+) moves done in ([0-9:]+) \(machine time\))")))
      << log;
  EXPECT_EQ(m[1].str(), m[2].str()) << "the job itself was written to the end";
  fs::remove_all(dir);
}

}  // namespace
