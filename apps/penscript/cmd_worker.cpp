// penscript worker: one machine of a fleet. It claims the next job of the shared queue (src/fleet),
// writes it with the same pipeline as `penscript write` (journal, progress, home check), reports
// progress and heartbeats, and takes the next; `penscript queue` shows and steers what it does.
#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <memory>

#include "command.h"
#include "fleet/queue.h"
#include "fleet/worker.h"
#include "journal/journal.h"
#include "link/serial_port.h"
#include "pipeline/run.h"
#include "write_console.h"
#include "write_vm.h"

namespace {

struct WorkerArgs {
  std::string port, profile_file, url, name, journal_path;
  int baud = 115200;
  bool vm = false;
  double vm_speed = 50;
  bool until_empty = false;
  bool home_check = true;
  double poll_s = 2;
  double offline_after_s = 60;
};

std::atomic<bool> g_stop{false};

extern "C" void on_stop(int) {
  g_stop = true;
  std::signal(SIGINT, SIG_DFL);  // a second Ctrl-C ends the program at once
}

std::string default_name(const WorkerArgs& a) {
  char host[256] = "machine";
  gethostname(host, sizeof host - 1);
  const std::string where = a.vm ? "vm" : a.port.substr(a.port.find_last_of('/') + 1);
  return std::string(host) + ":" + where;
}

int run_worker(const WorkerArgs& a) {
  if (a.vm == !a.port.empty()) {
    throw std::invalid_argument(
        "say which machine this worker writes on: --port /dev/ttyACM0 or --vm");
  }
  const machine::Profile profile =
      a.profile_file.empty() ? machine::default_profile() : machine::load_profile(a.profile_file);
  std::unique_ptr<fleet::Queue> queue =
      fleet::open_queue(a.url.empty() ? fleet::default_queue_url() : a.url);
  journal::Journal journal(a.journal_path.empty() ? journal::Journal::default_path()
                                                  : a.journal_path);
  journal.settle_orphans();

  std::unique_ptr<app::WriteVm> vm;
  if (a.vm) vm = std::make_unique<app::WriteVm>(profile, "", a.vm_speed);
  link::SerialPort port(vm ? vm->path() : a.port, a.baud);
  link::Streamer streamer(port, pipeline::stream_options(profile));
  app::print_connected(pipeline::connect_machine(streamer, profile));

  fleet::WorkerOptions o;
  o.machine = a.name.empty() ? default_name(a) : a.name;
  o.until_empty = a.until_empty;
  o.poll_s = a.poll_s;
  o.offline_after_s = a.offline_after_s;
  o.speed = a.vm ? a.vm_speed : 1.0;
  o.home_check = a.home_check;
  o.stop_for_sheets = !a.vm;
  o.stop = &g_stop;
  if (vm) o.machine_clock_s = [&vm] { return vm->busy_time_s(); };
  std::fprintf(stderr, "worker %s: taking jobs%s (Ctrl-C stops after the move, pen lifted)\n",
               o.machine.c_str(), a.until_empty ? " until none is left" : "");
  std::signal(SIGINT, on_stop);
  std::signal(SIGTERM, on_stop);
  const fleet::WorkerSummary s = fleet::run_worker(
      *queue, streamer, profile, journal, o,
      [](const std::string& line) { std::fprintf(stderr, "%s\n", line.c_str()); });
  std::fprintf(stderr, "worker %s: %d done, %d failed, %d need attention\n", o.machine.c_str(),
               s.done, s.failed, s.need_attention);
  if (vm) vm->stop();
  return s.failed || s.need_attention ? 1 : 0;
}

const app::CommandRegistration kWorker{app::Command{
    "worker", "one machine of a fleet: write the shared queue's jobs, one after another",
    [](CLI::App& sub) -> std::function<int()> {
      auto a = std::make_shared<WorkerArgs>();
      sub.add_option("--port", a->port, "serial port of this machine's Pico, e.g. /dev/ttyACM0");
      sub.add_flag("--vm", a->vm, "write on a virtual machine, served on a pseudo-terminal");
      sub.add_option("--vm-speed", a->vm_speed, "virtual machine speed, times real time")
          ->capture_default_str()
          ->check(CLI::PositiveNumber);
      sub.add_option("--baud", a->baud, "baud rate (USB CDC ignores it)")->capture_default_str();
      sub.add_option("--name", a->name, "this machine's name in the queue (default HOST:PORT)");
      sub.add_option("--queue", a->url,
                     "sqlite:PATH or postgresql://USER@HOST/DB (default: $PENSCRIPT_QUEUE, else "
                     "sqlite:$XDG_DATA_HOME/penscript/queue.db)");
      sub.add_flag("--until-empty", a->until_empty, "stop when no job is waiting for this machine");
      sub.add_option("--poll", a->poll_s, "seconds between looks at an empty queue")
          ->capture_default_str()
          ->check(CLI::Range(0.05, 600.0));
      sub.add_option("--offline-after", a->offline_after_s,
                     "seconds without a heartbeat after which another machine counts as offline "
                     "and its jobs are released (0: never)")
          ->capture_default_str()
          ->check(CLI::Range(0.0, 86400.0));
      sub.add_flag("!--no-home-check", a->home_check,
                   "do not home after each job to check for lost steps");
      sub.add_option("--profile", a->profile_file, "machine profile JSON");
      sub.add_option("--journal", a->journal_path, "job journal (default: the user's)");
      return [a] { return run_worker(*a); };
    }}};

}  // namespace
