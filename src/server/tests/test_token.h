// The secret the API tests' servers are started with, and a client that carries it (every API
// request must: docs/web.md, "Security").
#pragma once
#include <httplib.h>

namespace server::test {

constexpr const char* kToken = "api-test-token";

inline void authorize(httplib::Client& c) {
  c.set_default_headers({{"X-Penscript-Token", kToken}});
}

}  // namespace server::test
