#include "document.h"

#include <cmath>

#include "text/page_format.h"

namespace merge {

namespace {

// Seeds stay below 2^53 so that a JavaScript client reads them exactly (merge.h: letter_seed).
constexpr uint64_t kMaxSeed = (uint64_t{1} << 53) - 1;

std::string string_at(const nlohmann::json& j, const char* key, bool needed) {
  if (!j.contains(key)) {
    if (needed) throw DocumentError(std::string("a document needs \"") + key + "\"");
    return "";
  }
  if (!j.at(key).is_string()) throw DocumentError(std::string("\"") + key + "\" must be a string");
  return j.at(key).get<std::string>();
}

double number_at(const nlohmann::json& j, const char* key, double fallback, double lo, double hi) {
  if (!j.contains(key)) return fallback;
  const nlohmann::json& v = j.at(key);
  if (!v.is_number()) throw DocumentError(std::string("\"") + key + "\" must be a number");
  const double d = v.get<double>();
  if (!std::isfinite(d) || d < lo || d > hi) {
    throw DocumentError(std::string("\"") + key + "\" must be between " + std::to_string(lo) +
                        " and " + std::to_string(hi));
  }
  return d;
}

uint64_t count_at(const nlohmann::json& j, const char* key, bool needed, uint64_t max) {
  if (!j.contains(key)) {
    if (needed) throw DocumentError(std::string("a document needs \"") + key + "\"");
    return 0;
  }
  const nlohmann::json& v = j.at(key);
  if (!v.is_number_unsigned() && !(v.is_number_integer() && v.get<int64_t>() >= 0)) {
    throw DocumentError(std::string("\"") + key + "\" must be a whole number, 0 or more");
  }
  const uint64_t n = v.get<uint64_t>();
  if (n > max) {
    throw DocumentError(std::string("\"") + key + "\" must be at most " + std::to_string(max));
  }
  return n;
}

}  // namespace

nlohmann::json to_json(const Document& d) {
  return {{"title", d.title},
          {"row", d.row},
          {"line", d.line},
          {"format", d.format},
          {"text", d.text},
          {"return_address", d.return_address},
          {"engine", d.engine},
          {"style", d.options.style},
          {"x_height_mm", d.options.x_height_mm},
          {"bias", d.options.bias},
          {"temperature", d.options.temperature},
          {"seed", d.options.seed}};
}

Document document_from_json(const nlohmann::json& j) {
  if (!j.is_object()) throw DocumentError("a document must be a JSON object");
  Document d;
  d.title = string_at(j, "title", false);
  d.row = count_at(j, "row", false, 1u << 30);
  d.line = count_at(j, "line", false, 1u << 30);
  d.format = string_at(j, "format", true);
  try {
    text::page_format(d.format);
  } catch (const std::invalid_argument& e) {
    throw DocumentError(std::string("\"format\": ") + e.what());
  }
  d.text = string_at(j, "text", true);
  if (d.text.find_first_not_of(" \t\r\n") == std::string::npos) {
    throw DocumentError("\"text\" is empty: there is nothing to write");
  }
  d.return_address = string_at(j, "return_address", false);
  d.engine = string_at(j, "engine", true);
  d.options.style = string_at(j, "style", false);
  const synth::Options defaults;
  d.options.x_height_mm = number_at(j, "x_height_mm", defaults.x_height_mm, 0.5, 20);
  d.options.bias = number_at(j, "bias", defaults.bias, 0, 10);
  d.options.temperature = number_at(j, "temperature", defaults.temperature, 0, 3);
  d.options.seed = count_at(j, "seed", true, kMaxSeed);
  return d;
}

nlohmann::json documents_to_json(const std::vector<Document>& documents) {
  nlohmann::json list = nlohmann::json::array();
  for (const Document& d : documents) list.push_back(to_json(d));
  return {{"penscript", "documents"}, {"version", kDocumentVersion}, {"documents", list}};
}

std::vector<Document> documents_from_json(const nlohmann::json& j) {
  if (!j.is_object() || j.value("penscript", "") != "documents") {
    throw DocumentError("not a penscript documents file (it needs \"penscript\": \"documents\")");
  }
  if (!j.contains("version") || !j.at("version").is_number_integer() ||
      j.at("version").get<int64_t>() != kDocumentVersion) {
    throw DocumentError("a documents file of version " + std::to_string(kDocumentVersion) +
                        " is expected");
  }
  if (!j.contains("documents") || !j.at("documents").is_array()) {
    throw DocumentError("\"documents\" must be an array");
  }
  std::vector<Document> out;
  for (size_t i = 0; i < j.at("documents").size(); ++i) {
    try {
      out.push_back(document_from_json(j.at("documents").at(i)));
    } catch (const DocumentError& e) {
      throw DocumentError("document " + std::to_string(i + 1) + ": " + e.what());
    }
  }
  return out;
}

}  // namespace merge
