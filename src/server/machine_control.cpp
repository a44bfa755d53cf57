// The Session's machine control: the connection (the virtual machine or a serial port), the
// machine's status, and the commands of the Machine page: home, jog, the page origin, motors off,
// connect. A homing and a jog run on the job worker (job_worker.cpp), as a job does.
#include <glob.h>

#include <algorithm>
#include <cmath>

#include "api_error.h"
#include "http_json.h"
#include "pipeline/run.h"
#include "session_impl.h"

namespace server {

using nlohmann::json;
namespace link = penscript::link;

void Session::Impl::disconnect() {  // mu held, no worker
  streamer.reset();
  port.reset();
  if (vm_server) vm_server->stop();
  vm_server.reset();
  link_name.clear();
  banner.clear();
  machine_state = "DISCONNECTED";
  homed = false;
}

void Session::Impl::connect_to(const std::string& serial) {  // mu held, no worker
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
    streamer = std::make_unique<link::Streamer>(*port, pipeline::stream_options(profile));
    // The profile's settings, before any job.
    const link::MachineInfo info = pipeline::connect_machine(*streamer, profile);
    banner = info.version.empty() ? "(running, no banner)" : info.version;
    poll_status();
  } catch (const std::exception& e) {
    const std::string where = link_name.empty() ? serial : link_name;
    disconnect();
    add_error("cannot connect to " + where + ": " + e.what());
    throw ApiError(502, "cannot connect to " + where + ": " + e.what());
  }
}

void Session::Impl::poll_status() {  // mu held, no worker
  for (const link::Message& m : streamer->command("STATUS\n")) {
    if (m.kind != link::Message::Kind::kStatus) continue;
    machine_state = m.state;
    homed = m.homed;
    pos[0] = m.x;
    pos[1] = m.y;
    pos[2] = m.z;
  }
}

nlohmann::json Session::Impl::position_json() const {
  return {{"x", pos[0] / profile.axes[0].steps_per_mm()},
          {"y", pos[1] / profile.axes[1].steps_per_mm()},
          {"z", pos[2] / profile.axes[2].steps_per_mm()}};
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
  pipeline::PageJob pj;
  pj.job.moves.push_back(m);
  for (int a = 0; a < 3; ++a) pj.job.steps_per_mm[a] = d.profile.axes[a].steps_per_mm();
  std::vector<pipeline::PageJob> pages;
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

}  // namespace server
