// The host gives the machine the profile's settings at connect (link/machine_settings.h), tried
// on the virtual machine, which runs the firmware core itself, and on a stand-in for an older
// firmware; and the firmware's built-in defaults are the shipped profile's.
#include "link/machine_settings.h"

#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

#include "firmware/core/config.h"
#include "firmware/core/firmware.h"
#include "firmware/core/settings.h"
#include "link/streamer.h"
#include "vm/in_process_transport.h"

namespace {

// The machine booted with the default profile (what the VM's power-on gives its firmware).
vm::VmOptions booted_with_default() {
  vm::VmOptions o;
  o.profile = machine::default_profile();
  return o;
}

// Every "NAME=VALUE" line of the machine's CONFIG listing.
std::vector<std::string> listing(link::Streamer& s) {
  std::vector<std::string> out;
  for (const link::Message& m : s.command("CONFIG\n")) out.push_back(m.line);
  return out;
}

std::string error_of(link::Streamer& s, const machine::Profile& p) {
  try {
    link::configure_machine(s, p);
  } catch (const link::LinkError& e) {
    return e.what();
  }
  return "";
}

TEST(MachineSettings, FirmwareDefaultsAreTheDefaultProfile) {
  // fw::default_config() is what a Pico runs before a host configures it (and from a terminal):
  // the shipped profile, setting for setting, as the firmware lists them.
  const fw::Config built_in = fw::default_config();
  const std::vector<std::string> profile = link::firmware_settings(machine::default_profile());
  ASSERT_EQ(profile.size(), fw::setting_count());
  for (size_t i = 0; i < fw::setting_count(); ++i) {
    fw::LineText text;
    fw::format_setting(built_in, i, text);
    EXPECT_EQ(profile[i], text.data()) << "profiles/default.json and fw::default_config() differ";
  }
}

TEST(MachineSettings, PushesTheProfileAndReadsItBack) {
  vm::InProcessTransport t(booted_with_default());
  link::Streamer s(t, link::StreamOptions{});
  const link::MachineInfo before = s.connect();
  machine::Profile p = machine::default_profile();
  p.axes[0].max_rate = 900;
  p.axes[0].travel_mm = 100;
  p.axes[1].jerk = 250;
  p.firmware.compensate_backlash = true;  // 0.12 mm: 41 steps
  p.firmware.junction = fw::JunctionRule::kBoth;
  link::configure_machine(s, p);
  EXPECT_EQ(listing(s), link::firmware_settings(p));
  const std::vector<std::string> now = listing(s);
  EXPECT_EQ(now[1], "X.MAX_RATE=900");
  EXPECT_EQ(now[5], "X.BACKLASH=41");
  EXPECT_EQ(now[22], "JUNCTION=BOTH");
  // The travel the streamer checks jobs against is the profile's now.
  EXPECT_EQ(before.max_x, machine::default_profile().axes[0].max_steps());
  EXPECT_EQ(s.info().max_x, p.axes[0].max_steps());
}

TEST(MachineSettings, ARefusedValueNamesTheSettingAndTheProfileKey) {
  vm::InProcessTransport t(booted_with_default());
  link::Streamer s(t, link::StreamOptions{});
  s.connect();
  machine::Profile p = machine::default_profile();
  p.axes[2].max_rate = 50000;  // the profile allows it, the firmware does not
  const std::string e = error_of(s, p);
  EXPECT_NE(e.find("Z.MAX_RATE=50000"), std::string::npos) << e;
  EXPECT_NE(e.find("axes.z.max_rate"), std::string::npos) << e;
  EXPECT_NE(e.find("1..40000"), std::string::npos) << e;
  EXPECT_NE(e.find("Nothing moved"), std::string::npos) << e;
}

TEST(MachineSettings, ThroughDamagedBytes) {
  vm::VmOptions o = booted_with_default();
  o.faults = vm::parse_faults("drop=0.01,corrupt=0.01,dup=0.005,seed=3");
  vm::InProcessTransport t(o);
  link::Streamer s(t, link::StreamOptions{});
  s.connect();
  machine::Profile p = machine::default_profile();
  p.axes[0].max_rate = 1000;
  p.axes[1].accel = 3000;
  p.firmware.compensate_backlash = true;
  link::configure_machine(s, p);
  EXPECT_GT(t.machine().stats().bytes_corrupted, 0u) << "the faults did happen";
  // What the firmware holds, looked at directly rather than over the damaged line.
  const fw::Config& held = t.machine().firmware().config();
  const std::vector<std::string> want = link::firmware_settings(p);
  for (size_t i = 0; i < fw::setting_count(); ++i) {
    fw::LineText text;
    fw::format_setting(held, i, text);
    EXPECT_EQ(want[i], text.data());
  }
}

// An older firmware: the protocol without CONFIG, or without one setting.
class OlderFirmware : public link::Transport {
 public:
  explicit OlderFirmware(std::string missing) : missing_(std::move(missing)) {}
  void write(const std::string& bytes) override {
    for (char c : bytes) {
      if (c != '\n') {
        line_ += c;
        continue;
      }
      if (line_.rfind("N", 0) == 0) {  // numbered: the command between the number and the '*'
        line_ = line_.substr(line_.find(' ') + 1);
        line_ = line_.substr(0, line_.find('*'));
      }
      if (line_ == "LIMITS") {
        out_ += "LIMITS X:54343 Y:74722 Z:6792 RATE:1150 ACCEL:3400 QUEUE:32\nOK FREE:32\n";
      } else if (line_.rfind("CONFIG", 0) == 0 && missing_.empty()) {
        out_ += "ERR 3 unknown command\n";
      } else if (line_.rfind("CONFIG ", 0) == 0 && line_.find(missing_) != std::string::npos) {
        out_ += "ERR 16 unknown setting " + missing_ + "\n";
      } else {
        out_ += "OK FREE:32\n";  // a listing without the settings: never confirmed
      }
      line_.clear();
    }
  }
  std::string read(double timeout_s) override {
    now_ += out_.empty() ? timeout_s : 0.001;
    return std::exchange(out_, "");
  }
  double now_s() override { return now_; }

 private:
  std::string missing_, line_, out_ = "READY PENSCRIPT 0.0.9 QUEUE:32\n";
  double now_ = 0;
};

TEST(MachineSettings, AnOlderFirmwareStopsBeforeAnythingMoves) {
  OlderFirmware no_config("");
  link::Streamer a(no_config, link::StreamOptions{});
  a.connect();
  std::string e = error_of(a, machine::default_profile());
  EXPECT_NE(e.find("no CONFIG command"), std::string::npos) << e;
  EXPECT_NE(e.find("penscript-firmware.uf2"), std::string::npos) << e;

  OlderFirmware no_jerk("Y.JERK");
  link::Streamer b(no_jerk, link::StreamOptions{});
  b.connect();
  e = error_of(b, machine::default_profile());
  EXPECT_NE(e.find("no setting Y.JERK (profile axes.y.jerk)"), std::string::npos) << e;
}

TEST(MachineSettings, ProfileKeys) {
  EXPECT_EQ(link::profile_key_of("X.MAX_RATE"), "axes.x.max_rate");
  EXPECT_EQ(link::profile_key_of("Z.HOME_BACKOFF"), "axes.z.home_backoff_steps");
  EXPECT_EQ(link::profile_key_of("JUNCTION_DEVIATION"), "firmware.junction_deviation_mm");
  for (size_t i = 0; i < fw::setting_count(); ++i) {
    EXPECT_NE(link::profile_key_of(fw::setting_name(i)), "no key") << fw::setting_name(i);
  }
}

}  // namespace
