// `penscript write --vm`: the virtual machine served on a pseudo-terminal, opened like a Pico's
// USB serial port; its simulated clock gives each page's machine time, and what it drew on each
// page is saved (--trace, and --svg over the intended ink).
#pragma once
#include <memory>
#include <string>

#include "machine/profile.h"
#include "write_console.h"

namespace app {

class WriteVm {
 public:
  // Throws std::invalid_argument for a bad fault spelling, std::runtime_error in a build without
  // the virtual machine.
  static void check_faults(const std::string& faults);
  // Starts the machine; says where on standard error.
  WriteVm(const machine::Profile& profile, const std::string& faults, double speed);
  ~WriteVm();
  const std::string& path() const { return path_; }  // the pseudo-terminal to open
  // Per page: the page's machine time from the VM's clock, its trace saved and then cleared.
  void report_to(WriteConsole& console, const std::string& trace_file, const std::string& svg,
                 size_t pages, double page_w_mm, double page_h_mm);
  // The machine's own time since it started, in seconds: its simulated clock less the time it
  // waited for the host, so that a job's figure does not depend on how busy the computer is.
  double busy_time_s();
  void stop();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::string path_;
};

}  // namespace app
