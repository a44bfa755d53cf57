// penscript plot: drawings (SVG, G-code) and pages of drawings and handwriting (--page page.json)
// -> one page of ink -> a job -> the machine (a Pico on a serial port, the virtual machine in this
// process, or only a preview with --dry-run). The job and its run are the pipeline's
// (src/pipeline).
#include <atomic>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "command.h"
#include "ink/deviation.h"
#include "ink/ink_json.h"
#include "link/serial_port.h"
#include "machine/gcode_export.h"
#include "output_files.h"
#include "pipeline/block_writer.h"
#include "pipeline/page_job.h"
#include "pipeline/run.h"
#include "plot/drawing_page.h"
#include "plot/page_json.h"
#if __has_include("vm/in_process_transport.h")
#include "vm/in_process_transport.h"
#define PENSCRIPT_PLOT_HAS_VM 1
#endif

namespace {

struct PlotArgs {
  std::string file, page_file;
  std::string at, fit, anchor = "bounds", order = "greedy", page_size = "A5";
  double scale = 1, rotate = 0, tolerance = 0.02;
  bool outline_fills = false;
  // G-code
  double pen_down_z = 0;
  std::string z_down = "below";
  bool flip_y = false, lenient = false;
  // where
  bool dry_run = false, vm = false, servo = false, show_travel = false;
  std::string port, profile_file;
  int baud = 115200;
  // outputs
  std::string svg, ink_file, gcode, trace_file;
};

std::atomic<bool> g_cancel{false};
extern "C" void on_plot_interrupt(int) {
  g_cancel = true;
  std::signal(SIGINT, SIG_DFL);
}

plot::Vec2 page_size(const std::string& text) {
  if (text.find_first_of("0123456789") == 0) return plot::parse_pair(text, "--page-size");
  return plot::named_page_size(text);
}

// One drawing on its own page, from the command line's placement options.
plot::Page single_drawing_page(const PlotArgs& a) {
  plot::DrawingOptions o;
  o.svg.tolerance_mm = o.gcode.arc_tolerance_mm = a.tolerance;
  o.svg.outline_fills = a.outline_fills;
  o.gcode.pen_down_z = a.pen_down_z;
  if (a.z_down != "below" && a.z_down != "above")
    throw std::invalid_argument("--z-down must be below or above");
  o.gcode.z_rule = a.z_down == "below" ? plot::GcodeOptions::ZRule::kDownAtOrBelow
                                       : plot::GcodeOptions::ZRule::kDownAtOrAbove;
  o.gcode.flip_y = a.flip_y;
  o.gcode.lenient = a.lenient;
  plot::PageItem item;
  item.kind = plot::PageItem::Kind::kDrawing;
  item.drawing.source = a.file;
  item.drawing.drawing = plot::load_drawing(a.file, o);
  plot::Placement& p = item.drawing.placement;
  // Without --at, a drawing keeps its own place on the page (its SVG page is the paper).
  p.anchor = a.at.empty() && a.anchor == "bounds" ? plot::Placement::Anchor::kDocument
             : a.anchor == "document"             ? plot::Placement::Anchor::kDocument
                                                  : plot::Placement::Anchor::kBounds;
  if (a.anchor != "bounds" && a.anchor != "document")
    throw std::invalid_argument("--anchor must be bounds or document");
  if (!a.at.empty()) p.at = plot::parse_pair(a.at, "--at");
  if (!a.fit.empty()) {
    p.fit = plot::parse_pair(a.fit, "--fit");
    if (a.at.empty()) p.anchor = plot::Placement::Anchor::kBounds;
  }
  p.scale = a.scale;
  p.rotate_degrees = a.rotate;
  item.drawing.order = plot::order_from_string(a.order);
  plot::Page page;
  const plot::Vec2 size = page_size(a.page_size);
  page.width_mm = size.x;
  page.height_mm = size.y;
  page.items.push_back(std::move(item));
  return page;
}

// Every tenth of the moves, a line.
class PlotProgress : public pipeline::RunObserver {
 public:
  void progress(const pipeline::PageProgress& pp) override {
    const link::Progress& p = pp.link;
    const int decile = p.total ? static_cast<int>(10 * p.done / p.total) : 10;
    if (decile == last_decile_) return;
    last_decile_ = decile;
    std::fprintf(stderr, "%d%% (%zu/%zu moves, %.0f of %.0f mm drawn)\n", decile * 10, p.done,
                 p.total, p.drawn_mm, p.total_draw_mm);
  }
  void page_finished(const pipeline::PageEnd& end) override {
    const link::StreamResult& r = end.result;
    if (r.outcome == link::StreamResult::Outcome::kDone) return;
    std::fprintf(stderr, "stopped at move %zu of %zu: %s\n", r.progress.done, r.progress.total,
                 r.message.c_str());
    code = r.outcome == link::StreamResult::Outcome::kCancelled ? 130 : 3;
  }
  int code = 0;

 private:
  int last_decile_ = -1;
};

#ifdef PENSCRIPT_PLOT_HAS_VM
// How far what the virtual machine drew is from the drawing, and the trace's files.
void report_trace(const PlotArgs& a, vm::VirtualMachine& machine, const ink::Ink& intended,
                  const plot::Page& page) {
  const ink::Ink trace = machine.trace();
  std::fprintf(stderr, "done in %.0f s of machine time\n",
               static_cast<double>(machine.now_us()) * 1e-6);
  if (ink::point_count(intended) > 0 && ink::point_count(trace) > 0) {
    ink::DeviationOptions o;
    o.sample_mm = 0.1;           // a whole page: coarser than the benchmark's 0.02 mm
    o.keep_above_mm = INFINITY;  // no pictures of the large samples here
    const ink::DeviationReport d = ink::measure_deviation(intended, trace, o);
    std::fprintf(
        stderr,
        "deviation of the drawn trace from the drawing: mean %.3f mm, 95%% %.3f mm, max %.3f mm; "
        "drawing to trace: max %.3f mm\n",
        d.drawn_to_intended_mean_mm, d.drawn_to_intended_p95_mm, d.drawn_to_intended_max_mm,
        d.intended_to_drawn_max_mm);
  } else {
    std::fprintf(stderr, "no deviation measured: the drawing or the trace has no ink\n");
  }
  if (!a.trace_file.empty()) ink::save_json(trace, a.trace_file, false);
  if (!a.svg.empty()) app::save_trace_svg(trace, intended, page.width_mm, page.height_mm, a.svg);
}
#endif

int stream(const PlotArgs& a, const machine::Profile& profile,
           const std::vector<pipeline::PageJob>& jobs, const plot::Page& page) {
  std::unique_ptr<link::Transport> transport;
#ifdef PENSCRIPT_PLOT_HAS_VM
  vm::InProcessTransport* machine_vm = nullptr;
  if (a.vm) {
    vm::VmOptions vo;
    vo.profile = profile;
    auto t = std::make_unique<vm::InProcessTransport>(vo);
    machine_vm = t.get();
    transport = std::move(t);
    std::fprintf(stderr, "virtual machine in this process (simulated time)\n");
  }
#else
  if (a.vm) throw std::runtime_error("this build has no virtual machine (src/vm)");
  (void)page;
#endif
  if (!transport) transport = std::make_unique<link::SerialPort>(a.port, a.baud);
  link::Streamer streamer(*transport, pipeline::stream_options(profile));
  const link::MachineInfo info = pipeline::connect_machine(streamer, profile);
  std::fprintf(stderr, "connected: penscript %s, queue %ld, the profile's settings set\n",
               info.version.empty() ? "(running, no banner)" : info.version.c_str(), info.capacity);
  pipeline::RunOptions ro;
  ro.stop = &g_cancel;
  PlotProgress report;
  g_cancel = false;
  std::signal(SIGINT, on_plot_interrupt);
  pipeline::run_jobs(streamer, profile, jobs, ro, report);
  std::signal(SIGINT, SIG_DFL);
#ifdef PENSCRIPT_PLOT_HAS_VM
  if (machine_vm) report_trace(a, machine_vm->machine(), jobs.front().intended, page);
#endif
  return report.code;
}

int run_plot(const PlotArgs& a) {
  if (a.file.empty() == a.page_file.empty())
    throw std::invalid_argument("give a drawing file or --page page.json (one)");
  if (!a.dry_run && !a.vm && a.port.empty()) {
    throw std::invalid_argument("say where to plot: --port /dev/ttyACM0, --vm, or --dry-run");
  }
  if (a.vm && !a.port.empty()) throw std::invalid_argument("--vm and --port exclude each other");
  if (!a.trace_file.empty() && !a.vm) throw std::invalid_argument("--trace needs --vm");
  const machine::Profile profile =
      a.profile_file.empty() ? machine::default_profile() : machine::load_profile(a.profile_file);

  const plot::Page page =
      a.page_file.empty() ? single_drawing_page(a) : plot::load_page(a.page_file);
  pipeline::EngineTextWriter writer;
  const plot::Composition c = plot::compose(page, &writer);
  for (const std::string& n : c.notes) std::fprintf(stderr, "note: %s\n", n.c_str());
  std::fprintf(stderr,
               "%zu strokes, %zu points, %.1f mm pen-down; drawings' pen-up travel %.1f mm -> %.1f "
               "mm (order %s)\n",
               c.ink.strokes.size(), ink::point_count(c.ink), ink::pen_down_length(c.ink),
               c.pen_up_before_mm, c.pen_up_after_mm,
               a.page_file.empty() ? a.order.c_str() : "per item");
  if (c.ink.strokes.empty()) throw std::runtime_error("nothing to draw");

  std::vector<pipeline::PageJob> jobs;
  try {
    jobs = pipeline::plan_jobs({c.ink}, profile);
  } catch (const pipeline::PageBoundsError& e) {
    throw std::runtime_error(
        std::string(e.what()) +
        "; nothing was sent (move it with --at, shrink it with --scale or --fit)");
  }
  const machine::Job& job = jobs.front().job;
  const machine::JobSummary s = job.summary();
  std::fprintf(stderr, "job: %zu moves, %.1f mm travel, about %.0f s on the machine\n", s.moves,
               s.travel_mm, jobs.front().estimate_s);
  if (!a.ink_file.empty()) ink::save_json(c.ink, a.ink_file, false);
  if (!a.gcode.empty()) {
    machine::GcodeExportOptions go;
    go.servo = a.servo;
    app::write_file(a.gcode, machine::job_to_gcode(job, profile, go));
  }
  if (a.dry_run) {
    if (!a.svg.empty()) {
      app::save_preview_svg(job, page.width_mm, page.height_mm, a.show_travel, a.svg);
    }
    return 0;
  }
  return stream(a, profile, jobs, page);
}

const app::CommandRegistration kPlot{app::Command{
    "plot", "plot a drawing (SVG, G-code) or a page of drawings and handwriting (--page page.json)",
    [](CLI::App& sub) -> std::function<int()> {
      auto a = std::make_shared<PlotArgs>();
      sub.add_option("file", a->file, "the drawing: .svg, or G-code (.gcode .nc .ngc ...)");
      sub.add_option("--page", a->page_file,
                     "a page description (docs/plot.md) instead of one file");
      sub.add_option("--at", a->at,
                     "X,Y in page mm for the drawing's top-left corner (default: where it is)");
      sub.add_option("--scale", a->scale, "scale factor")
          ->capture_default_str()
          ->check(CLI::PositiveNumber);
      sub.add_option("--rotate", a->rotate, "degrees, clockwise on the page")
          ->capture_default_str();
      sub.add_option("--fit", a->fit, "WxH: scale to fit a box this size in mm (at --at), centred");
      sub.add_option("--anchor", a->anchor,
                     "bounds (--at moves the drawn lines) or document (its origin)")
          ->capture_default_str();
      sub.add_option("--order", a->order, "stroke order: greedy, 2opt or none")
          ->capture_default_str();
      sub.add_option("--tolerance", a->tolerance, "curve flattening tolerance, mm")
          ->capture_default_str()
          ->check(CLI::Range(0.0005, 5.0));
      sub.add_flag("--outline-fills", a->outline_fills,
                   "draw the outlines of filled shapes without a stroke");
      sub.add_option("--page-size", a->page_size, "A5, A4, A3, A6, Letter or WxH in mm")
          ->capture_default_str();
      sub.add_option("--pen-down-z", a->pen_down_z, "G-code: the Z where the pen is down")
          ->capture_default_str();
      sub.add_option("--z-down", a->z_down, "G-code: pen down at Z below or above --pen-down-z")
          ->capture_default_str();
      sub.add_flag("--flip-y", a->flip_y, "G-code: Y grows up in the file (most plotter G-code)");
      sub.add_flag("--lenient", a->lenient,
                   "G-code: skip unknown codes with a warning instead of refusing");
      sub.add_flag("--dry-run", a->dry_run,
                   "do not plot: only read, place, check and write the outputs");
      sub.add_flag("--vm", a->vm,
                   "plot on the virtual machine in this process (simulated time), measure it");
      sub.add_option("--port", a->port, "serial port of the Pico, e.g. /dev/ttyACM0");
      sub.add_option("--baud", a->baud, "baud rate (USB CDC ignores it)")->capture_default_str();
      sub.add_option("--profile", a->profile_file,
                     "machine profile JSON (default: profiles/default.json)");
      sub.add_option("--svg", a->svg, "preview SVG (with --vm: the trace over the drawing)");
      sub.add_flag("--show-travel", a->show_travel, "preview: pen-up travel as dashed lines");
      sub.add_option("--ink", a->ink_file, "the page's ink as JSON (page mm)");
      sub.add_option("--gcode", a->gcode, "the job as G-code for other plotters");
      sub.add_flag("--servo", a->servo, "--gcode: pen as M3/M5 servo commands instead of Z");
      sub.add_option("--trace", a->trace_file, "--vm: the drawn trace as ink JSON");
      return [a] { return run_plot(*a); };
    }}};

}  // namespace
