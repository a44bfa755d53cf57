#include "http_json.h"

#include <cmath>

namespace server {

using nlohmann::json;

double number(const json& body, const char* key, double fallback, double lo, double hi) {
  if (!body.contains(key) || body[key].is_null()) return fallback;
  if (!body[key].is_number()) throw ApiError(400, std::string("'") + key + "' must be a number");
  const double v = body[key].get<double>();
  if (!std::isfinite(v) || v < lo || v > hi) {
    throw ApiError(400, std::string("'") + key + "' must be between " + std::to_string(lo) +
                            " and " + std::to_string(hi));
  }
  return v;
}

std::string text_field(const json& body, const char* key, const std::string& fallback) {
  if (!body.contains(key) || body[key].is_null()) return fallback;
  if (!body[key].is_string()) throw ApiError(400, std::string("'") + key + "' must be a string");
  return body[key].get<std::string>();
}

bool flag(const json& body, const char* key, bool fallback) {
  if (!body.contains(key) || body[key].is_null()) return fallback;
  if (!body[key].is_boolean())
    throw ApiError(400, std::string("'") + key + "' must be true or false");
  return body[key].get<bool>();
}

size_t utf8_length(const std::string& s) {
  size_t n = 0;
  for (unsigned char c : s) n += (c & 0xC0) != 0x80;
  return n;
}

}  // namespace server
