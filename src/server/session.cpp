// The Session: the machine as the web UI sees it. Here what it holds and reports (the status, the
// engines, the job that can be resumed) and the jobs the Write page asks for (preview, write,
// resume, discard); the worker that runs them is job_worker.cpp, the connection and the Machine
// page's commands machine_control.cpp, the Z fit z_fit_api.cpp.
#include <chrono>
#include <optional>

#include "api_error.h"
#include "drawing_pages.h"
#include "http_json.h"
#include "job_plan.h"
#include "journal/resume_check.h"
#include "machine/preview.h"
#include "pipeline/resume_jobs.h"
#include "pipeline/run.h"
#include "session_impl.h"

namespace server {

using nlohmann::json;
namespace link = penscript::link;

namespace {

DrawingLimits drawing_limits(const ServerOptions& o) {
  DrawingLimits l;
  l.max_bytes = o.max_drawing_bytes;
  return l;
}

}  // namespace

Session::Impl::Impl(const ServerOptions& o, Store& s, EventHub& h)
    : options(o), store(s), hub(h), drawings(s, drawing_limits(o)), journal(o.database) {}

void Session::Impl::refresh_interrupted() {  // mu held (or not yet shared)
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

void Session::Impl::load_profile() {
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

void Session::Impl::add_error(const std::string& message) {  // mu held
  errors.push_back(message);
  while (errors.size() > 20) errors.pop_front();
  hub.publish("error-message", json{{"message", message}}.dump());
}

nlohmann::json Session::Impl::status_json() {  // mu held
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

synth::Engine& Session::Impl::engine_named(const std::string& name) {
  std::lock_guard<std::mutex> lock(engines_mu);
  auto it = engines.find(name);
  if (it == engines.end()) {
    it = engines.emplace(name, std::make_unique<synth::CachingEngine>(synth::make_engine(name)))
             .first;
  }
  return *it->second;
}

machine::Profile Session::Impl::profile_copy() {
  std::lock_guard<std::mutex> lock(mu);
  return profile;
}

void Session::Impl::require_idle_connection() {  // mu held
  if (busy) throw ApiError(409, "the machine is busy with a job; stop it first");
  if (!streamer) throw ApiError(409, "no machine connected (Machine page: connect)");
}

void Session::Impl::publish_job() {  // mu held
  hub.publish("job", job.dump());
}

WritePlan Session::Impl::plan(const json& request, const synth::CancelToken* stop) {
  return plan_write(
      request, profile_copy(),
      [this](const std::string& name) -> synth::Engine& { return engine_named(name); }, drawings,
      options.max_text_chars, stop);
}

// Idle: ask STATUS now and then so the UI sees the pen move and the machine's state.
void Session::Impl::poll_loop() {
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
json Session::preview(const json& request) {
  // Numbered by the page (web/app.js); a newer preview of the same page cancels this one.
  const std::string page = text_field(request, "preview_page", "");
  if (page.size() > 64) throw ApiError(400, "preview_page is at most 64 characters");
  const auto seq = static_cast<uint64_t>(number(request, "preview_seq", 0, 0, 9e15));
  const std::shared_ptr<synth::CancelToken> token = impl_->previews.begin(page, seq);
  const ApiError superseded(409, "superseded by a newer preview");
  if (!token) throw superseded;
  WritePlan plan;
  try {
    plan = impl_->plan(request, token.get());
  } catch (const synth::Cancelled&) {
    throw superseded;
  }
  // Finished, but a newer one started meanwhile: its picture is the one to show.
  if (token->cancelled()) throw superseded;
  json pages = json::array();
  size_t moves = 0;
  double pen_down = 0, estimate = 0;
  for (size_t i = 0; i < plan.pages.size(); ++i) {
    const pipeline::PageJob& pj = plan.pages[i];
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
  WritePlan plan = d.plan(request);
  // The preview may show a drawing off the paper, to be dragged back; the machine may not draw it.
  if (!plan.drawings.off_page.empty()) {
    throw ApiError(400, plan.drawings.off_page.front() + "; nothing was sent (move or shrink it)");
  }
  std::lock_guard<std::mutex> lock(d.mu);
  d.require_idle_connection();
  size_t total = 0;
  for (const pipeline::PageJob& pj : plan.pages) total += pj.job.moves.size();
  json source = request_record(request);
  const int64_t id = d.store.add_job(source.dump(), static_cast<int64_t>(total));
  d.store.update_job(id, "running", 0);
  // Journaled first, so that wherever it stops it can be resumed.
  source["store_job"] = id;
  const int64_t journaled =
      pipeline::begin_journal(d.journal, source.dump(), d.profile, plan.pages);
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
  pipeline::ResumedPages resumed = pipeline::resume_pages(d.journal, *e);
  const json source = json::parse(e->source_json, nullptr, false);
  const int64_t record = source.is_object() ? source.value("store_job", int64_t{0}) : 0;
  if (record) d.store.update_job(record, "running", static_cast<int64_t>(e->moves_done()));
  d.journal.set_state(id, journal::kRunning);
  d.refresh_interrupted();
  // The position was lost with the job: always home first (the UI asked the user's consent).
  d.launch(std::move(resumed.pages), true, record, "resume", id, resumed.done_already);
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

}  // namespace server
