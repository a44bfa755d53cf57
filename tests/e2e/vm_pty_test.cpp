// End to end: `penscript vm --speed 50` in its own process, talked to over its pseudo-terminal
// exactly as a host talks to a Pico (raw termios, READY, HOME, MOVEs paced by FREE:), a handful of
// bad commands that must each get an ERR and move nothing, and the trace it writes compared with
// the figure that was sent: every point within one step plus the backlash.
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <deque>
#include <filesystem>
#include <regex>
#include <string>
#include <thread>
#include <vector>

#include "child_process.h"
#include "ink/ink_json.h"
#include "line_reader.h"
#include "link/posix_io.h"
#include "machine/profile.h"

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
using Path = std::vector<std::pair<double, double>>;  // paper mm

// Reads the machine's lines off the pty.
class Port {
 public:
  explicit Port(int fd) : fd_(fd) {}
  ~Port() { close(fd_); }
  void send(const std::string& line) {
    const std::string bytes = line + "\n";
    ASSERT_EQ(::write(fd_, bytes.data(), bytes.size()), static_cast<ssize_t>(bytes.size()));
  }
  // The next line, waiting up to timeout_s of wall time; "" if none.
  std::string next(double timeout_s = 15) { return e2e::read_line(fd_, timeout_s, buf_); }

 private:
  int fd_;
  std::string buf_;
};

// The port opened as the host opens a Pico's: raw, non-blocking, locked (link/posix_io.h).
int open_raw(const std::string& path) {
  return posix_io::open_serial(path, 115200).fd;
}

int field(const std::string& line, const std::string& key) {  // "FREE:" -> its number, or -1
  const size_t at = line.find(key);
  return at == std::string::npos ? -1 : std::atoi(line.c_str() + at + key.size());
}

// The figure: a circle and a square, in paper millimetres.
std::vector<Path> figure() {
  Path circle;
  for (int i = 0; i <= 120; ++i) {
    const double a = 2 * M_PI * i / 120;
    circle.push_back({30 + 10 * std::cos(a), 30 + 10 * std::sin(a)});
  }
  Path square = {{50, 20}, {70, 20}, {70, 40}, {50, 40}, {50, 20}};
  return {circle, square};
}

std::string move(const machine::Profile& p, double x, double y, bool down) {
  const double mx = x + p.page_offset_x_mm, my = y + p.page_offset_y_mm;
  const double z = down ? p.pen.down_z_mm + p.z_compensation.offset_at(mx, my) : p.pen.up_z_mm;
  return "MOVE X:" + std::to_string(std::lround(mx * p.axes[0].steps_per_mm())) +
         " Y:" + std::to_string(std::lround(my * p.axes[1].steps_per_mm())) +
         " Z:" + std::to_string(std::lround(z * p.axes[2].steps_per_mm()));
}

double distance_to_figure(double x, double y, const std::vector<Path>& paths) {
  double best = INFINITY;
  for (const Path& path : paths) {
    for (size_t i = 0; i + 1 < path.size(); ++i) {
      const double ax = path[i].first, ay = path[i].second;
      const double dx = path[i + 1].first - ax, dy = path[i + 1].second - ay;
      const double len2 = dx * dx + dy * dy;
      const double t =
          len2 > 0 ? std::fmax(0, std::fmin(1, ((x - ax) * dx + (y - ay) * dy) / len2)) : 0;
      best = std::fmin(best, std::hypot(x - ax - t * dx, y - ay - t * dy));
    }
  }
  return best;
}

TEST(VmEndToEnd, DrawsACircleAndASquareOverThePseudoTerminal) {
  const machine::Profile profile = machine::default_profile();
  char dir_template[] = "/tmp/penscript_vm_e2e_XXXXXX";
  ASSERT_NE(mkdtemp(dir_template), nullptr);
  const fs::path dir = dir_template;
  const std::string trace_path = (dir / "T.json").string();

  // Start near home so that homing is short; --speed 50 runs a minute of drawing in about a second.
  e2e::ChildProcess vm;
  ASSERT_EQ(
      vm.start({PENSCRIPT_BIN, "vm", "--speed", "50", "--trace", trace_path, "--start", "12,15,4"}),
      "");

  // Generous: the full penscript binary (libtorch, ASan) can take many seconds to start on a
  // loaded machine. The timeouts here are upper bounds, never expectations.
  const std::string first = vm.read_line(90);
  ASSERT_EQ(first.rfind("serial: /dev/pts/", 0), 0u) << "first line: " << first;
  const int fd = open_raw(first.substr(8));
  ASSERT_GE(fd, 0) << first;
  Port port(fd);

  const std::string banner = port.next(30);
  ASSERT_EQ(banner.rfind("READY PENSCRIPT", 0), 0u) << banner;
  const int capacity = field(banner, "QUEUE:");
  ASSERT_GT(capacity, 1);

  port.send("HOME");
  ASSERT_EQ(port.next().rfind("OK ID:1 ", 0), 0u);
  ASSERT_EQ(port.next(30).rfind("DONE ID:1 ", 0), 0u);

  // Streams lines, never more in flight than the free slots the machine last reported.
  int free_slots = capacity, in_flight = 0, dones = 0;
  std::vector<std::string> unexpected;
  auto take = [&](double timeout_s) {
    const std::string line = port.next(timeout_s);
    if (line.rfind("OK ID:", 0) == 0) {
      --in_flight;
      free_slots = field(line, "FREE:");
    } else if (line.rfind("DONE ID:", 0) == 0) {
      ++dones;
      free_slots = field(line, "FREE:");
    } else if (!line.empty()) {
      unexpected.push_back(line);
    }
    return !line.empty();
  };
  auto stream = [&](const std::vector<std::string>& lines) {
    for (const std::string& l : lines) {
      while (free_slots - in_flight <= 0) ASSERT_TRUE(take(30)) << "no reply while waiting to send";
      port.send(l);
      ++in_flight;
    }
  };
  auto drain = [&](int want_dones) {
    while (dones < want_dones || in_flight > 0) ASSERT_TRUE(take(30)) << dones << "/" << want_dones;
  };

  const std::vector<Path> fig = figure();
  std::vector<std::string> circle_moves, square_moves;
  for (size_t part = 0; part < fig.size(); ++part) {
    std::vector<std::string>& out = part == 0 ? circle_moves : square_moves;
    const Path& path = fig[part];
    out.push_back(move(profile, path[0].first, path[0].second, false));
    for (const auto& pt : path) out.push_back(move(profile, pt.first, pt.second, true));
    out.push_back(move(profile, path.back().first, path.back().second, false));
  }
  stream(circle_moves);
  drain(static_cast<int>(circle_moves.size()));
  ASSERT_TRUE(unexpected.empty()) << unexpected.front();

  // Bad lines at rest: each gets its ERR and nothing moves.
  port.send("STATUS");
  const std::string before = port.next();
  ASSERT_EQ(port.next().rfind("OK", 0), 0u);
  const std::vector<std::string> bad = {"MOVE X:99999999", "MOVE X:12a", "FROB 3", "MOVE",
                                        "MOVE X:1 X:2",    "MOVE Q:5"};
  for (const std::string& b : bad) {
    port.send(b);
    const std::string reply = port.next();
    EXPECT_EQ(reply.rfind("ERR ", 0), 0u) << b << " -> " << reply;
  }
  port.send("STATUS");
  EXPECT_EQ(port.next(), before);
  ASSERT_EQ(port.next().rfind("OK", 0), 0u);

  stream(square_moves);
  drain(static_cast<int>(circle_moves.size() + square_moves.size()));
  EXPECT_TRUE(unexpected.empty()) << unexpected.front();

  // The VM rewrites the trace once it is idle after drawing: wait for both strokes.
  ink::Ink trace;
  const auto end = Clock::now() + std::chrono::seconds(30);
  while (Clock::now() < end) {
    if (fs::exists(trace_path)) {
      trace = ink::load_json(trace_path);
      if (trace.strokes.size() >= 2) break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  ASSERT_EQ(trace.strokes.size(), 2u);

  const double step = 1 / profile.axes[0].steps_per_mm();
  const double tolerance =
      std::hypot(step + profile.axes[0].backlash_mm, step + profile.axes[1].backlash_mm);
  double worst = 0;
  for (const ink::Stroke& s : trace.strokes) {
    for (const ink::Point& p : s) worst = std::fmax(worst, distance_to_figure(p.x, p.y, fig));
  }
  EXPECT_LE(worst, tolerance);
  std::printf("worst distance of the trace from the figure: %.4f mm (allowed %.4f)\n", worst,
              tolerance);
  // ...and all of the figure was drawn: every vertex has ink near it.
  for (size_t part = 0; part < fig.size(); ++part) {
    for (const auto& v : fig[part]) {
      double nearest = INFINITY;
      for (const ink::Point& p : trace.strokes[part]) {
        nearest = std::fmin(nearest, std::hypot(p.x - v.first, p.y - v.second));
      }
      EXPECT_LE(nearest, tolerance) << "part " << part << " vertex " << v.first << "," << v.second;
    }
  }

  EXPECT_EQ(vm.terminate(), 0);
  fs::remove_all(dir);
}

}  // namespace
