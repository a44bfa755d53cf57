#include "session.h"

#include <glob.h>

#include <chrono>
#include <cmath>
#include <condition_variable>
#include <deque>
#include <map>
#include <optional>

#include "api_error.h"
#include "drawing_library.h"
#include "drawing_pages.h"
#include "event_hub.h"
#include "journal/journal.h"
#include "journal/progress_writer.h"
#include "journal/resume_check.h"
#include "link/machine_settings.h"
#include "link/serial_port.h"
#include "link/streamer.h"
#include "machine/job_time.h"
#include "machine/preview.h"
#include "machine/resume.h"
#include "machine/shaping.h"
#include "machine/transform.h"
#include "store.h"
#include "synth/caching_engine.h"
#include "synth/engine.h"
#include "text/layout.h"
#include "text/page.h"
#include "vm/pty_server.h"
#include "z_fit.h"

namespace server {

using nlohmann::json;
namespace link = penscript::link;

namespace {

double number(const json& body, const char* key, double fallback, double lo, double hi) {
  if (!body.contains(key) || body[key].is_null()) return fallback;
  if (!body[key].is_number()) throw ApiError(400, std::string("'") + key + "' must be a number");
  const double v = body[key].get<double>();
  if (!std::isfinite(v) || v < lo || v > hi) {
    throw ApiError(400, std::string("'") + key + "' must be between " + std::to_string(lo) +
                            " and " + std::to_string(hi));
  }
  return v;
}

std::string text_field(const json& body, const char* key, const std::string& fallback) {
  if (!body.contains(key) || body[key].is_null()) return fallback;
  if (!body[key].is_string()) throw ApiError(400, std::string("'") + key + "' must be a string");
  return body[key].get<std::string>();
}

bool flag(const json& body, const char* key, bool fallback) {
  if (!body.contains(key) || body[key].is_null()) return fallback;
  if (!body[key].is_boolean())
    throw ApiError(400, std::string("'") + key + "' must be true or false");
  return body[key].get<bool>();
}

// Characters, not bytes: UTF-8 continuation bytes do not count.
size_t utf8_length(const std::string& s) {
  size_t n = 0;
  for (unsigned char c : s) n += (c & 0xC0) != 0x80;
  return n;
}

struct PageJob {
  ink::Ink intended;
  machine::Job job;
  double estimate_s = 0;
  size_t first = 0;         // moves already completed (a resumed page continues from there)
  size_t journal_page = 0;  // its page in the job journal
};

// The journal's word for how a page ended: a stop asked for lifted the pen; anything else (a
// reset, a lost port, an alarm) left the machine's position unknown.
const char* journal_state(link::StreamResult::Outcome outcome) {
  using O = link::StreamResult::Outcome;
  if (outcome == O::kDone) return journal::kDone;
  if (outcome == O::kCancelled || outcome == O::kRefused) return journal::kStopped;
  return journal::kInterrupted;
}

struct Plan {
  std::vector<PageJob> pages;
  size_t lines = 0;
  double width_mm = 0, height_mm = 0;
  std::vector<std::string> warnings;
  DrawingPages drawings;  // the placed drawings' boxes and notes (its pages are moved out)
  std::vector<ink::Box> text_boxes;  // the handwriting's extent on each page
};

// What of a write request is kept (the store's job and the journal): the fields plan() reads,
// after it accepted them, and nothing else a client sent along.
json request_record(const json& body) {
  static const char* const kFields[] = {"text",  "engine",  "style",       "bias",
                                        "size",  "page",    "margin",      "seed",
                                        "align", "shaping", "line_spacing"};
  static const char* const kPlacement[] = {"id", "at", "scale", "fit", "rotate", "page", "order"};
  json kept = json::object();
  for (const char* key : kFields) {
    if (body.contains(key) && !body[key].is_null()) kept[key] = body[key];
  }
  if (body.contains("drawings") && body["drawings"].is_array()) {
    json placements = json::array();
    for (const json& d : body["drawings"]) {
      json p = json::object();
      for (const char* key : kPlacement) {
        if (d.is_object() && d.contains(key)) p[key] = d[key];
      }
      placements.push_back(std::move(p));
    }
    kept["drawings"] = std::move(placements);
  }
  return kept;
}

bool blank(const std::string& text) {
  return text.find_first_not_of(" \t\r\n") == std::string::npos;
}

}  // namespace

struct Session::Impl {
  ServerOptions options;
  Store& store;
  EventHub& hub;
  DrawingLibrary drawings;
  journal::Journal journal;    // the jobs' moves and progress, in the same SQLite file as the store
  json interrupted = nullptr;  // the last job that can be resumed, as the Write page offers it

  // The engines, each made once (the network takes a second to load) and remembering the ink it
  // last wrote, so that a preview after a drawing moved, and the Write after the preview, do not
  // sample the network again for the same text (synth/caching_engine.h).
  std::mutex engines_mu;
  std::map<std::string, std::unique_ptr<synth::CachingEngine>> engines;

  std::mutex mu;  // the profile, the connection and everything about the current job
  machine::Profile profile;
  std::unique_ptr<vm::PtyServer> vm_server;
  std::unique_ptr<link::SerialPort> port;
  std::unique_ptr<link::Streamer> streamer;
  std::string link_name, banner, machine_state = "DISCONNECTED";
  bool homed = false;
  long pos[3] = {0, 0, 0};  // steps
  std::deque<std::string> errors;
  json job = nullptr;  // the current or last job, as the UI shows it

  // One worker runs a job, a homing or a jog; the link belongs to it until it finishes.
  std::thread worker;
  std::atomic<bool> busy{false}, cancel{false};
  std::thread poller;
  std::atomic<bool> running{false};
  std::condition_variable wake;

  Impl(const ServerOptions& o, Store& s, EventHub& h)
      : options(o), store(s), hub(h), drawings(s, drawing_limits(o)), journal(o.database) {}

  static DrawingLimits drawing_limits(const ServerOptions& o) {
    DrawingLimits l;
    l.max_bytes = o.max_drawing_bytes;
    return l;
  }

  // What the Write page shows of the last job that can be resumed (null: none).
  void refresh_interrupted() {  // mu held (or not yet shared)
    const std::optional<journal::JobEntry> e = journal.last_resumable();
    if (!e) {
      interrupted = nullptr;
      return;
    }
    const json source = json::parse(e->source_json, nullptr, false);
    interrupted = {{"id", e->id},
                   {"state", e->state},
                   {"updated", e->updated},
                   {"message", e->message},
                   {"moves_done", e->moves_done()},
                   {"moves_total", e->moves_total()},
                   {"page", std::min(e->current_page() + 1, e->pages.size())},
                   {"pages", e->pages.size()},
                   {"text", source.is_object() ? source.value("text", "") : ""},
                   {"refusal", journal::resume_refusal(*e, machine::profile_to_json(profile))}};
  }

  void load_profile() {
    profile = options.profile_path.empty() ? machine::default_profile()
                                           : machine::load_profile(options.profile_path);
    if (auto saved = store.setting("profile")) {
      try {
        profile = machine::parse_profile(*saved);
      } catch (const std::exception& e) {
        add_error(std::string("the saved profile was ignored: ") + e.what());
      }
    }
    if (auto origin = store.setting("page_origin")) {
      json o = json::parse(*origin, nullptr, false);
      if (o.is_array() && o.size() == 2 && o[0].is_number() && o[1].is_number()) {
        profile.page_offset_x_mm = o[0];
        profile.page_offset_y_mm = o[1];
      }
    }
  }

  void add_error(const std::string& message) {  // mu held
    errors.push_back(message);
    while (errors.size() > 20) errors.pop_front();
    hub.publish("error-message", json{{"message", message}}.dump());
  }

  void disconnect() {  // mu held, no worker
    streamer.reset();
    port.reset();
    if (vm_server) vm_server->stop();
    vm_server.reset();
    link_name.clear();
    banner.clear();
    machine_state = "DISCONNECTED";
    homed = false;
  }

  void connect_to(const std::string& serial) {  // mu held, no worker
    disconnect();
    try {
      std::string device = serial;
      if (device.empty()) {
        vm::VmOptions vo;
        vo.profile = profile;
        vm_server = std::make_unique<vm::PtyServer>(vo, options.vm_speed);
        device = vm_server->start();
        link_name = "virtual machine";
      } else {
        link_name = serial;
      }
      port = std::make_unique<link::SerialPort>(device);
      link::StreamOptions so;
      so.pen_up_z = machine::Transform(profile).z_steps(profile.pen.up_z_mm);
      streamer = std::make_unique<link::Streamer>(*port, so);
      const link::MachineInfo info = streamer->connect();
      link::configure_machine(*streamer, profile);  // the profile's settings, before any job
      banner = info.version.empty() ? "(running, no banner)" : info.version;
      poll_status();
    } catch (const std::exception& e) {
      const std::string where = link_name.empty() ? serial : link_name;
      disconnect();
      add_error("cannot connect to " + where + ": " + e.what());
      throw ApiError(502, "cannot connect to " + where + ": " + e.what());
    }
  }

  void poll_status() {  // mu held, no worker
    for (const link::Message& m : streamer->command("STATUS\n")) {
      if (m.kind != link::Message::Kind::kStatus) continue;
      machine_state = m.state;
      homed = m.homed;
      pos[0] = m.x;
      pos[1] = m.y;
      pos[2] = m.z;
    }
  }

  json position_json() const {
    return {{"x", pos[0] / profile.axes[0].steps_per_mm()},
            {"y", pos[1] / profile.axes[1].steps_per_mm()},
            {"z", pos[2] / profile.axes[2].steps_per_mm()}};
  }

  json status_json() {  // mu held
    json s = {{"connected", streamer != nullptr},
              {"link", link_name},
              {"banner", banner},
              {"state", busy ? (job.is_object() && job["state"] == "paused" ? "PAUSED" : "MOVING")
                             : machine_state},
              {"homed", homed},
              {"busy", busy.load()},
              {"page_origin", {profile.page_offset_x_mm, profile.page_offset_y_mm}},
              {"errors", json(std::vector<std::string>(errors.begin(), errors.end()))},
              {"job", job},
              {"interrupted", interrupted}};
    if (streamer) s["position"] = position_json();
    return s;
  }

  Plan plan(const json& body) {
    const std::string text = text_field(body, "text", "");
    if (utf8_length(text) > options.max_text_chars) {
      throw ApiError(413, "the text has " + std::to_string(utf8_length(text)) +
                              " characters; the server writes at most " +
                              std::to_string(options.max_text_chars) + " at a time");
    }
    synth::Engine* engine = nullptr;
    try {
      engine = &engine_named(text_field(body, "engine", synth::default_engine_name()));
    } catch (const std::exception& e) {
      throw ApiError(400, e.what());
    }
    synth::Options so;
    so.x_height_mm = number(body, "size", 2.5, 0.5, 50);
    so.bias = number(body, "bias", 0.75, 0, 10);
    so.seed = static_cast<uint64_t>(number(body, "seed", 1, 0, 4e9));
    so.style = text_field(body, "style", "");
    const machine::Profile p = profile_copy();
    text::PageSize size;
    try {
      size =
          text::page_size(text_field(body, "page", "A5"), p.axes[0].travel_mm - p.page_offset_x_mm,
                          p.axes[1].travel_mm - p.page_offset_y_mm);
    } catch (const std::exception& e) {
      throw ApiError(400, e.what());
    }
    text::LayoutOptions lo;
    lo.page.width_mm = size.width_mm;
    lo.page.height_mm = size.height_mm;
    const double margin = number(body, "margin", 12, 0, 200);
    lo.page.margin_top_mm = lo.page.margin_right_mm = lo.page.margin_bottom_mm =
        lo.page.margin_left_mm = margin;
    lo.page.line_spacing_mm = number(body, "line_spacing", 0, 0, 200);
    try {
      lo.page.align = text::align_from_string(text_field(body, "align", "left"));
    } catch (const std::exception& e) {
      throw ApiError(400, e.what());
    }
    Plan plan;
    plan.width_mm = size.width_mm;
    plan.height_mm = size.height_mm;
    const json placements = body.value("drawings", json());
    const bool has_drawings = placements.is_array() && !placements.empty();
    std::vector<ink::Ink> text_pages;
    // A page of drawings alone needs no text; otherwise the text must be there to write.
    if (!(has_drawings && blank(text))) {
      text::Layout layout;
      try {
        layout = text::lay_out(text, *engine, so, lo);
      } catch (const std::exception& e) {
        throw ApiError(400, e.what());  // empty text, characters the engine cannot write
      }
      plan.lines = layout.lines;
      if (layout.shrunk_lines) plan.warnings.push_back("some lines were shrunk to fit the width");
      // Simplified to the machine's resolution and its strokes ordered within each line, as
      // `penscript write` does (machine/shaping.h): the preview shows what is drawn.
      const bool shaping = flag(body, "shaping", true);
      const double pitch = text::line_pitch_mm(lo.page, so.x_height_mm);
      for (text::PageInk& page : layout.pages) {
        text_pages.push_back(shaping
                                 ? machine::shape_page(page.ink, machine::shape_options(p), pitch)
                                 : std::move(page.ink));
      }
    }
    for (const ink::Ink& page : text_pages) plan.text_boxes.push_back(ink::bounds(page));
    plan.drawings =
        place_drawings(std::move(text_pages), size.width_mm, size.height_mm, placements, drawings);
    for (const std::string& n : plan.drawings.notes) plan.warnings.push_back(n);
    for (const std::string& n : plan.drawings.off_page) plan.warnings.push_back(n);
    machine::Transform transform(p);
    for (ink::Ink& page : plan.drawings.pages) {
      PageJob pj;
      pj.intended = std::move(page);
      try {
        pj.job = transform.build_job(pj.intended);
      } catch (const machine::BoundsError& e) {
        throw ApiError(400, std::string(e.what()) +
                                (has_drawings ? " (move or shrink the drawing, or choose a smaller "
                                                "page or margin)"
                                              : " (choose a smaller page or margin)"));
      }
      pj.estimate_s = machine::job_time_s(pj.job, p);
      plan.pages.push_back(std::move(pj));
    }
    plan.drawings.pages.clear();
    return plan;
  }

  synth::Engine& engine_named(const std::string& name) {
    std::lock_guard<std::mutex> lock(engines_mu);
    auto it = engines.find(name);
    if (it == engines.end()) {
      it = engines.emplace(name, std::make_unique<synth::CachingEngine>(synth::make_engine(name)))
               .first;
    }
    return *it->second;
  }

  machine::Profile profile_copy() {
    std::lock_guard<std::mutex> lock(mu);
    return profile;
  }

  void require_idle_connection() {  // mu held
    if (busy) throw ApiError(409, "the machine is busy with a job; stop it first");
    if (!streamer) throw ApiError(409, "no machine connected (Machine page: connect)");
  }

  void publish_job() {  // mu held
    hub.publish("job", job.dump());
  }

  // Runs the jobs on the worker; `home` homes before the first. `record` is the job id in the
  // store (0: a homing or a jog, not recorded), `journaled` its id in the journal (0: none);
  // `done_already` counts the moves a resumed job completed before.
  void launch(std::vector<PageJob> pages, bool home, int64_t record, const std::string& kind,
              int64_t journaled = 0, size_t done_already = 0) {
    if (worker.joinable()) worker.join();
    busy = true;
    cancel = false;
    streamer->set_paused(false);
    size_t total = done_already;
    for (const PageJob& pj : pages) total += pj.job.moves.size() - pj.first;
    job = {{"id", record},         {"kind", kind},
           {"state", "running"},   {"moves_done", done_already},
           {"moves_total", total}, {"message", ""}};
    if (journaled) job["journal_id"] = journaled;
    publish_job();
    worker =
        std::thread([this, pages = std::move(pages), home, record, total, journaled, done_already] {
          run_worker(pages, home, record, total, journaled, done_already);
        });
  }

  void run_worker(const std::vector<PageJob>& pages, bool home, int64_t record, size_t total,
                  int64_t journaled, size_t done_already) {
    const machine::Profile p = profile_copy();
    const double speed = vm_server ? options.vm_speed : 1.0;
    size_t done_before = done_already;
    std::string state = "done", message;
    auto last_store = std::chrono::steady_clock::now();
    std::chrono::steady_clock::time_point last_publish;  // of the job's progress and the pen
    try {
      for (size_t i = 0; i < pages.size() || (pages.empty() && i == 0); ++i) {
        static const PageJob kNothing;
        const PageJob& page = pages.empty() ? kNothing : pages[i];
        link::StreamOptions& so = streamer->options();
        // A resumed page goes back pen-up to the first move not completed (machine/resume.h).
        const machine::ResumePlan plan = machine::plan_resume(page.job, page.first, so.pen_up_z);
        const machine::Job& j = plan.job;
        std::optional<journal::ProgressWriter> writer;
        if (journaled) {
          const auto e = journal.job(journaled);
          writer.emplace(journal, journaled, page.journal_page, page.job,
                         e && page.journal_page < e->pages.size() ? e->pages[page.journal_page]
                                                                  : journal::PageProgress{});
        }
        so.home = home && i == 0;
        so.move_time_s = machine::move_times_s(j, p);
        for (double& t : so.move_time_s) t /= speed;
        size_t page_done = page.first;  // moves of the page's original job completed
        so.on_move = [&](long move, link::MoveEvent event) {
          if (!writer || move < 0) return;
          const size_t n = plan.original_done(static_cast<size_t>(move) + 1);
          if (event == link::MoveEvent::kSent) {
            writer->sent(n);
          } else if (event == link::MoveEvent::kAccepted) {
            writer->accepted(n);
          } else {
            writer->done(n);
          }
        };
        const link::StreamResult r = streamer->run(
            j,
            [&](const link::Progress& pr) {
              page_done = plan.original_done(pr.done);
              std::lock_guard<std::mutex> lock(mu);
              job["moves_done"] = done_before + page_done - page.first;
              if (pr.remaining_s >= 0) job["eta_s"] = pr.remaining_s;
              const json state_before = job["state"];
              if (!streamer->paused() || job["state"] != "paused") {
                job["state"] = streamer->paused() ? "paused" : "running";
              }
              const machine::Move* last = pr.done > 0 ? &j.moves[pr.done - 1] : nullptr;
              if (last) {
                pos[0] = last->x;
                pos[1] = last->y;
                pos[2] = last->z;
              }
              // At most 20 updates a second (a change of state at once): the virtual machine at
              // 400x finishes hundreds of moves a second, more than a browser redraws.
              const auto now = std::chrono::steady_clock::now();
              if (job["state"] != state_before ||
                  now - last_publish >= std::chrono::milliseconds(50)) {
                last_publish = now;
                publish_job();
                if (last) {
                  hub.publish("position", json{{"page", i},
                                               {"x_mm", j.page_x_mm(*last)},
                                               {"y_mm", j.page_y_mm(*last)},
                                               {"down", last->kind == machine::MoveKind::kDraw}}
                                              .dump());
                }
              }
              if (record && now - last_store > std::chrono::seconds(1)) {
                last_store = now;
                store.update_job(record, job["state"], done_before + page_done - page.first);
              }
            },
            &cancel);
        so.on_move = nullptr;  // it refers to this page's plan and journal writer
        if (writer) writer->flush();
        done_before += page_done - page.first;
        if (r.outcome != link::StreamResult::Outcome::kDone) {
          state = journal_state(r.outcome);
          if (state == journal::kStopped && r.outcome != link::StreamResult::Outcome::kCancelled) {
            state = "failed";  // refused by the machine: the store's word
          }
          message = r.message + (r.pen_lifted ? " (pen lifted)" : "");
          break;
        }
      }
    } catch (const std::exception& e) {
      state = "failed";
      message = e.what();
    }
    std::lock_guard<std::mutex> lock(mu);
    streamer->set_paused(false);
    job["state"] = state;
    job["message"] = message;
    job["moves_done"] = state == "done" ? total : done_before;
    job.erase("eta_s");
    if (record) store.update_job(record, state, job["moves_done"], message);
    if (journaled) {
      try {
        journal.set_state(journaled, state, message);
        refresh_interrupted();
      } catch (const std::exception& e) {
        add_error(std::string("the job journal: ") + e.what());
      }
    }
    if (state == "failed" || state == "interrupted") add_error(message);
    try {
      poll_status();
    } catch (const std::exception& e) {
      add_error(std::string("STATUS after the job: ") + e.what());
    }
    busy = false;
    publish_job();
    hub.publish("status", status_json().dump());
  }

  // Idle: ask STATUS now and then so the UI sees the pen move and the machine's state.
  void poll_loop() {
    std::unique_lock<std::mutex> lock(mu);
    std::string last;
    while (running) {
      wake.wait_for(lock, std::chrono::milliseconds(700));
      if (!running || busy || !streamer) continue;
      try {
        poll_status();
      } catch (const std::exception& e) {
        add_error(std::string("the machine stopped answering: ") + e.what());
        disconnect();
      }
      std::string now = status_json().dump();
      if (now != last) hub.publish("status", now);
      last = now;
    }
  }
};

Session::Session(const ServerOptions& options, Store& store, EventHub& hub)
    : impl_(std::make_unique<Impl>(options, store, hub)) {
  impl_->load_profile();
  // No job runs yet: any left running ended with the server (a crash, a kill, a power cut).
  impl_->journal.settle_orphans(true);
  impl_->store.interrupt_unfinished();
  impl_->refresh_interrupted();
}

Session::~Session() {
  shutdown();
}

void Session::start() {
  Impl& d = *impl_;
  {
    std::lock_guard<std::mutex> lock(d.mu);
    try {
      d.connect_to(d.options.serial_port);
    } catch (const ApiError&) {
      // Recorded in the errors; the UI can connect again from the Machine page.
    }
  }
  d.running = true;
  d.poller = std::thread([&d] { d.poll_loop(); });
}

void Session::shutdown() {
  Impl& d = *impl_;
  d.cancel = true;
  if (d.worker.joinable()) d.worker.join();
  d.running = false;
  d.wake.notify_all();
  if (d.poller.joinable()) d.poller.join();
  std::lock_guard<std::mutex> lock(d.mu);
  d.disconnect();
}

json Session::status() {
  std::lock_guard<std::mutex> lock(impl_->mu);
  return impl_->status_json();
}

json Session::engines() {
  return {{"engines", synth::engine_names()},
          {"default", synth::default_engine_name()},
          {"styles", impl_->store.styles()}};
}

std::vector<std::string> Session::ports() {
  std::vector<std::string> out;
  for (const char* pattern : {"/dev/ttyACM*", "/dev/ttyUSB*", "/dev/serial/by-id/*"}) {
    glob_t g{};
    if (glob(pattern, 0, nullptr, &g) == 0) {
      for (size_t i = 0; i < g.gl_pathc; ++i) out.emplace_back(g.gl_pathv[i]);
    }
    globfree(&g);
  }
  return out;
}

json Session::preview(const json& request) {
  Plan plan = impl_->plan(request);
  json pages = json::array();
  size_t moves = 0;
  double pen_down = 0, estimate = 0;
  for (size_t i = 0; i < plan.pages.size(); ++i) {
    const PageJob& pj = plan.pages[i];
    machine::PreviewOptions po;
    po.page_width_mm = plan.width_mm;
    po.page_height_mm = plan.height_mm;
    po.show_travel = request.value("show_travel", false);
    const machine::JobSummary s = pj.job.summary();
    moves += s.moves;
    pen_down += s.pen_down_mm;
    estimate += pj.estimate_s;
    // Where the handwriting ends, so the UI can put a signature under it.
    json text_box = nullptr;
    if (i < plan.text_boxes.size() && !plan.text_boxes[i].empty) {
      const ink::Box& b = plan.text_boxes[i];
      text_box = {b.min_x, b.min_y, b.max_x, b.max_y};
    }
    pages.push_back({{"svg", machine::preview_svg(machine::job_to_ink(pj.job), &pj.job, po)},
                     {"moves", s.moves},
                     {"strokes", s.strokes},
                     {"text_box", text_box}});
  }
  return {{"pages", pages},
          {"lines", plan.lines},
          {"drawings", plan.drawings.drawings},
          {"drawings_pen_up_mm",
           {{"before", plan.drawings.pen_up_before_mm}, {"after", plan.drawings.pen_up_after_mm}}},
          {"moves", moves},
          {"pen_down_mm", pen_down},
          {"estimate_s", estimate},
          {"warnings", plan.warnings},
          {"width_mm", plan.width_mm},
          {"height_mm", plan.height_mm}};
}

json Session::write(const json& request) {
  Impl& d = *impl_;
  Plan plan = d.plan(request);
  // The preview may show a drawing off the paper, to be dragged back; the machine may not draw it.
  if (!plan.drawings.off_page.empty()) {
    throw ApiError(400, plan.drawings.off_page.front() + "; nothing was sent (move or shrink it)");
  }
  std::lock_guard<std::mutex> lock(d.mu);
  d.require_idle_connection();
  size_t total = 0;
  for (const PageJob& pj : plan.pages) total += pj.job.moves.size();
  json source = request_record(request);
  const int64_t id = d.store.add_job(source.dump(), static_cast<int64_t>(total));
  d.store.update_job(id, "running", 0);
  // Journaled first, so that wherever it stops it can be resumed.
  source["store_job"] = id;
  std::vector<machine::Job> jobs;
  for (size_t i = 0; i < plan.pages.size(); ++i) {
    jobs.push_back(plan.pages[i].job);
    plan.pages[i].journal_page = i;
  }
  const int64_t journaled =
      d.journal.begin(source.dump(), machine::profile_to_json(d.profile), jobs);
  // Home first unless the machine already knows where it is.
  d.launch(std::move(plan.pages), !d.homed, id, "write", journaled);
  return {{"job_id", id}, {"journal_id", journaled}, {"moves_total", total}};
}

json Session::resume_interrupted(const json& request) {
  Impl& d = *impl_;
  const auto id = static_cast<int64_t>(number(request, "id", 0, 1, 9e15));
  std::lock_guard<std::mutex> lock(d.mu);
  d.require_idle_connection();
  const std::optional<journal::JobEntry> e = d.journal.job(id);
  if (!e) throw ApiError(404, "no job " + std::to_string(id) + " in the journal");
  const std::string refusal = journal::resume_refusal(*e, machine::profile_to_json(d.profile));
  if (!refusal.empty()) throw ApiError(409, refusal);
  std::vector<PageJob> pages;
  size_t done_already = 0;
  for (size_t p = 0; p < e->pages.size(); ++p) {
    if (p < e->current_page()) {
      done_already += e->pages[p].total;
      continue;
    }
    PageJob pj;
    pj.job = d.journal.page_job(id, p);
    pj.first = e->pages[p].done;
    pj.journal_page = p;
    done_already += pj.first;
    pages.push_back(std::move(pj));
  }
  const json source = json::parse(e->source_json, nullptr, false);
  const int64_t record = source.is_object() ? source.value("store_job", int64_t{0}) : 0;
  if (record) d.store.update_job(record, "running", static_cast<int64_t>(e->moves_done()));
  d.journal.set_state(id, journal::kRunning);
  d.refresh_interrupted();
  // The position was lost with the job: always home first (the UI asked the user's consent).
  d.launch(std::move(pages), true, record, "resume", id, done_already);
  return {{"journal_id", id},
          {"job_id", record},
          {"moves_done", e->moves_done()},
          {"moves_total", e->moves_total()}};
}

json Session::discard_interrupted(const json& request) {
  Impl& d = *impl_;
  const auto id = static_cast<int64_t>(number(request, "id", 0, 1, 9e15));
  std::lock_guard<std::mutex> lock(d.mu);
  const std::optional<journal::JobEntry> e = d.journal.job(id);
  if (!e) throw ApiError(404, "no job " + std::to_string(id) + " in the journal");
  if (e->state == journal::kRunning) throw ApiError(409, "the job is running; stop it first");
  d.journal.set_state(id, journal::kDiscarded, "discarded by the user");
  const json source = json::parse(e->source_json, nullptr, false);
  const int64_t record = source.is_object() ? source.value("store_job", int64_t{0}) : 0;
  if (record) {
    d.store.update_job(record, "discarded", static_cast<int64_t>(e->moves_done()),
                       "discarded by the user");
  }
  d.refresh_interrupted();
  d.hub.publish("status", d.status_json().dump());
  return {{"discarded", id}};
}

DrawingLibrary& Session::drawings() {
  return impl_->drawings;
}

json Session::pause() {
  std::lock_guard<std::mutex> lock(impl_->mu);
  if (!impl_->busy) throw ApiError(409, "nothing is running");
  impl_->streamer->set_paused(true);
  impl_->job["state"] = "paused";
  impl_->publish_job();
  return {{"state", "paused"}};
}

json Session::resume() {
  std::lock_guard<std::mutex> lock(impl_->mu);
  if (!impl_->busy) throw ApiError(409, "nothing is running");
  impl_->streamer->set_paused(false);
  impl_->job["state"] = "running";
  impl_->publish_job();
  return {{"state", "running"}};
}

json Session::stop() {
  Impl& d = *impl_;
  if (!d.busy) throw ApiError(409, "nothing is running");
  d.cancel = true;
  return {{"state", "stopping"}};
}

json Session::home() {
  std::lock_guard<std::mutex> lock(impl_->mu);
  impl_->require_idle_connection();
  impl_->launch({}, true, 0, "home");
  return {{"state", "homing"}};
}

json Session::jog(const json& request) {
  Impl& d = *impl_;
  std::lock_guard<std::mutex> lock(d.mu);
  d.require_idle_connection();
  if (!d.homed) throw ApiError(409, "home the machine first: its position is not known");
  machine::Move m;
  m.kind = machine::MoveKind::kTravel;
  int32_t* out[3] = {&m.x, &m.y, &m.z};
  const char* keys[3] = {"x", "y", "z"};
  for (int a = 0; a < 3; ++a) {
    const double delta = number(request, keys[a], 0, -500, 500);
    const double spm = d.profile.axes[a].steps_per_mm();
    const long want = d.pos[a] + std::lround(delta * spm);
    const long max = d.profile.axes[a].max_steps();
    *out[a] = static_cast<int32_t>(std::max(0L, std::min(max, want)));
  }
  PageJob pj;
  pj.job.moves.push_back(m);
  for (int a = 0; a < 3; ++a) pj.job.steps_per_mm[a] = d.profile.axes[a].steps_per_mm();
  std::vector<PageJob> pages;
  pages.push_back(std::move(pj));
  d.launch(std::move(pages), false, 0, "jog");
  return {{"target",
           {{"x", m.x / d.profile.axes[0].steps_per_mm()},
            {"y", m.y / d.profile.axes[1].steps_per_mm()},
            {"z", m.z / d.profile.axes[2].steps_per_mm()}}}};
}

json Session::set_origin(const json& request) {
  Impl& d = *impl_;
  std::lock_guard<std::mutex> lock(d.mu);
  if (d.busy) throw ApiError(409, "the machine is busy with a job; the origin moves its page");
  const double x = number(request, "x", d.pos[0] / d.profile.axes[0].steps_per_mm(), 0,
                          d.profile.axes[0].travel_mm);
  const double y = number(request, "y", d.pos[1] / d.profile.axes[1].steps_per_mm(), 0,
                          d.profile.axes[1].travel_mm);
  d.profile.page_offset_x_mm = x;
  d.profile.page_offset_y_mm = y;
  d.store.set_setting("page_origin", json{x, y}.dump());
  return {{"page_origin", {x, y}}};
}

json Session::motors_off() {
  Impl& d = *impl_;
  std::lock_guard<std::mutex> lock(d.mu);
  d.require_idle_connection();
  d.streamer->command("MOTORS OFF\n");
  d.homed = false;
  return {{"motors", "off"}};
}

json Session::connect(const json& request) {
  Impl& d = *impl_;
  std::lock_guard<std::mutex> lock(d.mu);
  if (d.busy) throw ApiError(409, "the machine is busy with a job; stop it first");
  const std::string port = text_field(request, "port", "");
  if (!port.empty()) {
    const std::vector<std::string> present = ports();
    if (std::find(present.begin(), present.end(), port) == present.end()) {
      throw ApiError(400, "no serial port " + port +
                              " (ports present: " + std::to_string(present.size()) + ")");
    }
  }
  d.connect_to(port);
  return d.status_json();
}

json Session::fit_z(const json& request) {
  if (!request.contains("points") || !request["points"].is_array()) {
    throw ApiError(400, "send {\"points\": [{\"x\":..,\"y\":..,\"z\":..}, ...]}");
  }
  if (request["points"].size() > 1000) throw ApiError(413, "at most 1000 touch points");
  std::vector<TouchPoint> points;
  for (const json& p : request["points"]) {
    if (!p.is_object()) throw ApiError(400, "each point is {\"x\":..,\"y\":..,\"z\":..}");
    points.push_back({number(p, "x", NAN, -1e4, 1e4), number(p, "y", NAN, -1e4, 1e4),
                      number(p, "z", NAN, -1e4, 1e4)});
    if (std::isnan(points.back().x_mm) || std::isnan(points.back().y_mm) ||
        std::isnan(points.back().z_mm))
      throw ApiError(400, "each point needs x, y and z");
  }
  const machine::Profile p = impl_->profile_copy();
  ZFit fit;
  try {
    fit = fit_z_compensation(points, p.z_compensation, p.axes[0].travel_mm, p.axes[1].travel_mm);
  } catch (const std::invalid_argument& e) {
    throw ApiError(400, e.what());
  }
  const machine::ZCompensation& c = fit.compensation;
  return {{"contact_z_mm", fit.contact_z_mm},
          {"compensation",
           {{"screw_x_mm", c.screw_x_mm},
            {"screw_y_mm", c.screw_y_mm},
            {"kx", c.kx},
            {"dx0_mm", c.dx0_mm},
            {"ky", c.ky},
            {"dy0_mm", c.dy0_mm}}},
          {"rms_residual_mm", fit.rms_residual_mm},
          {"max_residual_mm", fit.max_residual_mm}};
}

json Session::save_z(const json& request) {
  Impl& d = *impl_;
  if (!request.contains("compensation") || !request["compensation"].is_object()) {
    throw ApiError(400, "send the fit: {\"contact_z_mm\":.., \"compensation\": {...}}");
  }
  const json& c = request["compensation"];
  std::lock_guard<std::mutex> lock(d.mu);
  if (d.busy) throw ApiError(409, "the machine is busy with a job");
  machine::Profile p = d.profile;
  const double z_max = p.axes[2].travel_mm;
  const double contact = number(request, "contact_z_mm", p.pen.contact_z_mm, 0, z_max);
  // Keep how far below the contact the pen presses and how far above it travels.
  const double shift = contact - p.pen.contact_z_mm;
  p.pen.contact_z_mm = contact;
  p.pen.down_z_mm = std::min(z_max, p.pen.down_z_mm + shift);
  p.pen.up_z_mm = std::max(0.0, p.pen.up_z_mm + shift);
  machine::ZCompensation& z = p.z_compensation;
  z.kx = number(c, "kx", z.kx, -1, 1);
  z.dx0_mm = number(c, "dx0_mm", z.dx0_mm, 0, 1e4);
  z.ky = number(c, "ky", z.ky, -1, 1);
  z.dy0_mm = number(c, "dy0_mm", z.dy0_mm, 0, 1e4);
  const std::string text = machine::profile_to_json(p);
  machine::parse_profile(text);  // what is saved must load again
  d.profile = p;
  d.store.set_setting("profile", text);
  return {{"saved", true}, {"profile", json::parse(text)}};
}

}  // namespace server
