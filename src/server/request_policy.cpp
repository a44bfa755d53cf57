#include "request_policy.h"

#include <cctype>

#include "access_token.h"

namespace server {

namespace {

bool all_digits(const std::string& s) {
  if (s.empty() || s.size() > 18) return false;
  for (unsigned char c : s)
    if (!std::isdigit(c)) return false;
  return true;
}

bool header_token(const httplib::Request& req, const RequestPolicy& p) {
  return req.get_header_value_count(kTokenHeader) == 1 &&
         same_secret(req.get_header_value(kTokenHeader), p.token);
}

bool cookie_token(const httplib::Request& req, const RequestPolicy& p) {
  const std::string name = token_cookie_name(p.guard.port);
  for (size_t i = 0; i < req.get_header_value_count("Cookie"); ++i) {
    if (same_secret(cookie_value(req.get_header_value("Cookie", i), name), p.token)) return true;
  }
  return false;
}

}  // namespace

bool carries_token(const httplib::Request& req, const RequestPolicy& policy) {
  return header_token(req, policy) || cookie_token(req, policy);
}

Refusal check_request(const httplib::Request& req, const RequestPolicy& p) {
  if (req.get_header_value_count("Host") != 1 ||
      !host_allowed(req.get_header_value("Host"), p.guard)) {
    return {403, "this server only answers requests addressed to localhost"};
  }
  const std::string& m = req.method;
  const bool reads = m == "GET" || m == "HEAD";
  if (!reads && m != "POST" && m != "DELETE") {
    // OPTIONS too: a CORS preflight is refused, so another site's page cannot send the header.
    return {405, "this server answers GET, HEAD, POST and DELETE only"};
  }
  if (req.get_header_value_count("Origin") > 1 ||
      !origin_allowed(req.get_header_value("Origin"), p.guard)) {
    return {403, "requests from other web sites may not drive the machine"};
  }
  if (req.has_header("Sec-Fetch-Site")) {
    const std::string site = req.get_header_value("Sec-Fetch-Site");
    if (site != "same-origin" && site != "none")
      return {403, "requests from other web sites may not drive the machine"};
  }
  if (req.has_header("Transfer-Encoding")) {
    return {411, "send the body with a Content-Length (chunked bodies are not accepted)"};
  }
  if (req.has_header("Content-Encoding") &&
      req.get_header_value("Content-Encoding") != "identity") {
    return {415, "send the body uncompressed"};
  }
  const size_t lengths = req.get_header_value_count("Content-Length");
  if (lengths > 1) return {400, "more than one Content-Length"};
  size_t length = 0;
  if (lengths == 1) {
    const std::string value = req.get_header_value("Content-Length");
    if (!all_digits(value)) return {400, "the Content-Length is not a number of bytes"};
    length = static_cast<size_t>(std::stoull(value));
  }
  if (reads && length > 0) return {400, "a GET request has no body"};
  if (m == "POST" && lengths == 0) {
    return {411, "send a Content-Length (an empty body is {} with Content-Length: 2, or 0)"};
  }
  if (length > p.body_limit(req.path)) {
    if (req.path == p.upload_path) return {413, p.upload_too_large};
    return {413,
            "the request is too large (at most " + std::to_string(p.max_body_bytes) + " bytes)"};
  }
  if (length > 0 && req.get_header_value("Content-Type").rfind("application/json", 0) != 0) {
    return {415, "send the request as application/json"};
  }
  if (req.path.rfind("/api/", 0) == 0 || req.path == "/api") {
    if (header_token(req, p) || (reads && cookie_token(req, p))) return {};
    return {401,
            "open the address penscript serve printed at start (with ?token=...): every request "
            "must carry its secret"};
  }
  return {};
}

}  // namespace server
