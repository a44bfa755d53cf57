#include "faults.h"

#include <cmath>
#include <cstdlib>
#include <sstream>

namespace vm {

bool FaultSpec::any() const {
  return drop > 0 || corrupt > 0 || dup > 0 || skip > 0 || !reset_at_s.empty() ||
         !close_at_s.empty() || !switch_at.empty() || !reset_after_move.empty() ||
         !close_after_move.empty();
}

namespace {

double parse_number(const std::string& key, const std::string& value) {
  if (value.empty()) throw FaultSpecError("faults: " + key + " needs a value");
  char* end = nullptr;
  const double d = std::strtod(value.c_str(), &end);
  if (end != value.c_str() + value.size() || !std::isfinite(d)) {
    throw FaultSpecError("faults: " + key + "=" + value + " is not a number");
  }
  return d;
}

double probability(const std::string& key, const std::string& value) {
  const double p = parse_number(key, value);
  if (p < 0 || p > 1) throw FaultSpecError("faults: " + key + "=" + value + " must be in 0..1");
  return p;
}

double seconds(const std::string& key, const std::string& value) {
  const double t = parse_number(key, value);
  if (t < 0 || t > 1e7) throw FaultSpecError("faults: " + key + "=" + value + " must be 0..1e7 s");
  return t;
}

uint64_t move_number(const std::string& key, const std::string& value) {
  const double n = parse_number(key, value);
  if (n < 1 || n != std::floor(n) || n > 1e12) {
    throw FaultSpecError("faults: " + key + "=" + value + " must be a move number, 1 or more");
  }
  return static_cast<uint64_t>(n);
}

SwitchFault switch_fault(const std::string& value) {
  const size_t at = value.find('@');
  const std::string axis = value.substr(0, at);
  if (at == std::string::npos || axis.size() != 1 ||
      std::string("xyzXYZ").find(axis) == std::string::npos) {
    throw FaultSpecError("faults: switch-at=" + value +
                         " must be AXIS@SECONDS, e.g. switch-at=x@12.5");
  }
  SwitchFault f;
  f.axis = (axis[0] | 0x20) - 'x';
  f.at_s = seconds("switch-at", value.substr(at + 1));
  return f;
}

}  // namespace

FaultSpec parse_faults(const std::string& text) {
  FaultSpec spec;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    if (item.empty()) continue;  // tolerate "a=1,,b=2" and a trailing comma
    const size_t eq = item.find('=');
    if (eq == std::string::npos) throw FaultSpecError("faults: '" + item + "' is not key=value");
    const std::string key = item.substr(0, eq), value = item.substr(eq + 1);
    if (key == "drop") {
      spec.drop = probability(key, value);
    } else if (key == "corrupt") {
      spec.corrupt = probability(key, value);
    } else if (key == "dup") {
      spec.dup = probability(key, value);
    } else if (key == "skip") {
      spec.skip = probability(key, value);
    } else if (key == "reset-at") {
      spec.reset_at_s.push_back(seconds(key, value));
    } else if (key == "close-at") {
      spec.close_at_s.push_back(seconds(key, value));
    } else if (key == "switch-at") {
      spec.switch_at.push_back(switch_fault(value));
    } else if (key == "reset-after-move") {
      spec.reset_after_move.push_back(move_number(key, value));
    } else if (key == "close-after-move") {
      spec.close_after_move.push_back(move_number(key, value));
    } else if (key == "seed") {
      const double s = parse_number(key, value);
      if (s < 0 || s != std::floor(s) || s > 9e15) {
        throw FaultSpecError("faults: seed=" + value + " must be a whole number");
      }
      spec.seed = static_cast<uint64_t>(s);
    } else {
      throw FaultSpecError(
          "faults: unknown key '" + key +
          "' (known: drop, corrupt, dup, skip, reset-at, close-at, switch-at, reset-after-move, "
          "close-after-move, seed)");
    }
  }
  return spec;
}

std::string to_string(const FaultSpec& spec) {
  std::ostringstream out;
  out.precision(17);
  const char* sep = "";
  auto put = [&](const std::string& key, double v) {
    out << sep << key << "=" << v;
    sep = ",";
  };
  if (spec.drop > 0) put("drop", spec.drop);
  if (spec.corrupt > 0) put("corrupt", spec.corrupt);
  if (spec.dup > 0) put("dup", spec.dup);
  if (spec.skip > 0) put("skip", spec.skip);
  for (double t : spec.reset_at_s) put("reset-at", t);
  for (double t : spec.close_at_s) put("close-at", t);
  for (const SwitchFault& f : spec.switch_at) {
    out << sep << "switch-at="
        << "xyz"[f.axis] << "@" << f.at_s;
    sep = ",";
  }
  for (uint64_t n : spec.reset_after_move) put("reset-after-move", static_cast<double>(n));
  for (uint64_t n : spec.close_after_move) put("close-after-move", static_cast<double>(n));
  if (spec.seed != 1) put("seed", static_cast<double>(spec.seed));
  return out.str();
}

}  // namespace vm
