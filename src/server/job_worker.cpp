// The Session's worker thread: one job, homing or jog at a time, run by the pipeline
// (pipeline/run.h) with the journal, the Stop flag and the Pause of the streamer, and reported to
// the browser as it goes (the job's state and count, the pen's position).
#include <chrono>

#include "api_error.h"
#include "pipeline/run.h"
#include "session_impl.h"

namespace server {

using nlohmann::json;
namespace link = penscript::link;

namespace {

// The job's progress as the UI sees it: moves over all pages, the ETA, paused or running, the pen.
class JobProgress : public pipeline::RunObserver {
 public:
  JobProgress(Session::Impl& d, int64_t record, size_t done_already)
      : d_(d), record_(record), done_before_(done_already) {}

  void progress(const pipeline::PageProgress& pp) override {
    const link::Progress& pr = pp.link;
    const size_t moves_done = done_before_ + pp.done - pp.page.first;
    std::lock_guard<std::mutex> lock(d_.mu);
    json& job = d_.job;
    job["moves_done"] = moves_done;
    if (pr.remaining_s >= 0) job["eta_s"] = pr.remaining_s;
    const json state_before = job["state"];
    if (!d_.streamer->paused() || job["state"] != "paused") {
      job["state"] = d_.streamer->paused() ? "paused" : "running";
    }
    const machine::Job& j = pp.plan.job;
    const machine::Move* last = pr.done > 0 ? &j.moves[pr.done - 1] : nullptr;
    if (last) {
      d_.pos[0] = last->x;
      d_.pos[1] = last->y;
      d_.pos[2] = last->z;
    }
    // At most 20 updates a second (a change of state at once): the virtual machine at 400x
    // finishes hundreds of moves a second, more than a browser redraws.
    const auto now = std::chrono::steady_clock::now();
    if (job["state"] != state_before || now - last_publish_ >= std::chrono::milliseconds(50)) {
      last_publish_ = now;
      d_.publish_job();
      if (last) {
        d_.hub.publish("position", json{{"page", pp.index},
                                        {"x_mm", j.page_x_mm(*last)},
                                        {"y_mm", j.page_y_mm(*last)},
                                        {"down", last->kind == machine::MoveKind::kDraw}}
                                       .dump());
      }
    }
    if (record_ && now - last_store_ > std::chrono::seconds(1)) {
      last_store_ = now;
      d_.store.update_job(record_, job["state"], moves_done);
    }
  }

  void page_finished(const pipeline::PageEnd& end) override {
    done_before_ += end.done - end.page.first;
  }

  size_t moves_done() const { return done_before_; }  // of the pages finished

 private:
  Session::Impl& d_;
  int64_t record_;
  size_t done_before_;
  std::chrono::steady_clock::time_point last_publish_;  // of the job's progress and the pen
  std::chrono::steady_clock::time_point last_store_ = std::chrono::steady_clock::now();
};

}  // namespace

void Session::Impl::launch(std::vector<pipeline::PageJob> pages, bool home, int64_t record,
                           const std::string& kind, int64_t journaled, size_t done_already) {
  if (worker.joinable()) worker.join();
  busy = true;
  cancel = false;
  streamer->set_paused(false);
  size_t total = done_already;
  for (const pipeline::PageJob& pj : pages) total += pj.job.moves.size() - pj.first;
  job = {{"id", record},         {"kind", kind}, {"state", "running"}, {"moves_done", done_already},
         {"moves_total", total}, {"message", ""}};
  if (journaled) job["journal_id"] = journaled;
  publish_job();
  worker =
      std::thread([this, pages = std::move(pages), home, record, total, journaled, done_already] {
        run_worker(pages, home, record, total, journaled, done_already);
      });
}

void Session::Impl::run_worker(const std::vector<pipeline::PageJob>& pages, bool home,
                               int64_t record, size_t total, int64_t journaled,
                               size_t done_already) {
  const machine::Profile p = profile_copy();
  pipeline::RunOptions ro;
  ro.home_first = home;
  ro.speed = vm_server ? options.vm_speed : 1.0;
  ro.journal = journaled ? &journal : nullptr;
  ro.journal_id = journaled;
  ro.stop = &cancel;
  JobProgress observer(*this, record, done_already);
  std::string state = "done", message;
  try {
    const pipeline::RunResult r = pipeline::run_jobs(*streamer, p, pages, ro, observer);
    state = r.state;
    if (r.outcome != link::StreamResult::Outcome::kDone) {
      if (state == journal::kStopped && r.outcome != link::StreamResult::Outcome::kCancelled) {
        state = "failed";  // refused by the machine: the store's word
      }
      message = r.message + (r.pen_lifted ? " (pen lifted)" : "");
    }
  } catch (const std::exception& e) {
    state = "failed";  // the journal, too, has it failed with the error (pipeline::run_jobs)
    message = e.what();
  }
  std::lock_guard<std::mutex> lock(mu);
  streamer->set_paused(false);
  job["state"] = state;
  job["message"] = message;
  job["moves_done"] = state == "done" ? total : observer.moves_done();
  job.erase("eta_s");
  if (record) store.update_job(record, state, job["moves_done"], message);
  if (journaled) {
    try {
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

}  // namespace server
