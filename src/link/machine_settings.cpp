#include "machine_settings.h"

#include <cctype>
#include <cstdlib>
#include <map>
#include <set>
#include <sstream>

#include "firmware/core/host_contract.h"

namespace penscript::link {

namespace {

// Bytes of one CONFIG command: the first push packs them into few lines, as each costs a round
// trip (on a served VM at 1000x real time, a millisecond is a second of machine time); what was not
// confirmed goes out again in short lines, which a noisy link damages less often.
constexpr size_t kFirstPushLine = 75;  // + "N<10 digits> " and "*<crc>": the 96 bytes
constexpr size_t kRetryPushLine = 40;
constexpr int kPushes = 12;           // rounds of pushing what is not confirmed yet
constexpr int kAttemptsPerLine = 4;   // sends of one line while the firmware asks for a resend
constexpr int kReadsPerPush = 4;      // listings after each push, until every setting is confirmed
constexpr int kRefusalsBelieved = 2;  // the same refusal this often is the firmware's, not damage

const char kReflash[] = "flash the penscript-firmware.uf2 of this build (docs/protocol.md)";

std::string name_of(const std::string& setting) {
  return setting.substr(0, setting.find('='));
}

std::string value_of(const std::string& setting) {
  const size_t eq = setting.find('=');
  return eq == std::string::npos ? "" : setting.substr(eq + 1);
}

// "CONFIG A=1 B=2" commands of at most max_bytes (one setting when it is longer).
std::vector<std::string> push_lines(const std::vector<std::string>& settings, size_t max_bytes) {
  std::vector<std::string> lines;
  std::string line;
  for (const std::string& s : settings) {
    if (!line.empty() && line.size() + 1 + s.size() > max_bytes) {
      lines.push_back(line);
      line.clear();
    }
    line += (line.empty() ? "CONFIG " : " ") + s;
  }
  if (!line.empty()) lines.push_back(line);
  return lines;
}

// A refusal as the firmware words it: "ERR 16 unknown setting X.FOO" (code 16, name X.FOO).
struct Refusal {
  long code = -1;
  std::string name, rest, line;
  long resend = -1;  // RESEND:<n> of ERR 13/14: the line number the firmware expects
};

// Sends one immediate command. False when it was refused (`refusal` says how) or went unanswered
// (refusal.code -1); a link that is gone throws.
bool ask(Streamer& streamer, const std::string& line, std::vector<Message>* before,
         Refusal& refusal) {
  try {
    std::vector<Message> got = streamer.command(line);
    if (before != nullptr) *before = std::move(got);
    return true;
  } catch (const LinkError& e) {
    // Streamer::command words a refusal "<command> was refused: <the ERR line>", a lost reply
    // "no reply to <command> ..."; anything else is the link itself.
    const std::string what = e.what();
    const std::string marker = " was refused: ";
    const size_t at = what.find(marker);
    if (at == std::string::npos && what.rfind("no reply to ", 0) != 0) throw;
    refusal = Refusal{};
    if (at == std::string::npos) return false;
    refusal.line = what.substr(at + marker.size());
    std::istringstream in(refusal.line);
    std::string err;
    in >> err >> refusal.code;
    if (err != "ERR" || !in) refusal.code = -1;
    const size_t resend = refusal.line.find("RESEND:");
    if ((refusal.code == 13 || refusal.code == 14) && resend != std::string::npos) {
      refusal.resend = std::strtol(refusal.line.c_str() + resend + 7, nullptr, 10);
    }
    // The name follows the error's own text (fw::error_text); the range, for ERR 17, after it.
    const std::string text =
        refusal.code > 0 ? fw::error_text(static_cast<fw::ErrorCode>(refusal.code)) : "";
    const size_t named = text.empty() ? std::string::npos : refusal.line.find(text);
    if (named != std::string::npos) {
      std::istringstream rest(refusal.line.substr(named + text.size()));
      rest >> refusal.name;
      std::getline(rest >> std::ws, refusal.rest);
    }
    return false;
  }
}

// Whether `value` is outside `range` as the firmware words it ("1..40000", "DEVIATION|JERK|BOTH"):
// a refusal of a value inside its own range was a damaged line, not the firmware's answer.
bool outside(const std::string& value, const std::string& range) {
  const size_t dots = range.find("..");
  if (dots == std::string::npos) {
    std::istringstream words(range);
    std::string word;
    while (std::getline(words, word, '|')) {
      if (word == value) return false;
    }
    return true;
  }
  try {
    const double v = std::stod(value);
    return v < std::stod(range.substr(0, dots)) || v > std::stod(range.substr(dots + 2));
  } catch (const std::exception&) {
    return true;  // not a number as the range says the setting takes
  }
}

std::string where(const std::string& name) {
  return "(profile " + profile_key_of(name) + ")";
}

}  // namespace

std::vector<std::string> firmware_settings(const machine::Profile& profile) {
  const fw::Config config = profile.firmware_config();
  std::vector<std::string> out;
  for (size_t i = 0; i < fw::setting_count(); ++i) {
    fw::LineText text;
    fw::format_setting(config, i, text);
    out.emplace_back(text.data(), text.size());
  }
  return out;
}

std::string profile_key_of(const std::string& setting) {
  static const std::map<std::string, std::string> kAxisKeys = {
      {"MAX_POSITION", "travel_mm"},
      {"MAX_RATE", "max_rate"},
      {"ACCEL", "accel"},
      {"HOME_RATE", "home_rate"},
      {"HOME_BACKOFF", "home_backoff_steps"},
      {"BACKLASH", "backlash_mm, with firmware.compensate_backlash"},
      {"JERK", "jerk"}};
  static const std::map<std::string, std::string> kMachineKeys = {
      {"PLANNER", "firmware.planner"},
      {"JUNCTION", "firmware.junction"},
      {"JUNCTION_DEVIATION", "firmware.junction_deviation_mm"},
      {"REST_AT_PAPER", "firmware.rest_at_paper"},
      {"COIL_IDLE_OFF_MS", "firmware.coil_idle_off_ms"}};
  if (setting.size() > 2 && setting[1] == '.') {
    const auto key = kAxisKeys.find(setting.substr(2));
    if (key != kAxisKeys.end()) {
      return std::string("axes.") + static_cast<char>(std::tolower(setting[0])) + "." + key->second;
    }
  }
  const auto key = kMachineKeys.find(setting);
  return key != kMachineKeys.end() ? key->second : "no key";
}

void configure_machine(Streamer& streamer, const machine::Profile& profile) {
  const std::vector<std::string> settings = firmware_settings(profile);
  std::map<std::string, std::string> wanted;
  for (const std::string& s : settings) wanted[name_of(s)] = value_of(s);

  // Pushed on numbered lines: a damaged one is refused by its checksum, never half applied, so
  // only the profile's own values ever reach the settings, and a setting once listed with its
  // value stays confirmed. The job's run finds where numbering stands again (streamer_run.cpp).
  long number = 1;  // a guess: the first ERR 14 says where numbering stands
  std::set<std::string> confirmed;
  std::map<std::string, int> refusals;       // a refusal's line -> how often it came
  std::map<std::string, std::string> heard;  // the last value a listing gave each setting
  int no_config = 0;
  bool knows_config = false;  // a push was taken or a listing came: damage, not age, refuses
  auto read_back = [&](int times) {
    for (int read = 0; read < times && confirmed.size() < wanted.size(); ++read) {
      std::vector<Message> lines;
      Refusal r;
      if (!ask(streamer, "CONFIG\n", &lines, r)) {
        if (!knows_config && r.line == "ERR 3 unknown command" &&
            ++no_config >= kRefusalsBelieved) {
          throw LinkError(
              "the machine's firmware has no CONFIG command (it is older than this penscript), "
              "so it would write with its built-in settings instead of the profile's; " +
              std::string(kReflash) + ". Nothing moved");
        }
        continue;
      }
      for (const Message& m : lines) {
        const std::string name = name_of(m.line);
        if (name.size() == m.line.size()) continue;  // not a setting
        knows_config = true;
        heard[name] = value_of(m.line);
        const auto w = wanted.find(name);
        if (w != wanted.end() && w->second == heard[name]) confirmed.insert(name);
      }
    }
  };
  // What already holds the profile's value is not sent: each line is a round trip, and a machine
  // whose settings are the profile's (a VM booted from it, a Pico with the default profile) then
  // costs one listing.
  read_back(1);
  for (int push = 0; push < kPushes && confirmed.size() < wanted.size(); ++push) {
    std::vector<std::string> to_push;
    for (const std::string& s : settings) {
      if (confirmed.count(name_of(s)) == 0) to_push.push_back(s);
    }
    for (const std::string& command :
         push_lines(to_push, push == 0 ? kFirstPushLine : kRetryPushLine)) {
      for (int attempt = 0; attempt < kAttemptsPerLine; ++attempt) {
        Refusal r;
        if (ask(streamer, numbered_line(number, command), nullptr, r)) {
          knows_config = true;
          ++number;
          break;
        }
        if (r.resend > 0) {
          number = r.resend;  // damaged, or numbering stood elsewhere: again from there
          continue;
        }
        // Refused as it was sent (16, 17, 18, 19), or a reply lost (code -1): that line's
        // settings stay unconfirmed and go out again in the next round. A damaged reply can
        // still look like a refusal: believed when it came twice and, for a bad value, when the
        // value is outside the range the firmware gives.
        const bool ours = wanted.count(r.name) != 0;
        const bool believable = (r.code == 16 && ours) || r.code == 18 ||
                                (r.code == 17 && ours && outside(wanted[r.name], r.rest));
        if (believable && ++refusals[r.line] >= kRefusalsBelieved) {
          if (r.code == 16) {
            throw LinkError("the machine's firmware has no setting " + r.name + " " +
                            where(r.name) + ": it is older than this penscript; " + kReflash +
                            ". Nothing moved");
          }
          if (r.code == 17) {
            throw LinkError("the machine's firmware refuses " + r.name + "=" + wanted[r.name] +
                            " " + where(r.name) + ", its range being " + r.rest +
                            ": change the profile. Nothing moved");
          }
          throw LinkError("the machine is moving (" + r.line +
                          "): wait until it stops, or send STOP, and try again. Nothing moved");
        }
        break;
      }
    }
    read_back(kReadsPerPush);
  }
  if (confirmed.size() == wanted.size()) {
    // The travel is the profile's now: LIMITS again, unless it already said so.
    const MachineInfo& info = streamer.info();
    const long now[3] = {info.max_x, info.max_y, info.max_z};
    for (int a = 0; a < 3; ++a) {
      if (now[a] != profile.axes[a].max_steps()) {
        streamer.read_limits();
        break;
      }
    }
    return;
  }
  std::string name;
  for (const std::string& s : settings) {
    if (confirmed.count(name_of(s)) == 0) {
      name = name_of(s);
      break;
    }
  }
  const auto h = heard.find(name);
  if (h == heard.end()) {
    throw LinkError("the machine's firmware does not list the setting " + name + " " + where(name) +
                    ": it is older than this penscript, or the link is too noisy; " + kReflash +
                    ", or check the cable. Nothing moved");
  }
  throw LinkError("the machine reads back " + name + "=" + h->second + ", not the profile's " +
                  wanted[name] + " " + where(name) +
                  ": its firmware did not keep the setting; check the cable and try again, or " +
                  kReflash + ". Nothing moved");
}

}  // namespace penscript::link
