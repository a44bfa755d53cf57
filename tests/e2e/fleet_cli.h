// What the end-to-end tests of a fleet share: penscript run to its end, merged letters queued,
// `penscript worker --vm` processes in the background, and what their logs say about each job.
#pragma once
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <map>
#include <sstream>
#include <string>

#include "command_run.h"

namespace e2e {

// Runs penscript with `args` (a shell command line's words); its exit status, and its stdout and
// stderr in `out`.
inline int penscript(const std::string& args, std::string* out = nullptr) {
  const std::string cmd = std::string(PENSCRIPT_BIN) + " " + args + " 2>&1";
  FILE* p = ::popen(cmd.c_str(), "r");
  if (!p) return -1;
  std::string text;
  char buf[4096];
  for (size_t n; (n = std::fread(buf, 1, sizeof buf, p)) > 0;) text.append(buf, n);
  const int st = ::pclose(p);
  if (out) *out = text;
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

// The CSV of `letters` rows, names N0, N1, ...: short and distinct, so letters differ a little.
inline std::string names_csv(int letters) {
  std::string csv = "name\n";
  for (int i = 0; i < letters; ++i) csv += "N" + std::to_string(i) + "\n";
  return csv;
}

// `penscript worker --vm ... --until-empty` in the background, its output into `log`; `extra`
// goes on its command line (the queue, say).
inline pid_t start_worker(const std::string& name, double speed, const std::string& log,
                          const std::string& extra) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    const std::string cmd = std::string(PENSCRIPT_BIN) + " worker --vm --vm-speed " +
                            std::to_string(speed) + " --until-empty --poll 0.2 --name " + name +
                            " " + extra + " > " + log + " 2>&1";
    ::execl("/bin/sh", "sh", "-c", ("exec " + cmd).c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  return pid;
}

// Its exit status, or -1 when a signal ended it.
inline int wait_for(pid_t pid) {
  int st = 0;
  ::waitpid(pid, &st, 0);
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

// How many of a worker log's lines begin "job ID (" and contain `what` (e.g. "): done"), by job.
inline std::map<int64_t, int> job_lines(const std::string& log, const std::string& what) {
  std::map<int64_t, int> out;
  std::istringstream in(log);
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("job ", 0) == 0 && line.find(what) != std::string::npos) {
      ++out[std::stoll(line.substr(4))];
    }
  }
  return out;
}

}  // namespace e2e
