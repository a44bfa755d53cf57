// The machine's options, declared once for the commands that drive one (`write`, `worker`):
// --port, --baud, --vm, --vm-speed, --profile, --journal and --no-home-check, with the same names,
// defaults and checks, and the profile and journal they name.
#pragma once
#include <CLI/CLI.hpp>
#include <string>

#include "machine/profile.h"

namespace app {

struct MachineArgs {
  std::string port;          // the Pico's serial port; empty with --vm
  int baud = 115200;         // USB CDC ignores it
  bool vm = false;           // a virtual machine on a pseudo-terminal instead
  double vm_speed = 50;      // the virtual machine's speed, times real time
  std::string profile_file;  // empty: machine::default_profile()
  std::string journal_path;  // empty: journal::Journal::default_path()
  bool home_check = true;    // home after the work to check for lost steps (--no-home-check)
};

// Adds the options to `app`, bound to `args`. `home_check_when` ends the --no-home-check help:
// "after the last page", "after each job".
void add_machine_options(CLI::App& app, MachineArgs& args, const std::string& home_check_when);

// Throws std::invalid_argument when both --port and --vm are given, and `if_none` when neither is
// (unless `if_none` is empty: a command that can also run without a machine).
void check_machine_choice(const MachineArgs& args, const std::string& if_none);

// How many times real time the machine runs: --vm-speed on the virtual machine, 1 on a real one.
double machine_speed(const MachineArgs& args);

// --profile's machine, or the default one.
machine::Profile machine_profile(const MachineArgs& args);

// --journal, or the user's journal.
std::string journal_file(const MachineArgs& args);

}  // namespace app
