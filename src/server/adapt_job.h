// Post-training a stored style from the Styles page (issue #7): one run at a time, on its own
// thread, of synth::rnn::adapt_style() (src/synth/rnn/adapt.h) in the penscript-torch helper
// process (src/synth/rnn/adapt_process.h) on the style's lines in the database; its progress is
// published as "adapt" events on /api/events, and it can be cancelled (the best parameters so far
// are kept, or nothing when nothing beat the pretrained network). The
// style file it writes, models/styles/NAME.psstyle, is what `--style NAME` loads, from the Write
// page or `penscript write`. The stored lines are only read.
//
// Routes (add_adapt_routes, docs/web.md): POST /api/styles/NAME/adapt starts, POST
// /api/styles/NAME/adapt/cancel cancels, GET /api/styles/NAME/adapt answers the run's state.
#pragma once
#include <httplib.h>

#include <memory>
#include <nlohmann/json.hpp>
#include <string>

namespace server {

class Store;
class EventHub;

class AdaptJob {
 public:
  AdaptJob(Store& store, EventHub& hub);
  ~AdaptJob();  // cancels a run and waits for it (it keeps the best so far, as a cancel does)
  AdaptJob(const AdaptJob&) = delete;
  AdaptJob& operator=(const AdaptJob&) = delete;

  // Starts post-training `style`. `request` may set steps, learning_rate, trainable,
  // validate_every, patience and seed (AdaptOptions). Throws ApiError: 400 for a bad name or
  // option, or when this server cannot post-train (built without the network, the base network
  // missing); 404 for a style with no lines; 422 for too few lines or a line the network cannot
  // read; 409 while a run is going.
  nlohmann::json start(const std::string& style, const nlohmann::json& request);
  nlohmann::json cancel(const std::string& style);  // 409 unless this style's run is going
  // This style's current or last run ({"state": "idle"} if none since the server started), whether
  // it has a style file, and which style is running now, if any.
  nlohmann::json status(const std::string& style);
  // Whether the style has an adapted style file (what the Write page offers).
  bool adapted(const std::string& style) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

void add_adapt_routes(httplib::Server& http, AdaptJob& job);

}  // namespace server
