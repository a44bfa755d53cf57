// Post-training across a process boundary (adapt_process.h): what the web server sends the
// penscript-torch helper and what the helper answers, as JSON. The request is one JSON document
// on the helper's standard input, {"options": ..., "samples": [...]}; the answer is one JSON object
// per line on its standard output, {"progress": ...} after every step and last {"result": ...} or
// {"error": {"kind": ..., "message": ...}}. Every field of the C++ types travels, so a run in the
// helper is the run adapt_style() would make in the process.
#pragma once
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "synth/rnn/adapt.h"

namespace synth::rnn {

struct AdaptRequest {
  AdaptOptions options;
  std::vector<StyleSample> samples;
};

nlohmann::json request_to_json(const AdaptRequest& request);
AdaptRequest request_from_json(const nlohmann::json& j);  // nlohmann::json::exception if malformed

nlohmann::json progress_to_json(const AdaptProgress& p);
AdaptProgress progress_from_json(const nlohmann::json& j);

nlohmann::json result_to_json(const AdaptResult& r);
AdaptResult result_from_json(const nlohmann::json& j);

// An exception as the helper reports it, and back: SampleError, ModelError and
// std::invalid_argument keep their type (the server answers each differently); anything else
// becomes a std::runtime_error with the same message.
nlohmann::json error_to_json(const std::exception& e);
[[noreturn]] void throw_error_from_json(const nlohmann::json& j);

}  // namespace synth::rnn
