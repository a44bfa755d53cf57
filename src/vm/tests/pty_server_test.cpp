#include "vm/pty_server.h"

#include <gtest/gtest.h>
#include <poll.h>
#include <unistd.h>

#include <chrono>
#include <mutex>

#include "link/posix_io.h"

namespace {

vm::VmOptions default_options() {
  vm::VmOptions o;
  o.profile = machine::default_profile();
  return o;
}

// The port opened as the host opens a Pico's: raw, non-blocking, locked (link/posix_io.h).
int open_raw(const std::string& path) {
  return posix_io::open_serial(path, 115200).fd;
}

// Reads until `needle` has arrived or timeout_s of wall time passed; returns all that was read.
std::string read_until(int fd, const std::string& needle, double timeout_s) {
  std::string seen;
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (seen.find(needle) == std::string::npos && std::chrono::steady_clock::now() < end) {
    pollfd p{fd, POLLIN, 0};
    if (::poll(&p, 1, 20) > 0 && (p.revents & POLLIN)) {
      char buf[512];
      const ssize_t n = ::read(fd, buf, sizeof buf);
      if (n > 0) seen.append(buf, static_cast<size_t>(n));
    }
  }
  return seen;
}

void send(int fd, const std::string& s) {
  ASSERT_EQ(::write(fd, s.data(), s.size()), (ssize_t)s.size());
}

TEST(PtyServer, ServesTheFirmwareOnAPseudoTerminal) {
  vm::PtyServer server(default_options(), 100);
  const std::string path = server.start();
  EXPECT_EQ(path.rfind("/dev/pts/", 0), 0u);
  const int fd = open_raw(path);
  ASSERT_GE(fd, 0);
  // The banner was sent before anyone listened; like a Pico's USB FIFO, the port kept it.
  EXPECT_NE(read_until(fd, "\n", 5).find("READY PENSCRIPT"), std::string::npos);
  send(fd, "HOME\n");
  EXPECT_NE(read_until(fd, "DONE ID:1", 10).find("OK ID:1"), std::string::npos);
  ::close(fd);
  server.stop();
}

TEST(PtyServer, KeepsServingWhenTheClientClosesAndReopens) {
  vm::PtyServer server(default_options(), 100);
  const std::string path = server.start();
  int fd = open_raw(path);
  ASSERT_GE(fd, 0);
  read_until(fd, "\n", 5);
  ::close(fd);  // the master now reads EIO: the server must ride it out
  usleep(100000);
  fd = open_raw(path);
  ASSERT_GE(fd, 0);
  send(fd, "STATUS\n");
  const std::string reply = read_until(fd, "OK", 5);
  EXPECT_NE(reply.find("STATUS IDLE"), std::string::npos) << reply;
  ::close(fd);
  server.stop();
  server.stop();  // twice is fine
}

TEST(PtyServer, PacesSimulatedTimeByTheSpeed) {
  vm::PtyServer server(default_options(), 50);
  server.start();
  usleep(200000);
  const double simulated = static_cast<double>(server.stats().now_us) * 1e-6;
  server.stop();
  // 0.2 s of wall time at 50x: about 10 s simulated; generous bounds, this is not a timing test
  // of the machine running the test, only that pacing neither stalls nor runs unbounded.
  EXPECT_GT(simulated, 2);
  EXPECT_LT(simulated, 60);
}

TEST(PtyServer, ACloseFaultKillsThePortAndAnnouncesANewOne) {
  vm::VmOptions o = default_options();
  o.faults = vm::parse_faults("close-at=1");
  vm::PtyServer server(o, 100);
  std::mutex mu;
  std::string announced;
  server.on_new_port([&](const std::string& p) {
    std::lock_guard<std::mutex> lock(mu);
    announced = p;
  });
  const std::string first = server.start();
  const int fd = open_raw(first);
  ASSERT_GE(fd, 0);
  read_until(fd, "\n", 5);
  usleep(100000);           // 10 s simulated: well past the fault
  pollfd p{fd, POLLIN, 0};  // the old port is dead: hung up, reads give EOF or EIO
  ASSERT_EQ(::poll(&p, 1, 2000), 1);
  EXPECT_NE(p.revents & (POLLHUP | POLLERR), 0);
  char c;
  EXPECT_LE(::read(fd, &c, 1), 0);
  ::close(fd);
  std::string second;
  {
    std::lock_guard<std::mutex> lock(mu);
    second = announced;
  }
  ASSERT_FALSE(second.empty());
  EXPECT_EQ(server.path(), second);
  const int fd2 = open_raw(second);
  ASSERT_GE(fd2, 0);
  EXPECT_NE(read_until(fd2, "\n", 5).find("READY PENSCRIPT"), std::string::npos);  // rebooted
  ::close(fd2);
  server.stop();
}

TEST(PtyServer, RejectsANonsenseSpeed) {
  EXPECT_THROW(vm::PtyServer(default_options(), 0), vm::PtyError);
  EXPECT_THROW(vm::PtyServer(default_options(), -1), vm::PtyError);
}

}  // namespace
