// penscript write: text -> handwriting -> pages -> jobs -> the machine (a Pico on a serial port, or
// the virtual machine on a pseudo-terminal), or a preview and G-code with --dry-run.
#include <atomic>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "command.h"
#include "ink/ink_json.h"
#include "ink/ink_svg.h"
#include "journal/journal.h"
#include "journal/progress_writer.h"
#include "journal/resume_check.h"
#include "link/machine_settings.h"
#include "link/posix_io.h"
#include "link/serial_port.h"
#include "link/streamer.h"
#include "machine/gcode_export.h"
#include "machine/job_json.h"
#include "machine/job_time.h"
#include "machine/preview.h"
#include "machine/resume.h"
#include "machine/shaping.h"
#include "machine/transform.h"
#include "synth/engine.h"
#include "text/layout.h"
#if __has_include("vm/pty_server.h")
#include "vm/pty_server.h"
#define PENSCRIPT_WRITE_HAS_VM 1
#endif

namespace {

struct WriteArgs {
  std::string text, file;
  std::string port, profile_file;
  int baud = 115200;
  bool vm = false;
  double vm_speed = 50;
  std::string vm_faults;  // faults the VM injects, as `penscript vm --faults` (src/vm/faults.h)
  std::string engine = synth::default_engine_name();
  std::string style;
  uint64_t seed = 1;
  double bias = 0.75, temperature = 1.0, size = 2.5;
  std::string page = "A5", align = "left";
  double margin = 12, line_spacing = 0;
  size_t chars_per_line = 0;
  bool dry_run = false, show_travel = false, servo = false;
  bool home_check = true;  // home after the last page and report steps lost (--no-home-check)
  bool shaping = true;     // simplify each page to the machine and order its strokes (--no-shaping)
  std::string svg, gcode, ink_file, trace_file, job_file;
  int only_page = 0;
  std::string journal_path;  // empty: journal::Journal::default_path()
  std::string resume_job;    // empty: the last interrupted job
  int64_t discard = 0;
};

std::atomic<bool> g_cancel{false};

extern "C" void on_interrupt(int) {
  g_cancel = true;
  std::signal(SIGINT, SIG_DFL);  // a second Ctrl-C ends the program at once
}

constexpr size_t kMaxTextBytes = 1 << 20;

std::string read_text(const WriteArgs& a) {
  if (!a.text.empty() && !a.file.empty())
    throw std::invalid_argument("give the text or --file, not both");
  if (a.file.empty()) return a.text;
  std::ostringstream buf;
  if (a.file == "-") {
    buf << std::cin.rdbuf();
  } else {
    std::ifstream in(a.file, std::ios::binary);
    if (!in) throw std::runtime_error("cannot read " + a.file);
    buf << in.rdbuf();
  }
  std::string s = buf.str();
  if (s.size() > kMaxTextBytes) {
    throw std::invalid_argument(a.file + " is " + std::to_string(s.size()) +
                                " bytes; penscript writes at most 1 MiB of text at a time");
  }
  return s;
}

// out.svg -> out.svg for a single page, out-p2.svg for the second of several.
std::string page_path(const std::string& path, size_t page, size_t pages) {
  if (path.empty() || pages == 1) return path;
  const size_t dot = path.find_last_of('.');
  const size_t slash = path.find_last_of('/');
  const std::string suffix = "-p" + std::to_string(page + 1);
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return path + suffix;
  return path.substr(0, dot) + suffix + path.substr(dot);
}

void write_file(const std::string& path, const std::string& content) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw std::runtime_error("cannot write " + path);
  out << content;
  if (!out) throw std::runtime_error("failed writing " + path);
}

std::string clock_text(double s) {
  if (!(s >= 0) || !std::isfinite(s)) return "--:--";
  const long t = std::lround(s);
  char buf[32];
  if (t >= 3600) {
    std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", t / 3600, t / 60 % 60, t % 60);
  } else {
    std::snprintf(buf, sizeof buf, "%02ld:%02ld", t / 60, t % 60);
  }
  return buf;
}

// A bar redrawn in place on a terminal; plain lines every 10 % (or 30 s) otherwise.
class ProgressPrinter {
 public:
  ProgressPrinter(size_t page, size_t pages)
      : tty_(posix_io::is_terminal(2)), page_(page), pages_(pages) {}
  void operator()(const link::Progress& p) {
    const double frac = p.total ? static_cast<double>(p.done) / p.total : 1.0;
    if (tty_) {
      if (p.elapsed_s - last_ < 0.1 && p.done != p.total) return;
      last_ = p.elapsed_s;
      const int width = 24, filled = static_cast<int>(frac * width);
      std::fprintf(
          stderr,
          "\r page %zu/%zu [%s%s] %3d%%  moves %zu/%zu (sent %zu)  drawn %.0f/%.0f mm  %s left ",
          page_ + 1, pages_, std::string(filled, '#').c_str(),
          std::string(width - filled, '.').c_str(), static_cast<int>(frac * 100), p.done, p.total,
          p.sent, p.drawn_mm, p.total_draw_mm, clock_text(p.remaining_s).c_str());
      std::fflush(stderr);
      return;
    }
    const int decile = static_cast<int>(frac * 10);
    if (decile <= decile_ && p.elapsed_s - last_ < 30) return;
    decile_ = decile;
    last_ = p.elapsed_s;
    std::fprintf(
        stderr,
        "page %zu/%zu: %d%% (%zu/%zu moves, %.0f of %.0f mm drawn, %s elapsed, about %s left)\n",
        page_ + 1, pages_, static_cast<int>(frac * 100), p.done, p.total, p.drawn_mm,
        p.total_draw_mm, clock_text(p.elapsed_s).c_str(), clock_text(p.remaining_s).c_str());
  }
  void finish() {
    if (tty_) std::fprintf(stderr, "\n");
  }

 private:
  bool tty_;
  size_t page_, pages_;
  double last_ = -1;
  int decile_ = -1;
};

struct PageJob {
  ink::Ink intended;  // page mm, as laid out
  machine::Job job;
  double estimate_s = 0;
  size_t page = 0;   // of the text, for messages and file names
  size_t first = 0;  // moves already completed (a resumed page continues from there)
};

// Where a run's progress is journaled: the job and its pages, in order of `jobs`.
struct JournalRun {
  journal::Journal* journal = nullptr;
  int64_t id = 0;
  std::vector<size_t> pages;  // journal page of each streamed PageJob
  journal::PageProgress start(size_t k) const {
    const auto e = journal->job(id);
    return e && pages[k] < e->pages.size() ? e->pages[pages[k]] : journal::PageProgress{};
  }
};

// The journal's word for how a page ended. A stop the user or the machine asked for lifted the
// pen; anything else (a reset, a lost port, an alarm) left the machine's position unknown.
const char* journal_state(link::StreamResult::Outcome outcome) {
  using O = link::StreamResult::Outcome;
  if (outcome == O::kDone) return journal::kDone;
  if (outcome == O::kCancelled || outcome == O::kRefused) return journal::kStopped;
  return journal::kInterrupted;
}

void print_summary(size_t i, size_t n, const text::PageInk& page, const PageJob& pj) {
  const machine::JobSummary s = pj.job.summary();
  std::fprintf(stderr,
               "page %zu/%zu: %zu lines, %zu strokes, %zu moves, %.1f mm pen-down, %.1f mm travel, "
               "about %s on the machine (rest-to-rest estimate)\n",
               i + 1, n, page.lines.size(), s.strokes, s.moves, s.pen_down_mm, s.travel_mm,
               clock_text(pj.estimate_s).c_str());
}

int stream_pages(const WriteArgs& a, const machine::Profile& profile, std::vector<PageJob>& jobs,
                 size_t pages, double page_w, double page_h, const JournalRun& jr) {
  std::unique_ptr<link::SerialPort> port;
#ifdef PENSCRIPT_WRITE_HAS_VM
  std::unique_ptr<vm::PtyServer> server;
  if (a.vm) {
    vm::VmOptions vo;
    vo.profile = profile;
    vo.faults = vm::parse_faults(a.vm_faults);
    server = std::make_unique<vm::PtyServer>(vo, a.vm_speed);
    const std::string path = server->start();
    std::fprintf(stderr, "virtual machine on %s at %gx real time\n", path.c_str(), a.vm_speed);
    port = std::make_unique<link::SerialPort>(path, a.baud);
  }
#else
  if (a.vm) throw std::runtime_error("this build has no virtual machine (src/vm)");
#endif
  if (!port) port = std::make_unique<link::SerialPort>(a.port, a.baud);
  const double speed = a.vm ? a.vm_speed : 1.0;

  link::StreamOptions so;
  so.pen_up_z = machine::Transform(profile).z_steps(profile.pen.up_z_mm);
  link::Streamer streamer(*port, so);
  streamer.connect();
  link::configure_machine(streamer, profile);  // before anything moves, on every connect
  const link::MachineInfo& info = streamer.info();
  std::fprintf(
      stderr, "connected: penscript %s, queue %ld, the profile's settings set%s\n",
      info.version.empty() ? "(running, no banner)" : info.version.c_str(), info.capacity,
      info.max_x >= 0 ? "" : " (no LIMITS: the travel was checked against the profile only)");

  g_cancel = false;
  std::signal(SIGINT, on_interrupt);
  int code = 0;
  std::string end_state = journal::kDone, end_message;
  for (size_t k = 0; k < jobs.size() && code == 0; ++k) {
    const size_t i = jobs[k].page;
    if (k > 0 && !a.vm) {
      std::fprintf(stderr, "page %zu/%zu: put in a fresh sheet and press Enter (Ctrl-D to stop) ",
                   i + 1, pages);
      std::string line;
      if (!std::getline(std::cin, line)) {
        end_state = journal::kStopped;
        end_message = "no fresh sheet for page " + std::to_string(i + 1);
        break;
      }
    }
    // A resumed page goes back pen-up to the first move not completed (machine/resume.h).
    const machine::ResumePlan plan = machine::plan_resume(jobs[k].job, jobs[k].first, so.pen_up_z);
    if (jobs[k].first > 0) {
      const machine::Job& job = jobs[k].job;
      const machine::Move& from = job.moves[jobs[k].first - 1];  // where the next move starts
      std::fprintf(stderr,
                   "page %zu/%zu: continuing at move %zu of %zu (stroke %d of %zu): pen-up to "
                   "(%.1f, %.1f) mm, then the rest\n",
                   i + 1, pages, jobs[k].first + 1, job.moves.size(),
                   job.moves[jobs[k].first].stroke + 1, job.strokes, job.page_x_mm(from),
                   job.page_y_mm(from));
    }
    std::optional<journal::ProgressWriter> journaled;
    if (jr.journal) journaled.emplace(*jr.journal, jr.id, jr.pages[k], jobs[k].job, jr.start(k));
    // Each page is its own job; a second page needs no second homing (the position is known).
    link::StreamOptions& page_options = streamer.options();
    page_options.home = k == 0;
    // After the last page the machine homes once more and says whether steps were lost.
    page_options.home_check = a.home_check && k + 1 == jobs.size();
    page_options.move_time_s = machine::move_times_s(plan.job, profile);
    for (double& t_s : page_options.move_time_s) t_s /= speed;  // in the link's (wall) time
#ifdef PENSCRIPT_WRITE_HAS_VM
    uint64_t sim_start = 0;
    if (server) {
      sim_start = server->with_machine([](vm::VirtualMachine& m) {
        m.clear_trace();
        return m.now_us();
      });
    }
#endif
    ProgressPrinter printer(i, pages);
    // Each move's life goes to the journal, in the page's original numbering.
    page_options.on_move = [&](long move, link::MoveEvent event) {
      if (!journaled || move < 0) return;
      const size_t n = plan.original_done(static_cast<size_t>(move) + 1);
      if (event == link::MoveEvent::kSent) {
        journaled->sent(n);
      } else if (event == link::MoveEvent::kAccepted) {
        journaled->accepted(n);
      } else {
        journaled->done(n);
      }
    };
    const link::StreamResult r = streamer.run(
        plan.job, [&](const link::Progress& p) { printer(p); }, &g_cancel);
    page_options.on_move = nullptr;  // it refers to this page's plan and journal writer
    printer.finish();
    if (journaled) journaled->flush();
    const link::Progress& p = r.progress;
    double machine_s = p.elapsed_s * speed;
#ifdef PENSCRIPT_WRITE_HAS_VM
    if (server) {
      machine_s =
          server->with_machine([](vm::VirtualMachine& m) { return m.now_us(); }) - sim_start;
      machine_s *= 1e-6;
    }
#endif
    std::fprintf(
        stderr,
        "page %zu/%zu: %zu of %zu moves done in %s (machine time), %.1f mm drawn, %zu underruns\n",
        i + 1, pages, p.done, p.total, clock_text(machine_s).c_str(), p.drawn_mm, p.underruns);
    if (r.outcome == link::StreamResult::Outcome::kDone && page_options.home_check) {
      const link::HomeCheck& hc = r.home_check;
      if (!hc.reported) {
        std::fprintf(stderr,
                     "home check: no report came from the machine (its DRIFT line was "
                     "lost or damaged, or it was not homed)\n");
      } else if (hc.lost_steps()) {
        std::fprintf(stderr,
                     "home check: %s; the strokes drawn after the steps were lost are shifted by "
                     "as much (a stalled or overloaded motor, or too high a speed)\n",
                     hc.text().c_str());
        code = 4;
      } else {
        std::fprintf(stderr, "home check: %s\n", hc.text().c_str());
      }
    }
    if (r.outcome != link::StreamResult::Outcome::kDone) {
      const size_t done = plan.original_done(p.done), total = jobs[k].job.moves.size();
      const std::string where = p.stroke < 0 ? "before the first stroke"
                                             : "in stroke " + std::to_string(p.stroke + 1) +
                                                   " of " + std::to_string(jobs[k].job.strokes);
      std::fprintf(stderr, "page %zu/%zu: %s; stopped after move %zu of %zu (%s)%s\n", i + 1, pages,
                   r.message.c_str(), done, total, where.c_str(),
                   r.pen_lifted ? ", pen lifted" : "");
      code = r.outcome == link::StreamResult::Outcome::kCancelled ? 130 : 3;
      end_state = journal_state(r.outcome);
      end_message = r.message;
      // Every move ran (the fault came during the closing home check, or before the last DONE was
      // confirmed): the page is on paper, and a resume would have nothing of it to redo.
      const bool page_complete = done == total;
      if (page_complete) {
        std::fprintf(stderr, "page %zu/%zu: every move was done: the page is complete\n", i + 1,
                     pages);
      }
      if (page_complete && k + 1 == jobs.size()) {
        end_state = journal::kDone;  // the exit code stays 3: the machine reset or went away
        end_message = "every move done, then: " + r.message;
      } else if (jr.journal) {
        const std::string from = page_complete ? "page " + std::to_string(jobs[k + 1].page + 1)
                                               : "move " + std::to_string(done + 1);
        std::fprintf(stderr,
                     "job %lld is in the journal (%s): `penscript write --resume %lld` and the "
                     "same --port or --vm homes the machine and continues from %s\n",
                     static_cast<long long>(jr.id), jr.journal->path().c_str(),
                     static_cast<long long>(jr.id), from.c_str());
      }
    }
#ifdef PENSCRIPT_WRITE_HAS_VM
    if (server) {
      ink::Ink trace = server->trace();
      if (!a.trace_file.empty()) {
        ink::save_json(trace, page_path(a.trace_file, i, pages), false);
      }
      if (!a.svg.empty()) {
        machine::PreviewOptions po;
        po.page_width_mm = page_w;
        po.page_height_mm = page_h;
        po.underlay = &jobs[k].intended;
        ink::save_svg(machine::preview_svg(trace, nullptr, po), page_path(a.svg, i, pages));
      }
    }
#endif
  }
  std::signal(SIGINT, SIG_DFL);
  if (jr.journal) jr.journal->set_state(jr.id, end_state, end_message);
#ifdef PENSCRIPT_WRITE_HAS_VM
  port.reset();
  if (server) server->stop();
#endif
  return code;
}

// Streams, and records in the journal how it ended when it ends with an error.
int stream_journaled(const WriteArgs& a, const machine::Profile& profile,
                     std::vector<PageJob>& jobs, size_t pages, double page_w, double page_h,
                     const JournalRun& jr) {
  try {
    return stream_pages(a, profile, jobs, pages, page_w, page_h, jr);
  } catch (const std::exception& e) {
    if (jr.journal) jr.journal->set_state(jr.id, journal::kFailed, e.what());
    throw;
  }
}

int run_write(const WriteArgs& a) {
  const std::string input = read_text(a);
  const machine::Profile profile =
      a.profile_file.empty() ? machine::default_profile() : machine::load_profile(a.profile_file);
  if (!a.dry_run && !a.vm && a.port.empty()) {
    throw std::invalid_argument("say where to write: --port /dev/ttyACM0, --vm, or --dry-run");
  }
  if (a.vm && !a.port.empty()) throw std::invalid_argument("--vm and --port exclude each other");
  if (!a.trace_file.empty() && !a.vm) {
    throw std::invalid_argument("--trace saves what the virtual machine drew: it needs --vm");
  }
  if (!a.vm_faults.empty() && !a.vm) {
    throw std::invalid_argument("--vm-faults makes the virtual machine misbehave: it needs --vm");
  }
#ifdef PENSCRIPT_WRITE_HAS_VM
  vm::parse_faults(a.vm_faults);  // a bad spelling is an error before anything is drawn
#endif

  std::unique_ptr<synth::Engine> engine = synth::make_engine(a.engine);
  synth::Options so;
  so.x_height_mm = a.size;
  so.bias = a.bias;
  so.temperature = a.temperature;
  so.seed = a.seed;
  so.style = a.style;

  const text::PageSize size =
      text::page_size(a.page, profile.axes[0].travel_mm - profile.page_offset_x_mm,
                      profile.axes[1].travel_mm - profile.page_offset_y_mm);
  text::LayoutOptions lo;
  lo.page.width_mm = size.width_mm;
  lo.page.height_mm = size.height_mm;
  lo.page.margin_top_mm = lo.page.margin_right_mm = lo.page.margin_bottom_mm =
      lo.page.margin_left_mm = a.margin;
  lo.page.line_spacing_mm = a.line_spacing;
  lo.page.align = text::align_from_string(a.align);
  lo.chars_per_line = a.chars_per_line;
  const text::Layout layout = text::lay_out(input, *engine, so, lo);
  const size_t n = layout.pages.size();
  if (a.only_page < 0 || static_cast<size_t>(a.only_page) > n) {
    throw std::invalid_argument("--only-page " + std::to_string(a.only_page) + ": the text has " +
                                std::to_string(n) + " page(s)");
  }
  std::fprintf(stderr, "%zu lines on %zu %s page%s (engine %s)%s\n", layout.lines, n,
               size.name.c_str(), n > 1 ? "s, each a separate job" : "", engine->name().c_str(),
               layout.shrunk_lines ? "; some lines were slightly shrunk to fit the width" : "");

  // Every page becomes a job and is checked against the machine before anything is sent.
  machine::Transform transform(profile);
  std::vector<PageJob> jobs;
  for (size_t i = 0; i < n; ++i) {
    PageJob pj;
    pj.page = i;
    pj.intended = layout.pages[i].ink;
    // Simplified to the machine's resolution and its strokes ordered within each line: the intended
    // ink is the shaped one, so the preview, the journal and a resume all see what is drawn.
    if (a.shaping) {
      pj.intended = machine::shape_page(pj.intended, machine::shape_options(profile),
                                        text::line_pitch_mm(lo.page, so.x_height_mm));
    }
    try {
      pj.job = transform.build_job(pj.intended);
    } catch (const machine::BoundsError& e) {
      throw std::runtime_error(
          "page " + std::to_string(i + 1) + ": " + e.what() +
          "; nothing was sent (try --page machine, a smaller --page or margin)");
    }
    pj.estimate_s = machine::job_time_s(pj.job, profile);
    print_summary(i, n, layout.pages[i], pj);
    jobs.push_back(std::move(pj));
  }
  for (size_t i = 0; i < n; ++i) {
    if (!a.ink_file.empty()) ink::save_json(jobs[i].intended, page_path(a.ink_file, i, n), false);
    if (!a.job_file.empty()) machine::save_job(jobs[i].job, page_path(a.job_file, i, n));
    if (!a.gcode.empty()) {
      machine::GcodeExportOptions go;
      go.servo = a.servo;
      write_file(page_path(a.gcode, i, n), machine::job_to_gcode(jobs[i].job, profile, go));
    }
    // On a VM run the picture is made after writing, from the VM's trace.
    if ((a.dry_run || !a.vm) && !a.svg.empty()) {
      machine::PreviewOptions po;
      po.page_width_mm = size.width_mm;
      po.page_height_mm = size.height_mm;
      po.show_travel = a.show_travel;
      ink::save_svg(machine::preview_svg(machine::job_to_ink(jobs[i].job), &jobs[i].job, po),
                    page_path(a.svg, i, n));
    }
  }
  if (a.dry_run) return 0;
  if (a.only_page) {
    std::vector<PageJob> one;
    one.push_back(std::move(jobs[static_cast<size_t>(a.only_page - 1)]));
    jobs = std::move(one);
  }

  // Every job sent is journaled first, so that wherever it stops it can be resumed. A default
  // journal that cannot be opened (a read-only home) does not stop the writing; one asked for does.
  std::unique_ptr<journal::Journal> jn;
  try {
    jn = std::make_unique<journal::Journal>(
        a.journal_path.empty() ? journal::Journal::default_path() : a.journal_path);
  } catch (const journal::JournalError& e) {
    if (!a.journal_path.empty()) throw;
    std::fprintf(stderr, "warning: %s; this job is not journaled and could not be resumed\n",
                 e.what());
  }
  nlohmann::json source = {{"command", "penscript write"},
                           {"text", input},
                           {"engine", engine->name()},
                           {"style", a.style},
                           {"seed", a.seed},
                           {"bias", a.bias},
                           {"temperature", a.temperature},
                           {"size_mm", a.size},
                           {"page", size.name},
                           {"page_mm", {size.width_mm, size.height_mm}},
                           {"margin_mm", a.margin},
                           {"line_spacing_mm", a.line_spacing},
                           {"align", a.align},
                           {"chars_per_line", a.chars_per_line},
                           {"pages", nlohmann::json::array()},
                           {"of_pages", n}};
  std::vector<machine::Job> page_jobs;
  JournalRun jr;
  jr.journal = jn.get();
  for (const PageJob& pj : jobs) {
    source["pages"].push_back(pj.page + 1);
    jr.pages.push_back(page_jobs.size());
    page_jobs.push_back(pj.job);
  }
  if (jn) {
    jn->settle_orphans();
    if (const auto left = jn->last_resumable()) {
      std::fprintf(stderr, "note: %s (`penscript write --resume %lld` continues it)\n",
                   journal::describe(*left).c_str(), static_cast<long long>(left->id));
    }
    jr.id = jn->begin(source.dump(), machine::profile_to_json(profile), page_jobs);
    std::fprintf(stderr, "journal: job %lld in %s\n", static_cast<long long>(jr.id),
                 jn->path().c_str());
  }
  return stream_journaled(a, profile, jobs, n, size.width_mm, size.height_mm, jr);
}

// `penscript write --resume [JOB]`: the last interrupted (or the given) job from the journal,
// continued after a fresh HOME from the first move not completed.
int run_resume(const WriteArgs& a) {
  if (!a.text.empty() || !a.file.empty()) {
    throw std::invalid_argument("--resume continues a job from the journal: give it no text");
  }
  if (a.dry_run) throw std::invalid_argument("--resume writes on the machine: not with --dry-run");
  if (!a.vm && a.port.empty()) {
    throw std::invalid_argument("say where to continue: --port /dev/ttyACM0 or --vm");
  }
  if (a.vm && !a.port.empty()) throw std::invalid_argument("--vm and --port exclude each other");
  const machine::Profile profile =
      a.profile_file.empty() ? machine::default_profile() : machine::load_profile(a.profile_file);
  journal::Journal jn(a.journal_path.empty() ? journal::Journal::default_path() : a.journal_path);
  jn.settle_orphans();
  std::optional<journal::JobEntry> entry;
  if (a.resume_job.empty() || a.resume_job == "last") {
    entry = jn.last_resumable();
    if (!entry) {
      std::string recent;
      for (const journal::JobEntry& e : jn.recent(3)) recent += "\n  " + journal::describe(e);
      throw std::runtime_error("nothing to resume: no interrupted or stopped job in " + jn.path() +
                               (recent.empty() ? std::string() : "; the last jobs:" + recent));
    }
  } else {
    int64_t id = 0;
    try {
      size_t used = 0;
      id = std::stoll(a.resume_job, &used);
      if (used != a.resume_job.size()) throw std::invalid_argument("");
    } catch (const std::exception&) {
      throw std::invalid_argument("--resume " + a.resume_job + ": a job number from the journal");
    }
    entry = jn.job(id);
    if (!entry) throw std::runtime_error("no job " + a.resume_job + " in " + jn.path());
  }
  const std::string refusal = journal::resume_refusal(*entry, machine::profile_to_json(profile));
  if (!refusal.empty()) throw std::runtime_error(refusal);
  std::fprintf(stderr, "resuming %s\n", journal::describe(*entry).c_str());
  if (!a.vm) {
    std::fprintf(stderr,
                 "the machine will home first (pen up, then to its switches): clear its way, leave "
                 "the paper where it is, and press Enter (Ctrl-D gives up) ");
    std::string line;
    if (!std::getline(std::cin, line)) {
      std::fprintf(stderr, "\nnot resumed; job %lld stays in the journal\n",
                   static_cast<long long>(entry->id));
      return 1;
    }
  }
  const nlohmann::json source = nlohmann::json::parse(entry->source_json, nullptr, false);
  double w = 148, h = 210;
  if (source.is_object() && source.contains("page_mm") && source["page_mm"].is_array() &&
      source["page_mm"].size() == 2) {
    w = source["page_mm"][0].get<double>();
    h = source["page_mm"][1].get<double>();
  }
  size_t of_pages = entry->pages.size();
  if (source.is_object() && source.value("of_pages", 0) > 0) of_pages = source["of_pages"];
  std::vector<PageJob> jobs;
  JournalRun jr;
  jr.journal = &jn;
  jr.id = entry->id;
  for (size_t p = entry->current_page(); p < entry->pages.size(); ++p) {
    PageJob pj;
    pj.job = jn.page_job(entry->id, p);
    pj.intended = machine::job_to_ink(pj.job);
    pj.first = entry->pages[p].done;
    pj.page = p;
    if (source.is_object() && source.contains("pages") && source["pages"].is_array() &&
        p < source["pages"].size()) {
      pj.page = source["pages"][p].get<size_t>() - 1;
    }
    jr.pages.push_back(p);
    jobs.push_back(std::move(pj));
  }
  jn.set_state(entry->id, journal::kRunning);
  return stream_journaled(a, profile, jobs, of_pages, w, h, jr);
}

int run_discard(const WriteArgs& a) {
  journal::Journal jn(a.journal_path.empty() ? journal::Journal::default_path() : a.journal_path);
  jn.settle_orphans();
  const auto entry = jn.job(a.discard);
  if (!entry) throw std::runtime_error("no job " + std::to_string(a.discard) + " in " + jn.path());
  if (entry->state == journal::kRunning) {
    throw std::runtime_error(journal::resume_refusal(*entry, entry->profile_json));
  }
  jn.set_state(entry->id, journal::kDiscarded, "discarded by the user");
  std::fprintf(stderr, "discarded %s\n", journal::describe(*entry).c_str());
  return 0;
}

const app::CommandRegistration kWrite{app::Command{
    "write", "write text in handwriting on the machine (or the virtual machine, or a preview)",
    [](CLI::App& sub) -> std::function<int()> {
      auto a = std::make_shared<WriteArgs>();
      sub.add_option("text", a->text, "the text to write (or --file)");
      sub.add_option("--file,-f", a->file, "read the text from a file ('-': standard input)");
      sub.add_option("--port", a->port, "serial port of the Pico, e.g. /dev/ttyACM0");
      sub.add_option("--baud", a->baud, "baud rate (USB CDC ignores it)")->capture_default_str();
      sub.add_flag("--vm", a->vm, "write on the virtual machine, served on a pseudo-terminal");
      sub.add_option("--vm-speed", a->vm_speed, "virtual machine speed, times real time")
          ->capture_default_str()
          ->check(CLI::PositiveNumber);
      sub.add_option("--vm-faults", a->vm_faults,
                     "faults the virtual machine injects, as `penscript vm --faults`: "
                     "drop=P,corrupt=P,dup=P,skip=P,reset-at=S,close-at=S,switch-at=AXIS@S,seed=N");
      sub.add_flag("!--no-shaping", a->shaping,
                   "write each page's ink as laid out: no simplification to the machine's "
                   "resolution, no reordering of the strokes within a line");
      sub.add_flag("!--no-home-check", a->home_check,
                   "do not home after the last page to check for lost steps");
      sub.add_option("--engine", a->engine, "handwriting engine")->capture_default_str();
      sub.add_option("--style", a->style, "engine style (a font, writer=N, a style file)");
      sub.add_option("--seed", a->seed, "same seed, same handwriting")->capture_default_str();
      sub.add_option("--bias", a->bias, "neatness: 0 wild, larger neater")->capture_default_str();
      sub.add_option("--temperature", a->temperature,
                     "rnn: sampling noise after the bias, 0 = the means")
          ->capture_default_str()
          ->check(CLI::Range(0.0, 3.0));
      sub.add_option("--size", a->size, "x-height in mm")
          ->capture_default_str()
          ->check(CLI::Range(0.5, 50.0));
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
      sub.add_option("--profile", a->profile_file,
                     "machine profile JSON (default: profiles/default.json)");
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
      sub.add_option("--journal", a->journal_path,
                     "the job journal (default: $XDG_DATA_HOME/penscript/journal.db or "
                     "~/.local/share/penscript/journal.db)");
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
