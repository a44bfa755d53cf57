// JSON in and out of the HTTP handlers: every API answer is JSON, every error {"error": "..."}.
#pragma once
#include <httplib.h>

#include <nlohmann/json.hpp>
#include <string>

#include "api_error.h"
#include "json_limits.h"

namespace server {

inline void send_json(httplib::Response& res, const nlohmann::json& body, int status = 200) {
  res.status = status;
  res.set_content(body.dump(), "application/json");
}

// `line`: the line of an uploaded file the error is about (0: none).
inline void send_error(httplib::Response& res, int status, const std::string& message,
                       int line = 0) {
  nlohmann::json body = {{"error", message}};
  if (line > 0) body["line"] = line;
  send_json(res, body, status);
}

inline nlohmann::json parse_body(const httplib::Request& req) {
  if (req.body.empty()) return nlohmann::json::object();
  nlohmann::json body;
  try {
    body = parse_untrusted_json(req.body);
  } catch (const JsonTooDeep& e) {
    throw ApiError(400, std::string("the request body is refused: ") + e.what());
  }
  if (body.is_discarded()) throw ApiError(400, "the request body is not valid JSON");
  if (!body.is_object()) throw ApiError(400, "the request body must be a JSON object");
  return body;
}

// A request's fields, checked: a missing or null field is `fallback`; a field of the wrong type, or
// a number not finite or outside [lo, hi], is ApiError 400 naming it.
double number(const nlohmann::json& body, const char* key, double fallback, double lo, double hi);
std::string text_field(const nlohmann::json& body, const char* key, const std::string& fallback);
bool flag(const nlohmann::json& body, const char* key, bool fallback);

// Characters, not bytes: UTF-8 continuation bytes do not count.
size_t utf8_length(const std::string& s);

}  // namespace server
