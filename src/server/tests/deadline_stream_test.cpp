// The deadline on a real socket: DeadlineStream on a socket pair with a fake clock, and
// DeadlineServer serving, cutting off a trickler and not counting a handler's time.
#include "server/deadline_stream.h"

#include <gtest/gtest.h>
#include <httplib.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <string>
#include <thread>

#include "server/deadline_server.h"

namespace {

using server::DeadlineServer;
using server::DeadlineStream;
using server::RequestDeadline;
using std::chrono::milliseconds;
using std::chrono::seconds;
using Clock = RequestDeadline::Clock;

struct SocketPair {
  int fd[2] = {-1, -1};
  SocketPair() { EXPECT_EQ(::socketpair(AF_UNIX, SOCK_STREAM, 0, fd), 0); }
  ~SocketPair() {
    ::close(fd[0]);
    ::close(fd[1]);
  }
  void send(const std::string& s) {
    ASSERT_EQ(::write(fd[1], s.data(), s.size()), static_cast<ssize_t>(s.size()));
  }
};

std::string read_all(DeadlineStream& stream) {
  std::string got;
  char c;
  while (stream.read(&c, 1) == 1) got += c;
  return got;
}

TEST(DeadlineStream, PastTheDeadlineWhatArrivedIsStillReadThenNothingIsWaitedFor) {
  SocketPair pair;
  const Clock::time_point accepted{seconds(1000)};
  // The clock says an hour has passed: the request queued that long for a worker.
  DeadlineStream stream(pair.fd[0], RequestDeadline(accepted, seconds(10), seconds(5)),
                        milliseconds(1000), [&] { return accepted + seconds(3600); });
  pair.send("GET / HTTP/1.1\r\n");
  // Read a byte at a time, as httplib reads headers; the last read finds nothing and does not
  // wait (it would wait 5 s with no deadline, forever for a trickler's next byte).
  EXPECT_EQ(read_all(stream), "GET / HTTP/1.1\r\n");
  EXPECT_FALSE(stream.is_readable());
}

TEST(DeadlineStream, ALargeReadTakesEverythingBufferedFirst) {
  SocketPair pair;
  const Clock::time_point accepted{seconds(1000)};
  DeadlineStream stream(pair.fd[0], RequestDeadline(accepted, seconds(10), seconds(5)),
                        milliseconds(1000), [&] { return accepted + seconds(3600); });
  pair.send("abcdef");
  char c;
  ASSERT_EQ(stream.read(&c, 1), 1);
  EXPECT_EQ(c, 'a');
  char rest[8192];
  ASSERT_EQ(stream.read(rest, sizeof rest), 5);
  EXPECT_EQ(std::string(rest, 5), "bcdef");
}

TEST(DeadlineStream, WritesAreNotBoundByTheDeadline) {
  SocketPair pair;
  const Clock::time_point accepted{seconds(1000)};
  DeadlineStream stream(pair.fd[0], RequestDeadline(accepted, seconds(10), seconds(5)),
                        milliseconds(1000), [&] { return accepted + seconds(3600); });
  ASSERT_EQ(stream.write("event", 5), 5);
  char got[5];
  ASSERT_EQ(::read(pair.fd[1], got, 5), 5);
  EXPECT_EQ(std::string(got, 5), "event");
}

TEST(DeadlineStream, AClosedPeerIsNotWritable) {
  SocketPair pair;
  DeadlineStream stream(pair.fd[0], RequestDeadline(Clock::now(), seconds(10), seconds(5)),
                        milliseconds(1000));
  EXPECT_TRUE(stream.is_writable());
  ::shutdown(pair.fd[1], SHUT_RDWR);
  EXPECT_FALSE(stream.is_writable());
}

// A DeadlineServer on a free port of 127.0.0.1 with a short deadline.
class DeadlineServerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    http_.set_request_deadline(milliseconds(500));
    http_.set_worker_threads(4);
    http_.Get("/hello", [](const httplib::Request& req, httplib::Response& res) {
      res.set_content("hello " + req.remote_addr, "text/plain");
    });
    // A handler slower than the deadline: its time is not the request's.
    http_.Get("/slow", [](const httplib::Request&, httplib::Response& res) {
      std::this_thread::sleep_for(milliseconds(1200));
      res.set_content("done", "text/plain");
    });
    port_ = http_.bind_to_any_port("127.0.0.1");
    ASSERT_GT(port_, 0);
    // Bound and listening: connections wait in the backlog until the thread accepts them.
    thread_ = std::thread([this] { http_.listen_after_bind(); });
  }
  void TearDown() override {
    http_.stop();
    thread_.join();
  }
  int connect_raw() {
    const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(static_cast<uint16_t>(port_));
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    EXPECT_EQ(::connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a), 0);
    return fd;
  }

  DeadlineServer http_;
  int port_ = 0;
  std::thread thread_;
};

TEST_F(DeadlineServerTest, ServesARequestWithItsClientsAddress) {
  httplib::Client c("127.0.0.1", port_);
  auto r = c.Get("/hello");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 200);
  EXPECT_EQ(r->body, "hello 127.0.0.1");
  EXPECT_EQ(r->get_header_value("Connection"), "close");
}

TEST_F(DeadlineServerTest, AHandlerLongerThanTheDeadlineStillAnswers) {
  httplib::Client c("127.0.0.1", port_);
  c.set_read_timeout(10, 0);
  auto r = c.Get("/slow");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 200);
  EXPECT_EQ(r->body, "done");
}

TEST_F(DeadlineServerTest, AClientTricklingItsHeadersIsCutOffAtTheDeadline) {
  const int fd = connect_raw();
  const std::string head = "GET /hello HTTP/1.1\r\nHost: 127.0.0.1\r\nX-Slow: ";
  ASSERT_EQ(::send(fd, head.data(), head.size(), MSG_NOSIGNAL), static_cast<ssize_t>(head.size()));
  // A byte every 50 ms: far inside the per-read timeout (5 s), so only the deadline ends it.
  // Up to 200 bytes (10 s) are offered; the server must end it long before they run out.
  std::string answer;
  bool ended = false;
  for (int i = 0; i < 200 && !ended; ++i) {
    std::this_thread::sleep_for(milliseconds(50));
    char buf[512];
    const ssize_t n = ::recv(fd, buf, sizeof buf, MSG_DONTWAIT);
    if (n > 0) answer.append(buf, static_cast<size_t>(n));
    if (n == 0 || (n < 0 && errno != EAGAIN && errno != EWOULDBLOCK)) ended = true;
    if (!ended && ::send(fd, "x", 1, MSG_NOSIGNAL) != 1) ended = true;
  }
  ::close(fd);
  EXPECT_TRUE(ended) << "the trickling client was never cut off";
  // The refusal, when it is read before the reset of the bytes sent after it discards it.
  if (!answer.empty()) {
    EXPECT_EQ(answer.rfind("HTTP/1.1 400", 0), 0u) << answer;
  }
}

}  // namespace
