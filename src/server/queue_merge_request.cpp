#include "queue_merge_request.h"

#include <algorithm>

#include "api_error.h"
#include "http_json.h"
#include "samples.h"
#include "synth/engine.h"
#include "text/page_format.h"

namespace server {
namespace {

// Seeds stay below 2^53, which a double (and so JSON in a browser) holds exactly.
constexpr double kMaxSeed = 9007199254740991.0;

std::string one_of(const nlohmann::json& body, const char* key, const std::string& fallback,
                   const std::vector<std::string>& names) {
  const std::string value = text_field(body, key, fallback);
  if (std::find(names.begin(), names.end(), value) != names.end()) return value;
  std::string list;
  for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
  throw ApiError(400, std::string("'") + key + "' must be one of " + list);
}

}  // namespace

QueueMergeRequest parse_queue_merge(const nlohmann::json& body, const QueueMergeLimits& limits) {
  QueueMergeRequest r;
  r.texts.template_text = text_field(body, "template", "");
  r.texts.template_name = "the template";
  if (r.texts.template_text.find_first_not_of(" \t\r\n") == std::string::npos)
    throw ApiError(400, "'template' is empty: write the letter, with {{column}} fields");
  if (utf8_length(r.texts.template_text) > limits.max_template_chars) {
    throw ApiError(413, "the template is too long: at most " +
                            std::to_string(limits.max_template_chars) + " characters");
  }
  r.texts.return_address_text = text_field(body, "return_address", "");
  r.texts.return_address_name = "the return address";
  if (utf8_length(r.texts.return_address_text) > limits.max_template_chars)
    throw ApiError(413, "the return address is too long");
  r.texts.csv_text = text_field(body, "csv", "");
  r.texts.csv_name = text_field(body, "csv_name", "the data");
  if (r.texts.csv_name.size() > 200 || r.texts.csv_name.find_first_of("\r\n") != std::string::npos)
    throw ApiError(400, "'csv_name' must be a file name of at most 200 characters");
  if (r.texts.csv_text.empty()) throw ApiError(400, "'csv' is empty: give the rows, with a header");
  if (r.texts.csv_text.size() > limits.max_csv_bytes) {
    throw ApiError(413, "the CSV data is too large: a merge from the page takes at most " +
                            std::to_string(limits.max_csv_bytes) + " bytes");
  }
  r.csv_limits.max_bytes = limits.max_csv_bytes;
  r.csv_limits.max_rows = limits.max_rows;

  r.options.format = one_of(body, "format", "card-a6", text::page_format_names());
  r.engine = one_of(body, "engine", synth::default_engine_name(), synth::engine_names());
  synth::Options& so = r.options.options;
  // A style by name only, never a path (docs/web.md, "Styles by name only").
  so.style = text_field(body, "style", "");
  if (!so.style.empty()) {
    try {
      check_style_name(so.style);
    } catch (const std::invalid_argument& e) {
      throw ApiError(400, std::string("'style': ") + e.what());
    }
  }
  so.x_height_mm = number(body, "size", so.x_height_mm, 0.5, 50);
  so.bias = number(body, "bias", so.bias, 0, 10);
  so.temperature = number(body, "temperature", so.temperature, 0, 3);  // as --temperature
  const double seed = number(body, "seed", 1, 0, kMaxSeed);
  if (seed != static_cast<double>(static_cast<uint64_t>(seed)))
    throw ApiError(400, "'seed' must be a whole number");
  so.seed = static_cast<uint64_t>(seed);
  return r;
}

}  // namespace server
