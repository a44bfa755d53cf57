// Serves a VirtualMachine on a pseudo-terminal, so that any serial client (picocom, screen, the
// host's serial link, a test) talks to it exactly as to a Pico on /dev/ttyACM0. A background thread
// paces simulated time against the wall clock at `speed` times real time.
#pragma once
#include <atomic>
#include <functional>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>

#include "virtual_machine.h"

namespace vm {

struct PtyError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class PtyServer {
 public:
  PtyServer(VmOptions options, double speed);
  ~PtyServer();
  PtyServer(const PtyServer&) = delete;
  PtyServer& operator=(const PtyServer&) = delete;

  // Opens the pseudo-terminal (raw mode) and starts serving; returns the client's path
  // (/dev/pts/N). Throws PtyError.
  std::string start();
  // Stops the thread and closes the port. Safe to call twice.
  void stop();
  std::string path() const;

  // A port replaced after a close-at fault: called from the server thread with the new path.
  void on_new_port(std::function<void(const std::string&)> callback);

  // Copies taken under the machine's lock, safe from any thread.
  ink::Ink trace() const;
  VmStats stats() const;
  // Goes up by one each time the machine comes to rest having drawn something since the last time.
  uint64_t idle_epoch() const { return idle_epoch_.load(); }
  // Runs f(machine) under the lock.
  template <class F>
  auto with_machine(F&& f) {
    std::lock_guard<std::mutex> lock(mu_);
    return f(*vm_);
  }

 private:
  void open_port();  // throws PtyError; mu_ held or thread not started
  void close_port();
  void serve();
  void exchange(bool& connected, int wait_ms);  // one round of reading and writing

  const double speed_;
  mutable std::mutex mu_;
  std::unique_ptr<VirtualMachine> vm_;
  int master_ = -1;
  std::string path_;
  std::function<void(const std::string&)> on_new_port_;
  std::thread thread_;
  std::atomic<bool> running_{false};
  std::atomic<uint64_t> idle_epoch_{0};
  uint64_t trace_revision_at_idle_ = 0;
  std::string unsent_;  // taken from the machine, not yet accepted by the pty
};

}  // namespace vm
