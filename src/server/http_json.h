// JSON in and out of the HTTP handlers: every API answer is JSON, every error {"error": "..."}.
#pragma once
#include <httplib.h>

#include <nlohmann/json.hpp>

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

}  // namespace server
