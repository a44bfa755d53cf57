#include "synth/rnn/adapt_process.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <optional>
#include <stdexcept>
#include <string>

#include "synth/rnn/adapt_wire.h"
#include "synth/rnn/torch_helper.h"

extern char** environ;

namespace synth::rnn {
namespace {

using nlohmann::json;

[[noreturn]] void fail_errno(const std::string& what) {
  throw std::runtime_error("post-training: " + what + ": " + std::strerror(errno));
}

// The request in an unlinked temporary file that becomes the child's standard input: nothing is
// written to a pipe that a child which died at start-up has left (SIGPIPE in the server), and the
// child can read it whole before it answers.
struct RequestFile {
  FILE* file = std::tmpfile();
  explicit RequestFile(const std::string& text) {
    if (!file) fail_errno("cannot create a temporary file for the request");
    if (std::fwrite(text.data(), 1, text.size(), file) != text.size() || std::fflush(file) != 0)
      fail_errno("cannot write the request");
    std::rewind(file);
  }
  ~RequestFile() { std::fclose(file); }
  RequestFile(const RequestFile&) = delete;
  RequestFile& operator=(const RequestFile&) = delete;
  int fd() const { return fileno(file); }
};

// The running helper: its answers come on `out`. Destroyed while it runs (an exception in
// `progress`), it is killed and reaped, so no child outlives the call.
class Child {
 public:
  Child(const std::string& path, int stdin_fd) {
    int fds[2];
    if (::pipe2(fds, O_CLOEXEC) != 0) fail_errno("cannot create a pipe");
    out_ = fds[0];
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, stdin_fd, 0);
    posix_spawn_file_actions_adddup2(&actions, fds[1], 1);
    // Nothing else of the server's (its listening socket, the database) goes to the child
    // (glibc 2.34+).
    posix_spawn_file_actions_addclosefrom_np(&actions, 3);
    posix_spawnattr_t attr;
    posix_spawnattr_init(&attr);
    // SIGTERM (cancel) is held until the helper has its handler (it unblocks it then), so a cancel
    // during its start-up is a cancel, not a kill. SIGPIPE is the default again: a helper whose
    // server has gone ends at its next answer rather than training for nobody.
    sigset_t mask, defaults;
    sigemptyset(&mask);
    sigaddset(&mask, SIGTERM);
    sigemptyset(&defaults);
    sigaddset(&defaults, SIGPIPE);
    sigaddset(&defaults, SIGTERM);
    sigaddset(&defaults, SIGINT);
    posix_spawnattr_setsigmask(&attr, &mask);
    posix_spawnattr_setsigdefault(&attr, &defaults);
    posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);
    std::string arg0 = path, arg1 = "adapt-job";
    char* argv[] = {arg0.data(), arg1.data(), nullptr};
    const int rc = ::posix_spawn(&pid_, path.c_str(), &actions, &attr, argv, environ);
    posix_spawnattr_destroy(&attr);
    posix_spawn_file_actions_destroy(&actions);
    ::close(fds[1]);
    if (rc != 0) {
      ::close(out_);
      errno = rc;
      fail_errno("cannot start " + path);
    }
  }
  ~Child() {
    if (pid_ > 0) {
      ::kill(pid_, SIGKILL);
      wait();
    }
    ::close(out_);
  }
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;

  int out() const { return out_; }
  void cancel() { ::kill(pid_, SIGTERM); }
  // Waits for the child to end; its wait status.
  int wait() {
    int status = 0;
    while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
    }
    pid_ = -1;
    return status;
  }

 private:
  pid_t pid_ = -1;
  int out_ = -1;
};

std::string how_it_ended(int status) {
  if (WIFSIGNALED(status))
    return "was killed by signal " + std::to_string(WTERMSIG(status)) + " (" +
           strsignal(WTERMSIG(status)) + ")";
  return "exited with status " + std::to_string(WEXITSTATUS(status));
}

}  // namespace

AdaptResult adapt_in_helper(const AdaptOptions& options, const std::vector<StyleSample>& samples,
                            const std::function<void(const AdaptProgress&)>& progress,
                            const std::atomic<bool>* cancel) {
  const std::string helper = torch_helper_path();
  const RequestFile request(request_to_json({options, samples}).dump());
  Child child(helper, request.fd());
  std::optional<AdaptResult> result;
  std::optional<json> error;
  bool cancelled = false;
  std::string buffer;
  for (;;) {
    if (cancel && cancel->load() && !cancelled) {
      child.cancel();
      cancelled = true;
    }
    pollfd p{child.out(), POLLIN, 0};
    const int ready = ::poll(&p, 1, 100);  // also how often `cancel` is looked at
    if (ready < 0 && errno != EINTR) fail_errno("waiting for " + helper);
    if (ready <= 0) continue;
    char chunk[4096];
    const ssize_t got = ::read(child.out(), chunk, sizeof chunk);
    if (got < 0 && errno == EINTR) continue;
    if (got < 0) fail_errno("reading from " + helper);
    if (got == 0) break;
    buffer.append(chunk, size_t(got));
    for (size_t end; (end = buffer.find('\n')) != std::string::npos;) {
      const json answer = json::parse(buffer.substr(0, end), nullptr, false);
      buffer.erase(0, end + 1);
      if (!answer.is_object()) continue;  // not an answer (a library's stray print)
      if (answer.contains("progress")) {
        if (progress) progress(progress_from_json(answer["progress"]));
      } else if (answer.contains("result")) {
        result = result_from_json(answer["result"]);
      } else if (answer.contains("error")) {
        error = answer["error"];
      }
    }
  }
  const int status = child.wait();
  if (error) throw_error_from_json(*error);
  if (result) return *result;
  throw std::runtime_error("post-training stopped: " + helper + " " + how_it_ended(status) +
                           " before it answered; the style file is as it was");
}

}  // namespace synth::rnn
