#include "pty_server.h"

#include <errno.h>
#include <fcntl.h>
#include <poll.h>
#include <stdlib.h>
#include <string.h>
#include <termios.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>

namespace vm {

namespace {

std::string os_error(const char* what) {
  return std::string(what) + ": " + strerror(errno);
}

}  // namespace

PtyServer::PtyServer(VmOptions options, double speed)
    : speed_(speed), vm_(std::make_unique<VirtualMachine>(std::move(options))) {
  if (!(speed > 0) || !std::isfinite(speed)) throw PtyError("vm: speed must be a positive number");
}

PtyServer::~PtyServer() {
  stop();
}

void PtyServer::open_port() {
  const int fd = posix_openpt(O_RDWR | O_NOCTTY);
  if (fd < 0) throw PtyError(os_error("vm: posix_openpt"));
  char name[128];
  if (grantpt(fd) != 0 || unlockpt(fd) != 0 || ptsname_r(fd, name, sizeof name) != 0) {
    const std::string msg = os_error("vm: cannot set up the pseudo-terminal");
    ::close(fd);
    throw PtyError(msg);
  }
  // Raw, so that the line discipline never echoes the machine's own output back to it as input,
  // nor turns CR into LF; a client that sets its own mode (picocom) sets raw too.
  termios tio{};
  if (tcgetattr(fd, &tio) == 0) {
    cfmakeraw(&tio);
    cfsetispeed(&tio, B115200);
    cfsetospeed(&tio, B115200);
    tcsetattr(fd, TCSANOW, &tio);
  }
  fcntl(fd, F_SETFL, fcntl(fd, F_GETFL) | O_NONBLOCK);
  master_ = fd;
  path_ = name;
}

void PtyServer::close_port() {
  if (master_ >= 0) ::close(master_);
  master_ = -1;
}

std::string PtyServer::start() {
  if (running_) return path();
  open_port();
  running_ = true;
  thread_ = std::thread([this] { serve(); });
  return path();
}

void PtyServer::stop() {
  running_ = false;
  if (thread_.joinable()) thread_.join();
  std::lock_guard<std::mutex> lock(mu_);
  close_port();
}

std::string PtyServer::path() const {
  std::lock_guard<std::mutex> lock(mu_);
  return path_;
}

void PtyServer::on_new_port(std::function<void(const std::string&)> callback) {
  std::lock_guard<std::mutex> lock(mu_);
  on_new_port_ = std::move(callback);
}

ink::Ink PtyServer::trace() const {
  std::lock_guard<std::mutex> lock(mu_);
  return vm_->trace();
}

VmStats PtyServer::stats() const {
  std::lock_guard<std::mutex> lock(mu_);
  return vm_->stats();
}

void PtyServer::serve() {
  using Clock = std::chrono::steady_clock;
  const Clock::time_point wall0 = Clock::now();
  uint64_t sim0 = 0;
  {
    std::lock_guard<std::mutex> lock(mu_);
    sim0 = vm_->now_us();
  }
  bool connected = false;
  bool behind = false;
  // A slice is at most 200 ms of machine time, or what 2 ms of wall time stands for at this
  // speed: short enough that the lock is never held for long, long enough to keep up at 400x.
  const uint64_t max_slice_us = std::max<uint64_t>(200000, static_cast<uint64_t>(2000 * speed_));
  while (running_) {
    exchange(connected, behind ? 0 : 1);
    const double wall_us = std::chrono::duration<double, std::micro>(Clock::now() - wall0).count();
    const uint64_t target = sim0 + static_cast<uint64_t>(wall_us * speed_);
    std::function<void(const std::string&)> announce;
    std::string new_path;
    {
      std::lock_guard<std::mutex> lock(mu_);
      // Waiting for the host, nothing happens: the clock jumps instead of polling through it.
      vm_->skip_quiet_until(target);
      // In slices, so that the lock is never held for long when the simulation runs behind.
      vm_->run_until(std::min(target, vm_->now_us() + max_slice_us));
      behind = vm_->now_us() < target;  // then do not wait for input before the next slice
      if (vm_->idle()) {
        const uint64_t rev = vm_->trace_revision();
        if (rev != trace_revision_at_idle_) {
          trace_revision_at_idle_ = rev;
          ++idle_epoch_;
        }
      }
      if (vm_->link_closed()) {
        // The cable was pulled: the client's side goes dead (EIO); a fresh port takes its place.
        close_port();
        unsent_.clear();
        try {
          open_port();
          vm_->reopen();
          new_path = path_;
          announce = on_new_port_;
        } catch (const PtyError&) {
          running_ = false;  // no port to serve on: give up rather than spin
        }
        connected = false;
      }
    }
    if (announce) announce(new_path);
  }
}

void PtyServer::exchange(bool& connected, int wait_ms) {
  pollfd p{master_, POLLIN, 0};
  const int ready = ::poll(&p, 1, wait_ms);
  if (ready < 0 && errno != EINTR) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
    return;
  }
  // No client has the port open: POLLHUP and EIO until one (re)opens it. Keep the master and
  // keep the machine running; its output waits in its own transmit FIFO, as a Pico's does.
  const bool hung_up = (p.revents & POLLHUP) != 0;
  if (hung_up) {
    connected = false;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
    return;
  }
  connected = true;
  if (p.revents & POLLIN) {
    char buf[4096];
    const ssize_t n = ::read(master_, buf, sizeof buf);
    if (n > 0) {
      std::lock_guard<std::mutex> lock(mu_);
      vm_->feed(std::string(buf, static_cast<size_t>(n)));
    } else if (n < 0 && errno == EIO) {
      connected = false;
      return;
    }
  }
  {
    std::lock_guard<std::mutex> lock(mu_);
    if (unsent_.size() < 4096) unsent_ += vm_->take_output();
  }
  if (!unsent_.empty()) {
    const ssize_t n = ::write(master_, unsent_.data(), unsent_.size());
    if (n > 0) unsent_.erase(0, static_cast<size_t>(n));
  }
}

}  // namespace vm
