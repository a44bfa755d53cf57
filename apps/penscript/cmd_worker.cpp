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
#include "machine_args.h"
#include "pipeline/run.h"
#include "write_console.h"
#include "write_vm.h"

namespace {

struct WorkerArgs {
  app::MachineArgs machine;  // --port, --baud, --vm, --vm-speed, --profile, --journal, ...
  std::string url, name;
  bool until_empty = false;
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
  const std::string where =
      a.machine.vm ? "vm" : a.machine.port.substr(a.machine.port.find_last_of('/') + 1);
  return std::string(host) + ":" + where;
}

int run_worker(const WorkerArgs& a) {
  app::check_machine_choice(a.machine,
                            "say which machine this worker writes on: --port /dev/ttyACM0 or --vm");
  const machine::Profile profile = app::machine_profile(a.machine);
  std::unique_ptr<fleet::Queue> queue =
      fleet::open_queue(a.url.empty() ? fleet::default_queue_url() : a.url);
  journal::Journal journal(app::journal_file(a.machine));
  journal.settle_orphans();

  std::unique_ptr<app::WriteVm> vm;
  if (a.machine.vm) vm = std::make_unique<app::WriteVm>(profile, "", a.machine.vm_speed);
  link::SerialPort port(vm ? vm->path() : a.machine.port, a.machine.baud);
  link::Streamer streamer(port, pipeline::stream_options(profile));
  app::print_connected(pipeline::connect_machine(streamer, profile));

  fleet::WorkerOptions o;
  o.machine = a.name.empty() ? default_name(a) : a.name;
  o.until_empty = a.until_empty;
  o.poll_s = a.poll_s;
  o.offline_after_s = a.offline_after_s;
  o.speed = app::machine_speed(a.machine);
  o.home_check = a.machine.home_check;
  o.stop_for_sheets = !a.machine.vm;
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
      app::add_machine_options(sub, a->machine, "after each job");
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
      return [a] { return run_worker(*a); };
    }}};

}  // namespace
