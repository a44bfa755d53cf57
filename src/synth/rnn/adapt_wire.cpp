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

// JSON has no NaN or infinity (nlohmann writes null): a loss that diverged comes back as NaN.
double number(const json& j, const char* key) {
  const json& v = j.at(key);
  return v.is_null() ? std::numeric_limits<double>::quiet_NaN() : v.get<double>();
}

}  // namespace

json request_to_json(const AdaptRequest& request) {
  const AdaptOptions& o = request.options;
  json samples = json::array();
  for (const StyleSample& s : request.samples)
    samples.push_back({{"text", s.text},
                       {"label", s.label},
                       {"x_height", s.x_height},
                       {"ink", ink_to_json(s.ink)}});
  return {{"options",
           {{"model_path", o.model_path},
            {"style", o.style},
            {"output", o.output},
            {"steps", o.steps},
            {"learning_rate", o.learning_rate},
            {"clip_norm", o.clip_norm},
            {"trainable", trainable_name(o.trainable)},
            {"heldout", o.heldout},
            {"validate_every", o.validate_every},
            {"patience", o.patience},
            {"augment", o.augment},
            {"max_seconds", o.max_seconds},
            {"seed", o.seed},
            {"threads", o.threads},
            {"l2_sp", o.l2_sp},
            {"rehearsal", o.rehearsal}}},
          {"samples", samples}};
}

AdaptRequest request_from_json(const json& j) {
  AdaptRequest r;
  const json& o = j.at("options");
  AdaptOptions& a = r.options;
  a.model_path = o.at("model_path").get<std::string>();
  a.style = o.at("style").get<std::string>();
  a.output = o.at("output").get<std::string>();
  a.steps = o.at("steps").get<int>();
  a.learning_rate = o.at("learning_rate").get<double>();
  a.clip_norm = o.at("clip_norm").get<double>();
  a.trainable = parse_trainable(o.at("trainable").get<std::string>());
  a.heldout = o.at("heldout").get<size_t>();
  a.validate_every = o.at("validate_every").get<int>();
  a.patience = o.at("patience").get<int>();
  a.augment = o.at("augment").get<bool>();
  a.max_seconds = o.at("max_seconds").get<double>();
  a.seed = o.at("seed").get<uint64_t>();
  a.threads = o.at("threads").get<int>();
  a.l2_sp = o.at("l2_sp").get<double>();
  a.rehearsal = o.at("rehearsal").get<size_t>();
  for (const json& s : j.at("samples")) {
    StyleSample sample;
    sample.text = s.at("text").get<std::string>();
    sample.label = s.at("label").get<std::string>();
    sample.x_height = s.at("x_height").get<double>();
    sample.ink = ink_from_json(s.at("ink"));
    r.samples.push_back(std::move(sample));
  }
  return r;
}

json progress_to_json(const AdaptProgress& p) {
  return {{"step", p.step},
          {"total", p.total},
          {"train_loss", p.train_loss},
          {"batch_lines", p.batch_lines},
          {"heldout_loss", p.heldout_loss},
          {"evaluated", p.evaluated},
          {"best_heldout", p.best_heldout},
          {"rehearsal_loss", p.rehearsal_loss},
          {"best_step", p.best_step},
          {"seconds", p.seconds}};
}

AdaptProgress progress_from_json(const json& j) {
  AdaptProgress p;
  p.step = j.at("step").get<int>();
  p.total = j.at("total").get<int>();
  p.train_loss = number(j, "train_loss");
  p.batch_lines = j.at("batch_lines").get<size_t>();
  p.heldout_loss = number(j, "heldout_loss");
  p.evaluated = j.at("evaluated").get<bool>();
  p.best_heldout = number(j, "best_heldout");
  p.rehearsal_loss = number(j, "rehearsal_loss");
  p.best_step = j.at("best_step").get<int>();
  p.seconds = number(j, "seconds");
  return p;
}

json result_to_json(const AdaptResult& r) {
  return {{"path", r.path},
          {"saved", r.saved},
          {"cancelled", r.cancelled},
          {"stopped_early", r.stopped_early},
          {"steps", r.steps},
          {"best_step", r.best_step},
          {"train_before", r.train_before},
          {"train_after", r.train_after},
          {"heldout_before", r.heldout_before},
          {"heldout_after", r.heldout_after},
          {"rehearsal_before", r.rehearsal_before},
          {"rehearsal_after", r.rehearsal_after},
          {"train_lines", r.train_lines},
          {"heldout_lines", r.heldout_lines},
          {"heldout_samples", r.heldout_samples},
          {"priming_text", r.priming_text},
          {"seconds", r.seconds}};
}

AdaptResult result_from_json(const json& j) {
  AdaptResult r;
  r.path = j.at("path").get<std::string>();
  r.saved = j.at("saved").get<bool>();
  r.cancelled = j.at("cancelled").get<bool>();
  r.stopped_early = j.at("stopped_early").get<bool>();
  r.steps = j.at("steps").get<int>();
  r.best_step = j.at("best_step").get<int>();
  r.train_before = number(j, "train_before");
  r.train_after = number(j, "train_after");
  r.heldout_before = number(j, "heldout_before");
  r.heldout_after = number(j, "heldout_after");
  r.rehearsal_before = number(j, "rehearsal_before");
  r.rehearsal_after = number(j, "rehearsal_after");
  r.train_lines = j.at("train_lines").get<size_t>();
  r.heldout_lines = j.at("heldout_lines").get<size_t>();
  r.heldout_samples = j.at("heldout_samples").get<std::vector<size_t>>();
  r.priming_text = j.at("priming_text").get<std::string>();
  r.seconds = number(j, "seconds");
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
