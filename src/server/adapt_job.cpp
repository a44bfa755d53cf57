#include "adapt_job.h"

#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <mutex>
#include <thread>
#include <vector>

#include "api_error.h"
#include "event_hub.h"
#include "http_json.h"
#include "ink/ink_json.h"
#include "store.h"
// The network, and with it post-training, is in the build only with libtorch (PENSCRIPT_TORCH);
// without it the routes answer that this server cannot post-train. The training itself runs in the
// penscript-torch helper (adapt_process.h): the server never loads libtorch.
#ifdef PENSCRIPT_RNN_HAVE_CORPUS
#include "synth/rnn/adapt.h"
#include "synth/rnn/adapt_process.h"
#include "synth/rnn/rnn_engine.h"
#include "synth/rnn/torch_helper.h"
#endif

namespace server {

using nlohmann::json;
namespace fs = std::filesystem;

namespace {

#ifdef PENSCRIPT_RNN_HAVE_CORPUS
// A whole-number option of the request in [lo, hi], else `fallback`.
int int_option(const json& body, const char* key, int fallback, int lo, int hi) {
  if (!body.contains(key)) return fallback;
  const json& v = body[key];
  if (!v.is_number_integer() || v.get<int64_t>() < lo || v.get<int64_t>() > hi)
    throw ApiError(400, std::string("'") + key + "' must be a whole number from " +
                            std::to_string(lo) + " to " + std::to_string(hi));
  return v.get<int>();
}

synth::rnn::AdaptOptions options_from(const std::string& style, const json& body) {
  synth::rnn::AdaptOptions o;
  o.style = style;
  o.steps = int_option(body, "steps", o.steps, 1, 5000);
  o.validate_every = int_option(body, "validate_every", o.validate_every, 1, 1000000);
  o.patience = int_option(body, "patience", o.patience, 1, 1000000);
  o.seed = static_cast<uint64_t>(int_option(body, "seed", static_cast<int>(o.seed), 0, 1 << 30));
  if (body.contains("learning_rate")) {
    const json& lr = body["learning_rate"];
    if (!lr.is_number() || !(lr.get<double>() > 0) || lr.get<double>() > 1)
      throw ApiError(400, "'learning_rate' must be a number in (0, 1]");
    o.learning_rate = lr.get<double>();
  }
  o.rehearsal =
      static_cast<size_t>(int_option(body, "rehearsal", static_cast<int>(o.rehearsal), 0, 256));
  if (body.contains("l2_sp")) {
    const json& l2 = body["l2_sp"];
    if (!l2.is_number() || !(l2.get<double>() >= 0) || l2.get<double>() > 1e6)
      throw ApiError(400, "'l2_sp' must be a number from 0 to 1e6");
    o.l2_sp = l2.get<double>();
  }
  if (body.contains("trainable")) {
    if (!body["trainable"].is_string()) throw ApiError(400, "'trainable' must be a string");
    o.trainable = synth::rnn::parse_trainable(body["trainable"]);  // invalid_argument: 400
  }
  return o;
}

std::string busy_message(const std::string& running) {
  return "the style '" + running + "' is being post-trained; wait for it or cancel it first";
}

// What a writer's lines are checked against: the base network's alphabet, and the point density
// of its training lines (a network trained in time reads a line resampled in time, and the limits
// on points per character apply to that).
struct BaseNetwork {
  synth::rnn::ModelInfo info;
  synth::rnn::Resampling resampling;
};

// The base network, or why there is none to post-train.
BaseNetwork base_network(const std::string& path) {
  if (!fs::exists(path))
    throw ApiError(400, "the handwriting network " + path +
                            " is missing, so there is nothing to post-train; train one with "
                            "`penscript train` (docs/training.md)");
  try {
    const synth::rnn::ModelFile base = synth::rnn::load_model_file(path);
    return {synth::rnn::info_from_json(base.header, path), synth::rnn::model_resampling(base)};
  } catch (const synth::rnn::ModelError& e) {
    throw ApiError(400, e.what());
  }
}
#endif

}  // namespace

struct AdaptJob::Impl {
  Store& store;
  EventHub& hub;
  std::mutex mu;
  std::map<std::string, json> runs;  // each style's current or last run, as status() answers
  std::string running;               // the style being post-trained, "" when none
  std::atomic<bool> cancel{false};
  std::thread worker;

  Impl(Store& s, EventHub& h) : store(s), hub(h) {}

  // Merges `update` into the style's state and publishes the whole state as an "adapt" event;
  // `finished`: the run is over, and another may start.
  void publish(const std::string& style, const json& update, bool finished = false) {
    json copy;
    {
      std::lock_guard<std::mutex> lock(mu);
      json& state = runs[style];
      state.update(update);
      copy = state;
      if (finished) running.clear();
    }
    hub.publish("adapt", copy.dump());
  }

#ifdef PENSCRIPT_RNN_HAVE_CORPUS
  void run(const synth::rnn::AdaptOptions& options,
           const std::vector<synth::rnn::StyleSample>& samples) {
    const std::string& style = options.style;
    // Writing on the machine must not wait for the training: this thread runs below the server's
    // others, and so does the penscript-torch process it starts, with all its threads (a new
    // process or thread inherits the nice value of the thread that starts it).
    setpriority(PRIO_PROCESS, static_cast<id_t>(syscall(SYS_gettid)), 10);
    json done;
    try {
      const synth::rnn::AdaptResult r = synth::rnn::adapt_in_helper(
          options, samples,
          [&](const synth::rnn::AdaptProgress& p) {
            json update = {{"step", p.step},
                           {"total", p.total},
                           {"train_loss", p.train_loss},
                           {"best_heldout", p.best_heldout},
                           {"best_step", p.best_step},
                           {"seconds", p.seconds}};
            if (p.evaluated) update["heldout_loss"] = p.heldout_loss;
            publish(style, update);
          },
          &cancel);
      done = {{"state", r.cancelled ? "cancelled" : "done"},
              {"saved", r.saved},
              {"file", r.path},
              {"steps", r.steps},
              {"best_step", r.best_step},
              {"heldout_before", r.heldout_before},
              {"heldout_after", r.heldout_after},
              {"train_before", r.train_before},
              {"train_after", r.train_after},
              {"train_lines", r.train_lines},
              {"heldout_lines", r.heldout_lines},
              {"stopped_early", r.stopped_early},
              {"priming_text", r.priming_text},
              {"seconds", r.seconds}};
      if (!r.saved)
        done["message"] =
            "cancelled before anything beat the pretrained network on the held-out line: "
            "nothing was written";
      else if (r.best_step == 0)
        done["message"] =
            "the pretrained network stayed the best on the held-out line: the style keeps its "
            "parameters and primes with one of your lines";
    } catch (const std::exception& e) {
      done = {{"state", "failed"}, {"message", e.what()}};
    }
    publish(style, done, true);
  }
#endif
};

AdaptJob::AdaptJob(Store& store, EventHub& hub) : impl_(std::make_unique<Impl>(store, hub)) {
  // Spinning OpenMP workers slow everything else on a small machine (as `penscript adapt` does);
  // the penscript-torch process inherits it.
  setenv("OMP_WAIT_POLICY", "PASSIVE", 0);
}

AdaptJob::~AdaptJob() {
  impl_->cancel = true;
  if (impl_->worker.joinable()) impl_->worker.join();
}

json AdaptJob::start(const std::string& style, const json& request) {
#ifdef PENSCRIPT_RNN_HAVE_CORPUS
  Impl& d = *impl_;
  synth::rnn::check_style_name(style);  // invalid_argument: 400 ("default", "none")
  synth::rnn::AdaptOptions options = options_from(style, request);
  {
    // Answered at once, before the base network is read; checked again below, when it counts.
    std::lock_guard<std::mutex> lock(d.mu);
    if (!d.running.empty()) throw ApiError(409, busy_message(d.running));
  }
  const std::vector<SampleRecord> records = d.store.samples(style);
  if (records.empty()) throw ApiError(404, "the style '" + style + "' has no lines");
  const size_t need = options.heldout + 1;
  if (records.size() < need)
    throw ApiError(422, "post-training '" + style + "' needs at least " + std::to_string(need) +
                            " lines (one is held out to check that the training helps); it has " +
                            std::to_string(records.size()) +
                            ". Write a few more: 10 to 20 lines adapt best.");
  const BaseNetwork base = base_network(synth::rnn::default_model_path());
  try {
    synth::rnn::torch_helper_path();
  } catch (const std::runtime_error& e) {
    throw ApiError(400, e.what());
  }
  std::vector<synth::rnn::StyleSample> samples;
  for (const SampleRecord& r : records) {
    synth::rnn::StyleSample s;
    s.label = "the line \"" + r.text + "\" (sample " + std::to_string(r.id) + ")";
    try {
      s.ink = ink::from_json(r.ink_json);
      s.text = r.text.empty() ? s.ink.text : r.text;
      synth::rnn::check_sample(s, base.info, base.resampling, s.label);
    } catch (const std::exception& e) {  // SampleError names the line; FormatError does not
      const std::string what = e.what();
      throw ApiError(422, what.find(s.label) == std::string::npos ? s.label + ": " + what : what);
    }
    samples.push_back(std::move(s));
  }
  {
    std::lock_guard<std::mutex> lock(d.mu);
    if (!d.running.empty()) throw ApiError(409, busy_message(d.running));
    d.running = style;
    d.runs[style] = {{"style", style}, {"state", "running"},     {"lines", samples.size()},
                     {"step", 0},      {"total", options.steps}, {"seconds", 0}};
    d.cancel = false;  // the last run has returned from adapt_style(): it no longer reads it
  }
  if (d.worker.joinable()) d.worker.join();  // the last run's thread, past its final event
  d.publish(style, json::object());
  d.worker = std::thread([&d, options, samples = std::move(samples)] { d.run(options, samples); });
  return status(style);
#else
  (void)request;
  (void)impl_->store;
  throw ApiError(400,
                 "this penscript was built without the handwriting network (libtorch), so "
                 "it cannot post-train '" +
                     style + "'; build it with -DPENSCRIPT_TORCH=ON");
#endif
}

json AdaptJob::cancel(const std::string& style) {
  std::lock_guard<std::mutex> lock(impl_->mu);
  if (impl_->running != style)
    throw ApiError(409, "the style '" + style + "' is not being post-trained");
  impl_->cancel = true;
  json state = impl_->runs[style];
  state["cancelling"] = true;
  return state;
}

json AdaptJob::status(const std::string& style) {
  json s;
  {
    std::lock_guard<std::mutex> lock(impl_->mu);
    auto it = impl_->runs.find(style);
    s = it != impl_->runs.end() ? it->second : json{{"style", style}, {"state", "idle"}};
    s["running"] = impl_->running.empty() ? json() : json(impl_->running);
  }
  s["adapted"] = adapted(style);
#ifdef PENSCRIPT_RNN_HAVE_CORPUS
  const std::string model = synth::rnn::default_model_path();
  s["available"] = fs::exists(model);
  if (!s["available"]) s["reason"] = "the handwriting network " + model + " is missing";
  try {
    synth::rnn::torch_helper_path();
  } catch (const std::runtime_error& e) {
    s["available"] = false;
    s["reason"] = e.what();
  }
#else
  s["available"] = false;
  s["reason"] = "this penscript was built without the handwriting network (libtorch)";
#endif
  return s;
}

bool AdaptJob::adapted(const std::string& style) const {
#ifdef PENSCRIPT_RNN_HAVE_CORPUS
  try {
    std::error_code ec;
    return fs::exists(synth::rnn::style_file_path(style), ec);
  } catch (const std::invalid_argument&) {  // a name no style file can have ("default")
    return false;
  }
#else
  (void)style;
  return false;
#endif
}

void add_adapt_routes(httplib::Server& http, AdaptJob& job) {
  static const char* kStyle = R"(/api/styles/([A-Za-z0-9_-]{1,64})/adapt)";
  http.Get(kStyle, [&job](const httplib::Request& req, httplib::Response& res) {
    send_json(res, job.status(req.matches[1].str()));
  });
  http.Post(kStyle, [&job](const httplib::Request& req, httplib::Response& res) {
    send_json(res, job.start(req.matches[1].str(), parse_body(req)));
  });
  http.Post(std::string(kStyle) + "/cancel",
            [&job](const httplib::Request& req, httplib::Response& res) {
              send_json(res, job.cancel(req.matches[1].str()));
            });
}

}  // namespace server
