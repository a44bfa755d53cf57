// A command run through the shell to its end, its stdout and stderr kept in a log file, for the
// end-to-end tests of `penscript write`.
#pragma once
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace e2e {

struct CommandRun {
  int rc;              // its exit status, or -1 if it did not exit (a signal)
  std::string output;  // stdout and stderr
};

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Runs `command` (a shell command line) with its output into `log`, which is kept for a failing
// test to show.
inline CommandRun run_logged(const std::string& command, const std::filesystem::path& log) {
  const int rc = std::system((command + " > '" + log.string() + "' 2>&1").c_str());
  return {WIFEXITED(rc) ? WEXITSTATUS(rc) : -1, slurp(log)};
}

}  // namespace e2e
