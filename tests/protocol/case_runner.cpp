#include "tests/protocol/case_runner.h"

#include <fstream>
#include <regex>
#include <stdexcept>

namespace protocol_cases {

using nlohmann::json;

json load_cases(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path);
  return json::parse(in);
}

int axis_index(const std::string& name) {
  if (name == "x") return 0;
  if (name == "y") return 1;
  if (name == "z") return 2;
  throw std::runtime_error("unknown axis " + name);
}

std::string bytes_of(const std::string& utf8) {
  std::string out;
  for (size_t i = 0; i < utf8.size(); ++i) {
    const auto c = static_cast<unsigned char>(utf8[i]);
    if (c < 0x80) {
      out.push_back(static_cast<char>(c));
    } else if ((c == 0xC2 || c == 0xC3) && i + 1 < utf8.size()) {  // U+0080..U+00FF only
      out.push_back(static_cast<char>(((c & 0x1F) << 6) | (utf8[++i] & 0x3F)));
    } else {
      throw std::runtime_error("send_raw holds a character above U+00FF");
    }
  }
  return out;
}

std::array<int64_t, 3> start_of(const json& test_case, const json& defaults) {
  json start = defaults.value("start", json::object());
  if (test_case.contains("start")) start.update(test_case["start"]);
  std::array<int64_t, 3> out = {30, 30, 30};
  for (auto it = start.begin(); it != start.end(); ++it) {
    out[axis_index(it.key())] = it.value().get<int64_t>();
  }
  return out;
}

std::string run_steps(const json& test_case, MachineUnderTest& m) {
  int dones_pending = 0;  // DONE lines seen (by expect) since the last wait_done
  int index = 0;
  for (const json& step : test_case.at("steps")) {
    const std::string where = "step " + std::to_string(index++) + " " + step.dump() + ": ";
    if (step.contains("send")) {
      m.send_raw(step["send"].get<std::string>() + "\n");
    } else if (step.contains("send_raw")) {
      m.send_raw(bytes_of(step["send_raw"].get<std::string>()));
    } else if (step.contains("expect")) {
      const std::regex re(step["expect"].get<std::string>());
      const uint64_t timeout_ms = step.value("timeout_ms", 2000);
      for (;;) {
        const std::string line = m.next_line(timeout_ms);
        if (line.empty()) return where + "no line came";
        if (std::regex_search(line, re)) break;
        if (line.rfind("DONE ", 0) == 0) {
          ++dones_pending;
          continue;
        }
        return where + "got \"" + line + "\"";
      }
    } else if (step.contains("wait_done")) {
      const int want = step["wait_done"].get<int>();
      while (dones_pending < want) {
        const std::string line = m.next_line(step.value("timeout_ms", 10000));
        if (line.empty()) return where + "only " + std::to_string(dones_pending) + " DONE lines";
        if (line.rfind("DONE ", 0) != 0) return where + "got \"" + line + "\" before the DONEs";
        ++dones_pending;
      }
      dones_pending -= want;
    } else if (step.contains("wait_ms")) {
      m.run_for_ms(step["wait_ms"].get<uint64_t>());
    } else if (step.contains("quiet_ms")) {
      m.run_for_ms(step["quiet_ms"].get<uint64_t>());
      const std::string unread = m.unread();
      if (!unread.empty()) return where + "got \"" + unread + "\"";
    } else if (step.contains("switch")) {
      const json& s = step["switch"];
      const int a = axis_index(s.at("axis").get<std::string>());
      m.force_switch(a, s.at("closed").is_null() ? -1 : s.at("closed").get<bool>() ? 1 : 0);
    } else if (step.contains("coils")) {
      const json& s = step["coils"];
      const bool on = m.coils_on(axis_index(s.at("axis").get<std::string>()));
      if (on != s.at("on").get<bool>()) return where + "coils are " + (on ? "on" : "off");
    } else if (step.contains("place")) {
      for (auto it = step["place"].begin(); it != step["place"].end(); ++it) {
        m.place(axis_index(it.key()), it.value().get<int64_t>());
      }
    } else if (step.contains("physical")) {
      for (auto it = step["physical"].begin(); it != step["physical"].end(); ++it) {
        const int64_t p = m.physical(axis_index(it.key()));
        if (p != it.value().get<int64_t>()) return where + it.key() + " is at " + std::to_string(p);
      }
    } else {
      return where + "unknown step";
    }
  }
  return m.fault();
}

}  // namespace protocol_cases
