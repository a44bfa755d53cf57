// A transport between the streamer and a firmware (fake or virtual) that damages chosen lines, for
// tests that aim a fault at one line or one reply: `on_write` sees each write (one numbered line,
// or a resync's probes) and returns what goes out; `on_reply` sees each complete reply line and
// may change it, or return false to lose it. Shared by the link's recovery tests and the bench's
// fault tests.
#pragma once

#include <functional>
#include <string>

#include "link/transport.h"

namespace link_test {

class Tamper : public link::Transport {
 public:
  explicit Tamper(link::Transport& inner) : inner_(inner) {}
  std::function<std::string(const std::string&)> on_write;
  std::function<bool(std::string&)> on_reply;
  std::string written;  // everything that went out, after on_write

  void write(const std::string& bytes) override {
    const std::string out = on_write ? on_write(bytes) : bytes;
    written += out;
    inner_.write(out);
  }
  std::string read(double timeout_s) override {
    partial_ += inner_.read(timeout_s);
    std::string out;
    size_t nl;
    while ((nl = partial_.find('\n')) != std::string::npos) {
      std::string line = partial_.substr(0, nl);
      partial_.erase(0, nl + 1);
      if (!on_reply || on_reply(line)) out += line + "\n";
    }
    return out;
  }
  double now_s() override { return inner_.now_s(); }

 private:
  link::Transport& inner_;
  std::string partial_;  // a reply line not yet complete
};

// Whether `line` is the one aimed at: "N12 " matches line 12 and not 120.
inline bool starts(const std::string& line, const std::string& prefix) {
  return line.rfind(prefix, 0) == 0;
}

}  // namespace link_test
