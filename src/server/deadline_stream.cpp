#include "deadline_stream.h"

#include <arpa/inet.h>
#include <netdb.h>
#include <poll.h>
#include <sys/socket.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>

namespace server {

namespace {

using Clock = RequestDeadline::Clock;

// Milliseconds for poll(), rounded up so that a wait of a fraction of a millisecond is not a
// busy loop of zero-length polls.
int poll_ms(Clock::duration d) {
  const auto ms = std::chrono::ceil<std::chrono::milliseconds>(d).count();
  return static_cast<int>(std::clamp<decltype(ms)>(ms, 0, 1 << 30));
}

// Whether `events` arrive on `sock` within `ms`; a signal does not cut the wait short.
bool wait_for(int sock, short events, int ms) {
  pollfd p{sock, events, 0};
  int n;
  while ((n = ::poll(&p, 1, ms)) < 0 && errno == EINTR) {
  }
  return n > 0;
}

ssize_t recv_retrying(int sock, void* buf, size_t size, int flags) {
  ssize_t n;
  while ((n = ::recv(sock, buf, size, flags)) < 0 && errno == EINTR) {
  }
  return n;
}

void numeric_address(const sockaddr_storage& addr, socklen_t len, std::string& ip, int& port) {
  char host[NI_MAXHOST] = "", serv[NI_MAXSERV] = "";
  if (::getnameinfo(reinterpret_cast<const sockaddr*>(&addr), len, host, sizeof host, serv,
                    sizeof serv, NI_NUMERICHOST | NI_NUMERICSERV) != 0) {
    return;
  }
  ip = host;
  port = std::atoi(serv);
}

}  // namespace

DeadlineStream::DeadlineStream(int sock, RequestDeadline deadline,
                               std::chrono::milliseconds write_timeout, Now now)
    : sock_(sock),
      deadline_(deadline),
      write_timeout_(write_timeout),
      now_(std::move(now)),
      buffer_(CPPHTTPLIB_RECV_BUFSIZ) {}

bool DeadlineStream::is_readable() const {
  return wait_for(sock_, POLLIN, poll_ms(deadline_.wait_allowed(now_())));
}

bool DeadlineStream::is_writable() const {
  if (!wait_for(sock_, POLLOUT, poll_ms(write_timeout_))) return false;
  // Writable is not alive: a client that closed its end still accepts a write or two. Readable
  // with nothing to read is that close (an event stream notices a browser gone this way).
  if (!wait_for(sock_, POLLIN, 0)) return true;
  char byte;
  return recv_retrying(sock_, &byte, 1, MSG_PEEK | MSG_DONTWAIT) > 0;
}

ssize_t DeadlineStream::read(char* ptr, size_t size) {
  if (buffer_start_ < buffer_end_) {
    const size_t n = std::min(size, buffer_end_ - buffer_start_);
    std::memcpy(ptr, buffer_.data() + buffer_start_, n);
    buffer_start_ += n;
    return static_cast<ssize_t>(n);
  }
  if (!is_readable()) return -1;
  if (size >= buffer_.size()) return recv_retrying(sock_, ptr, size, 0);
  const ssize_t got = recv_retrying(sock_, buffer_.data(), buffer_.size(), 0);
  if (got <= 0) return got;
  const size_t n = std::min(size, static_cast<size_t>(got));
  std::memcpy(ptr, buffer_.data(), n);
  buffer_start_ = n;
  buffer_end_ = static_cast<size_t>(got);
  return static_cast<ssize_t>(n);
}

ssize_t DeadlineStream::write(const char* ptr, size_t size) {
  if (!is_writable()) return -1;
  ssize_t n;
  while ((n = ::send(sock_, ptr, size, MSG_NOSIGNAL)) < 0 && errno == EINTR) {
  }
  return n;
}

void DeadlineStream::get_remote_ip_and_port(std::string& ip, int& port) const {
  sockaddr_storage addr{};
  socklen_t len = sizeof addr;
  if (::getpeername(sock_, reinterpret_cast<sockaddr*>(&addr), &len) == 0) {
    numeric_address(addr, len, ip, port);
  }
}

void DeadlineStream::get_local_ip_and_port(std::string& ip, int& port) const {
  sockaddr_storage addr{};
  socklen_t len = sizeof addr;
  if (::getsockname(sock_, reinterpret_cast<sockaddr*>(&addr), &len) == 0) {
    numeric_address(addr, len, ip, port);
  }
}

}  // namespace server
