// What `penscript serve` checks of every request before a byte of its body is read, and refuses
// with a status and a reason (docs/web.md, "Security"). A refused request's connection is closed
// by the server (one request per connection), so nothing after a refusal is ever parsed.
#pragma once
#include <httplib.h>

#include <cstddef>
#include <string>

#include "http_guard.h"

namespace server {

struct RequestPolicy {
  GuardConfig guard;
  std::string token;                // the per-launch secret (access_token.h)
  size_t max_body_bytes = 1 << 20;  // every request but an upload
  size_t max_upload_bytes = 1 << 20;
  std::string upload_path = "/api/drawings";
  std::string upload_too_large = "the upload is too large";  // names the drawing's own limit

  size_t body_limit(const std::string& path) const {
    return path == upload_path ? max_upload_bytes : max_body_bytes;
  }
};

struct Refusal {
  int status = 0;  // 0: the request may go on
  std::string message;
  explicit operator bool() const { return status != 0; }
};

// The checks, in order: Host names us; a method we serve; no Origin or our own, and no
// Sec-Fetch-Site but our own origin's (another port of localhost is another site's page);
// a body only with one plain Content-Length (no chunked or compressed bodies: httplib does not
// bound them) within the route's limit, and as JSON; and for /api/ the secret, in the header
// (anything) or the cookie (GET and HEAD only: the event stream and downloads, which a page
// cannot add a header to).
Refusal check_request(const httplib::Request& req, const RequestPolicy& policy);

// Whether the request carries the secret (header or cookie) at all, whatever its method.
bool carries_token(const httplib::Request& req, const RequestPolicy& policy);

}  // namespace server
