// The machine as the web UI sees it: one connection (the virtual machine or a serial port), at most
// one job at a time, and everything the API can ask of it. Every method returns the JSON the API
// sends back, and throws ApiError for a request it refuses.
#pragma once
#include <atomic>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include "server_options.h"

namespace server {

class Store;
class EventHub;
class DrawingLibrary;

class Session {
 public:
  Session(const ServerOptions& options, Store& store, EventHub& hub);
  ~Session();
  void start();     // connects as the options say (the virtual machine by default)
  void shutdown();  // stops a running job with the pen up, closes the connection

  nlohmann::json status();
  nlohmann::json engines();
  std::vector<std::string> ports();
  nlohmann::json preview(const nlohmann::json& request);
  nlohmann::json write(const nlohmann::json& request);
  nlohmann::json pause();
  nlohmann::json resume();
  nlohmann::json stop();
  nlohmann::json home();
  nlohmann::json jog(const nlohmann::json& request);
  nlohmann::json set_origin(const nlohmann::json& request);
  nlohmann::json motors_off();
  nlohmann::json connect(const nlohmann::json& request);
  nlohmann::json fit_z(const nlohmann::json& request);
  nlohmann::json save_z(const nlohmann::json& request);
  DrawingLibrary& drawings();  // the uploaded drawings that previews and writes place
  // An interrupted job from the journal ({"id": N}): continued after a fresh HOME from the first
  // move not completed, or given up on.
  nlohmann::json resume_interrupted(const nlohmann::json& request);
  nlohmann::json discard_interrupted(const nlohmann::json& request);

  // What it holds: session_impl.h, shared by the files of src/server that implement it.
  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace server
