// Reading a pseudo-terminal line by line, as a person at a terminal would see its replies.
#pragma once
#include <poll.h>
#include <unistd.h>

#include <chrono>
#include <string>

namespace e2e {

// The next line from fd (without its line end), waiting up to timeout_s of wall time; "" if none
// came. `buf` keeps what was read past that line for the next call.
inline std::string read_line(int fd, double timeout_s, std::string& buf) {
  using Clock = std::chrono::steady_clock;
  const auto end = Clock::now() + std::chrono::duration<double>(timeout_s);
  while (Clock::now() < end) {
    const size_t nl = buf.find('\n');
    if (nl != std::string::npos) {
      std::string line = buf.substr(0, nl);
      buf.erase(0, nl + 1);
      if (!line.empty() && line.back() == '\r') line.pop_back();
      return line;
    }
    pollfd p{fd, POLLIN, 0};
    if (::poll(&p, 1, 20) > 0 && (p.revents & POLLIN)) {
      char chunk[1024];
      const ssize_t n = ::read(fd, chunk, sizeof chunk);
      if (n > 0) buf.append(chunk, static_cast<size_t>(n));
    }
  }
  return "";
}

}  // namespace e2e
