#include "machine_args.h"

#include <stdexcept>

#include "journal/journal.h"

namespace app {

void add_machine_options(CLI::App& app, MachineArgs& a, const std::string& home_check_when) {
  app.add_option("--port", a.port, "serial port of the Pico, e.g. /dev/ttyACM0");
  app.add_option("--baud", a.baud, "baud rate (USB CDC ignores it)")->capture_default_str();
  app.add_flag("--vm", a.vm, "write on a virtual machine, served on a pseudo-terminal");
  app.add_option("--vm-speed", a.vm_speed, "virtual machine speed, times real time")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  app.add_option("--profile", a.profile_file,
                 "machine profile JSON (default: profiles/default.json)");
  app.add_option("--journal", a.journal_path,
                 "the job journal (default: $XDG_DATA_HOME/penscript/journal.db or "
                 "~/.local/share/penscript/journal.db)");
  app.add_flag("!--no-home-check", a.home_check,
               "do not home " + home_check_when + " to check for lost steps");
}

void check_machine_choice(const MachineArgs& a, const std::string& if_none) {
  if (a.vm && !a.port.empty()) throw std::invalid_argument("--vm and --port exclude each other");
  if (!a.vm && a.port.empty() && !if_none.empty()) throw std::invalid_argument(if_none);
}

double machine_speed(const MachineArgs& a) {
  return a.vm ? a.vm_speed : 1.0;
}

machine::Profile machine_profile(const MachineArgs& a) {
  return a.profile_file.empty() ? machine::default_profile()
                                : machine::load_profile(a.profile_file);
}

std::string journal_file(const MachineArgs& a) {
  return a.journal_path.empty() ? journal::Journal::default_path() : a.journal_path;
}

}  // namespace app
