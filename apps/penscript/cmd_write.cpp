// penscript write: text -> handwriting -> pages -> jobs -> the machine (a Pico on a serial port, or
// the virtual machine on a pseudo-terminal), or a preview and G-code with --dry-run. The planning
// and the running are the pipeline's (src/pipeline); this parses the options and reports.
#include <atomic>
#include <csignal>
#include <cstdio>
#include <memory>

#include "command.h"
#include "engine_options.h"
#include "journal/journal.h"
#include "journal/resume_check.h"
#include "link/serial_port.h"
#include "machine_args.h"
#include "output_files.h"
#include "pipeline/document.h"
#include "pipeline/pages.h"
#include "pipeline/resume_jobs.h"
#include "pipeline/run.h"
#include "synth/engine.h"
#include "write_console.h"
#include "write_vm.h"

namespace {

struct WriteArgs {
  std::string text, file;
  app::MachineArgs machine;  // --port, --baud, --vm, --vm-speed, --profile, --journal, ...
  std::string vm_faults;     // faults the VM injects, as `penscript vm --faults` (src/vm/faults.h)
  app::EngineArgs engine;  // --engine, --seed, --style, --writer, --bias, --temperature, --x-height
  std::string page = "A5", align = "left";
  double margin = 12, line_spacing = 0;
  size_t chars_per_line = 0;
  bool dry_run = false, show_travel = false, servo = false;
  bool shaping = true;  // simplify each page to the machine and order its strokes (--no-shaping)
  std::string svg, gcode, ink_file, trace_file, job_file;
  int only_page = 0;
  std::string resume_job;  // empty: the last interrupted job
  int64_t discard = 0;
};

std::atomic<bool> g_cancel{false};

extern "C" void on_interrupt(int) {
  g_cancel = true;
  std::signal(SIGINT, SIG_DFL);  // a second Ctrl-C ends the program at once
}

// The pages, on the virtual machine or the port, journaled in `jn` (when not null) as job `id`.
int stream_pages(const WriteArgs& a, const machine::Profile& profile,
                 const std::vector<pipeline::PageJob>& jobs, size_t pages, double page_w,
                 double page_h, journal::Journal* jn, int64_t id) {
  app::WriteConsole console(jobs, pages);
  std::unique_ptr<app::WriteVm> vm;
  if (a.machine.vm) {
    vm = std::make_unique<app::WriteVm>(profile, a.vm_faults, a.machine.vm_speed);
    vm->report_to(console, a.trace_file, a.svg, pages, page_w, page_h);
  }
  auto port = std::make_unique<link::SerialPort>(vm ? vm->path() : a.machine.port, a.machine.baud);
  link::Streamer streamer(*port, pipeline::stream_options(profile));
  app::print_connected(pipeline::connect_machine(streamer, profile));

  pipeline::RunOptions ro;
  ro.home_check = a.machine.home_check;
  ro.speed = app::machine_speed(a.machine);
  ro.journal = jn;
  ro.journal_id = id;
  ro.stop = &g_cancel;
  console.ask_for_sheets = !a.machine.vm;
  console.speed = ro.speed;
  if (jn) console.journal_path = jn->path();
  console.journal_id = id;
  g_cancel = false;
  std::signal(SIGINT, on_interrupt);
  pipeline::run_jobs(streamer, profile, jobs, ro, console);
  std::signal(SIGINT, SIG_DFL);
  port.reset();
  if (vm) vm->stop();
  return console.exit_code();
}

// A default journal that cannot be opened (a read-only home) does not stop the writing; one asked
// for does.
std::unique_ptr<journal::Journal> open_journal(const WriteArgs& a) {
  try {
    return std::make_unique<journal::Journal>(app::journal_file(a.machine));
  } catch (const journal::JournalError& e) {
    if (!a.machine.journal_path.empty()) throw;
    std::fprintf(stderr, "warning: %s; this job is not journaled and could not be resumed\n",
                 e.what());
    return nullptr;
  }
}

// Streams, and records in the journal that it failed when it throws (a machine that never
// answered, a port that cannot be opened).
int stream_journaled(const WriteArgs& a, const machine::Profile& profile,
                     const std::vector<pipeline::PageJob>& jobs, size_t pages, double page_w,
                     double page_h, journal::Journal* jn, int64_t id) {
  try {
    return stream_pages(a, profile, jobs, pages, page_w, page_h, jn, id);
  } catch (const std::exception& e) {
    if (jn) jn->set_state(id, journal::kFailed, e.what());
    throw;
  }
}

int run_write(const WriteArgs& a) {
  const std::string input = app::read_text(a.text, a.file);
  const machine::Profile profile = app::machine_profile(a.machine);
  app::check_machine_choice(
      a.machine, a.dry_run ? "" : "say where to write: --port /dev/ttyACM0, --vm, or --dry-run");
  if (!a.trace_file.empty() && !a.machine.vm) {
    throw std::invalid_argument("--trace saves what the virtual machine drew: it needs --vm");
  }
  if (!a.vm_faults.empty() && !a.machine.vm) {
    throw std::invalid_argument("--vm-faults makes the virtual machine misbehave: it needs --vm");
  }
  app::WriteVm::check_faults(a.vm_faults);  // a bad spelling is an error before anything is drawn

  std::unique_ptr<synth::Engine> engine = synth::make_engine(app::engine_name(a.engine));
  pipeline::Document doc{input, engine->name(), {}, {}};
  doc.synth = app::engine_options(a.engine);
  doc.page = {a.page, a.margin, a.line_spacing, a.align, a.chars_per_line, a.shaping};
  const pipeline::TextPages text =
      pipeline::write_text_pages(input, *engine, doc.synth, doc.page, profile);
  const text::PageSize& size = text.format.size;
  const size_t n = text.pages.size();
  if (a.only_page < 0 || static_cast<size_t>(a.only_page) > n) {
    throw std::invalid_argument("--only-page " + std::to_string(a.only_page) + ": the text has " +
                                std::to_string(n) + " page(s)");
  }
  std::fprintf(stderr, "%zu lines on %zu %s page%s (engine %s)%s\n", text.lines, n,
               size.name.c_str(), n > 1 ? "s, each a separate job" : "", engine->name().c_str(),
               text.shrunk_lines ? "; some lines were slightly shrunk to fit the width" : "");

  // Every page becomes a job and is checked against the machine before anything is sent.
  std::vector<pipeline::PageJob> jobs;
  try {
    jobs = pipeline::plan_jobs(text.pages, profile);
  } catch (const pipeline::PageBoundsError& e) {
    throw std::runtime_error("page " + std::to_string(e.page + 1) + ": " + e.what() +
                             "; nothing was sent (try --page machine, a smaller --page or margin)");
  }
  for (size_t i = 0; i < n; ++i) app::print_page_plan(jobs[i], text.page_lines[i], n);
  app::PageFiles files{a.ink_file, a.job_file, a.gcode, a.svg, a.servo, a.show_travel, true};
  files.preview =
      a.dry_run || !a.machine.vm;  // on a VM run the picture is made from the VM's trace
  app::save_page_files(files, jobs, profile, size.width_mm, size.height_mm);
  if (a.dry_run) return 0;
  if (a.only_page) jobs = {jobs[static_cast<size_t>(a.only_page - 1)]};

  // Every job sent is journaled first, so that wherever it stops it can be resumed.
  const std::unique_ptr<journal::Journal> jn = open_journal(a);
  int64_t id = 0;
  if (jn) {
    jn->settle_orphans();
    if (const auto left = jn->last_resumable()) {
      std::fprintf(stderr, "note: %s (`penscript write --resume %lld` continues it)\n",
                   journal::describe(*left).c_str(), static_cast<long long>(left->id));
    }
    const std::string source = pipeline::journal_source("penscript write", doc, size, jobs, n);
    id = pipeline::begin_journal(*jn, source, profile, jobs);
    std::fprintf(stderr, "journal: job %lld in %s\n", static_cast<long long>(id),
                 jn->path().c_str());
  }
  return stream_journaled(a, profile, jobs, n, size.width_mm, size.height_mm, jn.get(), id);
}

// `penscript write --resume [JOB]`: the last interrupted (or the given) job from the journal,
// continued after a fresh HOME from the first move not completed.
int run_resume(const WriteArgs& a) {
  if (!a.text.empty() || !a.file.empty()) {
    throw std::invalid_argument("--resume continues a job from the journal: give it no text");
  }
  if (a.dry_run) throw std::invalid_argument("--resume writes on the machine: not with --dry-run");
  app::check_machine_choice(a.machine, "say where to continue: --port /dev/ttyACM0 or --vm");
  const machine::Profile profile = app::machine_profile(a.machine);
  journal::Journal jn(app::journal_file(a.machine));
  jn.settle_orphans();
  const journal::JobEntry entry = pipeline::job_to_resume(jn, a.resume_job, profile);
  std::fprintf(stderr, "resuming %s\n", journal::describe(entry).c_str());
  if (!a.machine.vm && !app::confirm_homing(entry.id)) return 1;
  const pipeline::ResumedPages r = pipeline::resume_pages(jn, entry);
  jn.set_state(entry.id, journal::kRunning);
  return stream_journaled(a, profile, r.pages, r.of_pages, r.width_mm, r.height_mm, &jn, entry.id);
}

int run_discard(const WriteArgs& a) {
  journal::Journal jn(app::journal_file(a.machine));
  jn.settle_orphans();
  const journal::JobEntry entry = pipeline::discard_job(jn, a.discard);
  std::fprintf(stderr, "discarded %s\n", journal::describe(entry).c_str());
  return 0;
}

const app::CommandRegistration kWrite{app::Command{
    "write", "write text in handwriting on the machine (or the virtual machine, or a preview)",
    [](CLI::App& sub) -> std::function<int()> {
      auto a = std::make_shared<WriteArgs>();
      sub.add_option("text", a->text, "the text to write (or --file)");
      sub.add_option("--file,-f", a->file, "read the text from a file ('-': standard input)");
      app::add_machine_options(sub, a->machine, "after the last page");
      sub.add_option("--vm-faults", a->vm_faults,
                     "faults the virtual machine injects, as `penscript vm --faults`: "
                     "drop=P,corrupt=P,dup=P,skip=P,reset-at=S,close-at=S,switch-at=AXIS@S,seed=N");
      sub.add_flag("!--no-shaping", a->shaping,
                   "write each page's ink as laid out: no simplification to the machine's "
                   "resolution, no reordering of the strokes within a line");
      app::add_engine_options(sub, a->engine);
      sub.add_option("--page", a->page, "A5, A4, Letter or machine (its whole area)")
          ->capture_default_str();
      sub.add_option("--margin", a->margin, "margin on every side, mm")
          ->capture_default_str()
          ->check(CLI::Range(0.0, 200.0));
      sub.add_option("--line-spacing", a->line_spacing,
                     "baseline to baseline, mm (default 3.2 x the x-height)")
          ->check(CLI::Range(0.0, 200.0));
      sub.add_option("--align", a->align, "left, center or right")->capture_default_str();
      sub.add_option("--chars-per-line", a->chars_per_line,
                     "the paper's rule: N characters per line (default: wrap by measured width)");
      sub.add_flag("--dry-run", a->dry_run,
                   "no machine: write the preview (--svg) and G-code (--gcode)");
      sub.add_option("--svg", a->svg,
                     "SVG picture (on a VM run: the drawn trace over the intended ink)");
      sub.add_flag("--show-travel", a->show_travel, "dry run: draw pen-up travel as dashed lines");
      sub.add_option("--gcode", a->gcode, "G-code for GRBL-style pen plotters, page mm");
      sub.add_flag("--servo", a->servo, "G-code pen as servo M3 S<n>/M5 instead of Z");
      sub.add_option("--ink", a->ink_file, "save the intended ink (page mm, JSON)");
      sub.add_option("--trace", a->trace_file,
                     "save the virtual machine's drawn trace (page mm, JSON)");
      sub.add_option("--job", a->job_file, "save the job in steps (JSON)");
      sub.add_option("--only-page", a->only_page, "write only page N of a longer text");
      sub.add_option("--resume", a->resume_job,
                     "continue the last interrupted job (or job JOB) from the journal: the machine "
                     "homes, then goes on from the first move not completed")
          ->expected(0, 1);
      sub.add_option("--discard", a->discard, "mark job JOB in the journal as not to be resumed");
      return [a, &sub] {
        if (a->discard) return run_discard(*a);
        if (sub.count("--resume")) return run_resume(*a);
        return run_write(*a);
      };
    }}};

}  // namespace
