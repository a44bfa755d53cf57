#include "bench/startup.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <stdexcept>

namespace bench {
namespace {

using Clock = std::chrono::steady_clock;

struct Sample {
  double ms = 0;
  double cpu_ms = 0;  // user + system: what the run costs on a busy machine too
  double max_rss_mb = 0;
};

double milliseconds(const timeval& t) {
  return double(t.tv_sec) * 1e3 + double(t.tv_usec) / 1e3;
}

[[noreturn]] void fail(const std::string& what) {
  throw std::runtime_error("bench startup: " + what + ": " + std::strerror(errno));
}

// One run: fork, exec, read its standard output (for `ready`), wait4. The time is from before
// fork() to the exit (or to `ready`); ru_maxrss is the child's peak resident set in KiB.
Sample run_once(const std::string& program, const StartupCommand& c) {
  int out[2];
  if (::pipe2(out, O_CLOEXEC) != 0) fail("pipe");
  std::vector<std::string> words{program};
  words.insert(words.end(), c.args.begin(), c.args.end());
  std::vector<char*> argv;
  for (std::string& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  const Clock::time_point start = Clock::now();
  const pid_t pid = ::fork();
  if (pid < 0) fail("fork");
  if (pid == 0) {  // only async-signal-safe calls until exec
    const int null = ::open("/dev/null", O_RDWR);
    ::dup2(null, 0);
    ::dup2(out[1], 1);
    ::dup2(null, 2);
    ::execv(program.c_str(), argv.data());
    ::_exit(127);
  }
  ::close(out[1]);
  Clock::time_point end{};
  std::string seen;
  char buffer[4096];
  for (;;) {
    const ssize_t n = ::read(out[0], buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    if (!c.ready.empty() && end == Clock::time_point{}) {
      seen.append(buffer, size_t(n));
      if (seen.find(c.ready) != std::string::npos) {
        end = Clock::now();
        ::kill(pid, SIGTERM);
      }
    }
  }
  ::close(out[0]);
  int status = 0;
  rusage usage{};
  while (::wait4(pid, &status, 0, &usage) < 0)
    if (errno != EINTR) fail("wait4");
  if (end == Clock::time_point{}) {
    if (!c.ready.empty())
      throw std::runtime_error("bench startup: `" + c.name + "` ended without printing '" +
                               c.ready + "'");
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
      throw std::runtime_error("bench startup: `" + c.name + "` failed (status " +
                               std::to_string(status) + ")");
    end = Clock::now();
  }
  Sample s;
  s.ms = std::chrono::duration<double, std::milli>(end - start).count();
  s.cpu_ms = milliseconds(usage.ru_utime) + milliseconds(usage.ru_stime);
  s.max_rss_mb = double(usage.ru_maxrss) / 1024.0;
  return s;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
}

}  // namespace

std::vector<StartupCommand> startup_commands(const std::string& out_dir) {
  return {
      {"--help", {"--help"}, ""},
      {"vm", {"vm"}, "serial: "},
      {"write --dry-run", {"write", "--dry-run", "--engine", "font", "Hello"}, ""},
      {"synth", {"synth", "--engine", "font", "Hello", "-o", out_dir + "/startup-synth.json"}, ""},
      {"synth --engine rnn",
       {"synth", "--engine", "rnn", "Hello", "-o", out_dir + "/startup-synth-rnn.json"},
       ""},
  };
}

nlohmann::json run_startup(const StartupOptions& o) {
  const std::vector<StartupCommand> commands =
      o.commands.empty() ? startup_commands(o.out_dir) : o.commands;
  std::vector<std::vector<Sample>> samples(commands.size());
  // Interleaved, so that a burst of load on a shared machine falls on every command alike.
  for (int run = 0; run < o.runs; ++run)
    for (size_t i = 0; i < commands.size(); ++i)
      samples[i].push_back(run_once(o.program, commands[i]));
  nlohmann::json list = nlohmann::json::array();
  for (size_t i = 0; i < commands.size(); ++i) {
    std::vector<double> ms, cpu, mb;
    for (const Sample& s : samples[i]) {
      ms.push_back(s.ms);
      cpu.push_back(s.cpu_ms);
      mb.push_back(s.max_rss_mb);
    }
    const double median_ms = median(ms), median_mb = median(mb);
    list.push_back({{"name", commands[i].name},
                    {"args", commands[i].args},
                    {"median_ms", median_ms},
                    {"min_ms", *std::min_element(ms.begin(), ms.end())},
                    {"max_ms", *std::max_element(ms.begin(), ms.end())},
                    {"median_cpu_ms", median(cpu)},
                    {"median_max_rss_mb", median_mb},
                    {"within_target", median_ms < o.target_ms && median_mb < o.target_mb}});
  }
  return {{"program", o.program},
          {"runs", o.runs},
          {"target_ms", o.target_ms},
          {"target_mb", o.target_mb},
          {"commands", list}};
}

}  // namespace bench
