#include "synth/rnn/adapt_wire.h"

#include <limits>

#include "synth/rnn/model_file.h"

namespace synth::rnn {

using nlohmann::json;

namespace {

// Ink at full precision (ink_json.h rounds to thousandths): the helper trains on what the caller
// has, to the last bit.
json ink_to_json(const ink::Ink& ink) {
  json strokes = json::array();
  for (const ink::Stroke& s : ink.strokes) {
    json points = json::array();
    for (const ink::Point& p : s) points.push_back({p.x, p.y, p.t});
    strokes.push_back(points);
  }
  return {{"text", ink.text}, {"strokes", strokes}};
}

ink::Ink ink_from_json(const json& j) {
  ink::Ink ink;
  ink.text = j.at("text").get<std::string>();
  for (const json& s : j.at("strokes")) {
    ink::Stroke stroke;
    for (const json& p : s)
      stroke.push_back({p.at(0).get<double>(), p.at(1).get<double>(), p.at(2).get<double>()});
    ink.strokes.push_back(std::move(stroke));
  }
  return ink;
}

// Each struct's fields are listed once, as (key, member) pairs given to a visitor: Put writes
// them into a JSON object and Get reads them back, so the two directions cannot drift apart.
struct Put {
  json& j;
  template <class T>
  void operator()(const char* key, const T& v) const {
    j[key] = v;
  }
  void operator()(const char* key, const Trainable& t) const { j[key] = trainable_name(t); }
  void operator()(const char* key, const ink::Ink& ink) const { j[key] = ink_to_json(ink); }
};

struct Get {
  const json& j;
  template <class T>
  void operator()(const char* key, T& v) const {
    v = j.at(key).get<T>();
  }
  // JSON has no NaN or infinity (nlohmann writes null): a loss that diverged comes back as NaN.
  void operator()(const char* key, double& v) const {
    const json& x = j.at(key);
    v = x.is_null() ? std::numeric_limits<double>::quiet_NaN() : x.get<double>();
  }
  void operator()(const char* key, Trainable& t) const {
    t = parse_trainable(j.at(key).get<std::string>());
  }
  void operator()(const char* key, ink::Ink& ink) const { ink = ink_from_json(j.at(key)); }
};

// `O` is the struct or the struct const, `V` a Put or a Get.
template <class O, class V>
void options_fields(O& o, const V& v) {
  v("model_path", o.model_path);
  v("style", o.style);
  v("output", o.output);
  v("steps", o.steps);
  v("learning_rate", o.learning_rate);
  v("clip_norm", o.clip_norm);
  v("trainable", o.trainable);
  v("heldout", o.heldout);
  v("validate_every", o.validate_every);
  v("patience", o.patience);
  v("augment", o.augment);
  v("max_seconds", o.max_seconds);
  v("seed", o.seed);
  v("threads", o.threads);
  v("l2_sp", o.l2_sp);
  v("rehearsal", o.rehearsal);
}

template <class S, class V>
void sample_fields(S& s, const V& v) {
  v("text", s.text);
  v("label", s.label);
  v("x_height", s.x_height);
  v("ink", s.ink);
}

template <class P, class V>
void progress_fields(P& p, const V& v) {
  v("step", p.step);
  v("total", p.total);
  v("train_loss", p.train_loss);
  v("batch_lines", p.batch_lines);
  v("heldout_loss", p.heldout_loss);
  v("evaluated", p.evaluated);
  v("best_heldout", p.best_heldout);
  v("rehearsal_loss", p.rehearsal_loss);
  v("best_step", p.best_step);
  v("seconds", p.seconds);
}

template <class R, class V>
void result_fields(R& r, const V& v) {
  v("path", r.path);
  v("saved", r.saved);
  v("cancelled", r.cancelled);
  v("stopped_early", r.stopped_early);
  v("steps", r.steps);
  v("best_step", r.best_step);
  v("train_before", r.train_before);
  v("train_after", r.train_after);
  v("heldout_before", r.heldout_before);
  v("heldout_after", r.heldout_after);
  v("rehearsal_before", r.rehearsal_before);
  v("rehearsal_after", r.rehearsal_after);
  v("train_lines", r.train_lines);
  v("heldout_lines", r.heldout_lines);
  v("heldout_samples", r.heldout_samples);
  v("priming_text", r.priming_text);
  v("seconds", r.seconds);
}

}  // namespace

json request_to_json(const AdaptRequest& request) {
  json options = json::object();
  options_fields(request.options, Put{options});
  json samples = json::array();
  for (const StyleSample& s : request.samples) {
    json sample = json::object();
    sample_fields(s, Put{sample});
    samples.push_back(std::move(sample));
  }
  return {{"options", std::move(options)}, {"samples", std::move(samples)}};
}

AdaptRequest request_from_json(const json& j) {
  AdaptRequest r;
  options_fields(r.options, Get{j.at("options")});
  for (const json& s : j.at("samples")) {
    StyleSample sample;
    sample_fields(sample, Get{s});
    r.samples.push_back(std::move(sample));
  }
  return r;
}

json progress_to_json(const AdaptProgress& p) {
  json j = json::object();
  progress_fields(p, Put{j});
  return j;
}

AdaptProgress progress_from_json(const json& j) {
  AdaptProgress p;
  progress_fields(p, Get{j});
  return p;
}

json result_to_json(const AdaptResult& r) {
  json j = json::object();
  result_fields(r, Put{j});
  return j;
}

AdaptResult result_from_json(const json& j) {
  AdaptResult r;
  result_fields(r, Get{j});
  return r;
}

json error_to_json(const std::exception& e) {
  const char* kind = "other";
  if (dynamic_cast<const SampleError*>(&e))
    kind = "sample";
  else if (dynamic_cast<const ModelError*>(&e))
    kind = "model";
  else if (dynamic_cast<const std::invalid_argument*>(&e))
    kind = "invalid";
  return {{"kind", kind}, {"message", e.what()}};
}

void throw_error_from_json(const json& j) {
  const std::string kind = j.value("kind", "other"), message = j.value("message", "");
  if (kind == "sample") throw SampleError(message);
  if (kind == "model") throw ModelError(message);
  if (kind == "invalid") throw std::invalid_argument(message);
  throw std::runtime_error(message);
}

}  // namespace synth::rnn
