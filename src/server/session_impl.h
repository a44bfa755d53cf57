// What a Session holds, shared by the files that implement it: session.cpp (the jobs the API
// starts, the status), job_worker.cpp (the thread that runs a job), machine_control.cpp (the
// connection, homing, jogging, the origin, the motors) and z_fit_api.cpp (the paper's Z fit).
// Private to src/server.
#pragma once
#include <atomic>
#include <condition_variable>
#include <deque>
#include <map>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include "drawing_library.h"
#include "event_hub.h"
#include "job_plan.h"
#include "journal/journal.h"
#include "link/serial_port.h"
#include "link/streamer.h"
#include "machine/profile.h"
#include "pipeline/page_job.h"
#include "preview_supersession.h"
#include "server_options.h"
#include "session.h"
#include "store.h"
#include "synth/caching_engine.h"
#include "vm/pty_server.h"

namespace server {

struct Session::Impl {
  ServerOptions options;
  Store& store;
  EventHub& hub;
  DrawingLibrary drawings;
  journal::Journal journal;  // the jobs' moves and progress, in the same SQLite file as the store
  nlohmann::json interrupted = nullptr;  // the last job that can be resumed, as the Write page
                                         // offers it

  // The engines, each made once (the network takes a second to load) and remembering the ink it
  // last wrote, so that a preview after a drawing moved, and the Write after the preview, do not
  // sample the network again for the same text (synth/caching_engine.h).
  std::mutex engines_mu;
  std::map<std::string, std::unique_ptr<synth::CachingEngine>> engines;
  // A page's newer preview cancels its older one still sampling (preview_supersession.h).
  PreviewSupersession previews;

  std::mutex mu;  // the profile, the connection and everything about the current job
  machine::Profile profile;
  std::unique_ptr<vm::PtyServer> vm_server;
  std::unique_ptr<penscript::link::SerialPort> port;
  std::unique_ptr<penscript::link::Streamer> streamer;
  std::string link_name, banner, machine_state = "DISCONNECTED";
  bool homed = false;
  long pos[3] = {0, 0, 0};  // steps
  std::deque<std::string> errors;
  nlohmann::json job = nullptr;  // the current or last job, as the UI shows it

  // One worker runs a job, a homing or a jog; the link belongs to it until it finishes.
  std::thread worker;
  std::atomic<bool> busy{false}, cancel{false};
  std::thread poller;
  std::atomic<bool> running{false};
  std::condition_variable wake;

  Impl(const ServerOptions& o, Store& s, EventHub& h);

  // session.cpp
  void refresh_interrupted();  // mu held (or not yet shared)
  void load_profile();
  void add_error(const std::string& message);  // mu held
  nlohmann::json status_json();                // mu held
  synth::Engine& engine_named(const std::string& name);
  machine::Profile profile_copy();
  void require_idle_connection();  // mu held
  void publish_job();              // mu held
  void poll_loop();
  // Throws ApiError, synth::Cancelled (job_plan.h).
  WritePlan plan(const nlohmann::json& request, const synth::CancelToken* stop = nullptr);

  // machine_control.cpp
  void disconnect();                           // mu held, no worker
  void connect_to(const std::string& serial);  // mu held, no worker; throws ApiError 502
  void poll_status();                          // mu held, no worker
  nlohmann::json position_json() const;

  // job_worker.cpp. Runs the jobs on the worker; `home` homes before the first. `record` is the
  // job id in the store (0: a homing or a jog, not recorded), `journaled` its id in the journal
  // (0: none); `done_already` counts the moves a resumed job completed before. mu held.
  void launch(std::vector<pipeline::PageJob> pages, bool home, int64_t record,
              const std::string& kind, int64_t journaled = 0, size_t done_already = 0);
  void run_worker(const std::vector<pipeline::PageJob>& pages, bool home, int64_t record,
                  size_t total, int64_t journaled, size_t done_already);
};

}  // namespace server
