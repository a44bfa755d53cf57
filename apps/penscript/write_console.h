// What `penscript write` shows of a run on standard error, and asks on standard input: progress
// (a bar on a terminal, plain lines otherwise), where a resumed page continues, how each page
// ended, the home check, and where the journal keeps a job that stopped. The run itself is the
// pipeline's (pipeline/run.h); this only reports it.
#pragma once
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "pipeline/run.h"

namespace app {

// "01:05", "1:02:03", "--:--" for a time not known.
std::string clock_text(double s);

// "connected: penscript 1.0, queue 32, the profile's settings set".
void print_connected(const penscript::link::MachineInfo& info);

// "page 1/2: 12 lines, 80 strokes, ... about 03:10 on the machine (rest-to-rest estimate)".
void print_page_plan(const pipeline::PageJob& page, size_t lines, size_t pages);

// Before a resume on a real machine: asks the person to clear the way for the homing and press
// Enter; false (and says the job stays in the journal) at the end of input.
bool confirm_homing(int64_t job);

class WriteConsole : public pipeline::RunObserver {
 public:
  WriteConsole(const std::vector<pipeline::PageJob>& jobs, size_t pages)
      : jobs_(jobs), pages_(pages) {}

  bool ask_for_sheets = true;  // a real machine: wait for a fresh sheet before each further page
  double speed = 1;            // machine time per wall-clock time, without a machine clock
  std::string journal_path;    // empty: the job is not journaled
  int64_t journal_id = 0;
  std::function<double()> machine_clock_s;  // the virtual machine's simulated clock, if any
  std::function<void(const pipeline::PageJob&)> page_drawn;  // after each page (the VM's trace)

  std::string before_page(const pipeline::PageJob& page) override;
  void page_started(size_t index, const pipeline::PageJob& page,
                    const machine::ResumePlan& plan) override;
  void progress(const pipeline::PageProgress& p) override;
  void page_finished(const pipeline::PageEnd& end) override;

  // 0: every page done; 4: the home check found lost steps; 130: stopped (Ctrl-C); 3: otherwise.
  int exit_code() const { return code_; }

 private:
  const std::vector<pipeline::PageJob>& jobs_;
  size_t pages_;
  int code_ = 0;
  bool tty_ = false;
  double page_start_s_ = 0, last_ = -1;
  int decile_ = -1;
};

}  // namespace app
