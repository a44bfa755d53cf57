// What the server decides from a request's line and headers alone, before its body is read.
#include "server/request_policy.h"

#include <gtest/gtest.h>

namespace {

using server::check_request;
using server::RequestPolicy;

RequestPolicy policy() {
  RequestPolicy p;
  p.guard = {"127.0.0.1", 8080};
  p.token = "s3cret";
  p.max_body_bytes = 1000;
  p.max_upload_bytes = 5000;
  return p;
}

httplib::Request req(const std::string& method, const std::string& path,
                     httplib::Headers extra = {}) {
  httplib::Request r;
  r.method = method;
  r.path = path;
  r.headers = {{"Host", "127.0.0.1:8080"}};
  for (auto& h : extra) r.headers.insert(h);
  return r;
}

const httplib::Headers kJson = {
    {"X-Penscript-Token", "s3cret"}, {"Content-Type", "application/json"}, {"Content-Length", "2"}};

int status(const httplib::Request& r) {
  return check_request(r, policy()).status;
}

TEST(RequestPolicy, TheApiNeedsTheSecret) {
  EXPECT_EQ(status(req("POST", "/api/home", kJson)), 0);
  EXPECT_EQ(status(req("GET", "/api/status")), 401);
  EXPECT_EQ(status(req("GET", "/api/status", {{"X-Penscript-Token", "wrong!"}})), 401);
  EXPECT_EQ(status(req("GET", "/api/status", {{"Cookie", "penscript_token_8080=s3cret"}})), 0);
  // The cookie is sent by the browser with any same-site request: it may read, not act.
  EXPECT_EQ(status(req("POST", "/api/home",
                       {{"Cookie", "penscript_token_8080=s3cret"},
                        {"Content-Type", "application/json"},
                        {"Content-Length", "2"}})),
            401);
  EXPECT_EQ(status(req("GET", "/index.html")), 0);  // the page itself holds no secret
}

TEST(RequestPolicy, OtherSitesAreRefusedOnEveryMethod) {
  EXPECT_EQ(
      status(req("GET", "/api/events",
                 {{"Cookie", "penscript_token_8080=s3cret"}, {"Origin", "http://127.0.0.1:9000"}})),
      403);
  EXPECT_EQ(
      status(req("GET", "/api/events",
                 {{"Cookie", "penscript_token_8080=s3cret"}, {"Sec-Fetch-Site", "same-site"}})),
      403);
  EXPECT_EQ(
      status(req("GET", "/api/events",
                 {{"Cookie", "penscript_token_8080=s3cret"}, {"Sec-Fetch-Site", "same-origin"}})),
      0);
  EXPECT_EQ(status(req("GET", "/", {{"Sec-Fetch-Site", "none"}})), 0);  // typed or pasted
  auto wrong_host = req("GET", "/");
  wrong_host.headers = {{"Host", "evil.example:8080"}};
  EXPECT_EQ(status(wrong_host), 403);
}

TEST(RequestPolicy, BodiesOnlyWithOnePlainLengthWithinTheRouteLimit) {
  httplib::Headers chunked = kJson;
  chunked.erase("Content-Length");
  chunked.insert({"Transfer-Encoding", "chunked"});
  EXPECT_EQ(status(req("POST", "/api/preview", chunked)), 411);
  httplib::Headers none = kJson;
  none.erase("Content-Length");
  EXPECT_EQ(status(req("POST", "/api/preview", none)), 411);
  httplib::Headers two = kJson;
  two.insert({"Content-Length", "3"});
  EXPECT_EQ(status(req("POST", "/api/preview", two)), 400);
  httplib::Headers big = kJson;
  big.erase("Content-Length");
  big.insert({"Content-Length", "1001"});
  EXPECT_EQ(status(req("POST", "/api/samples/import", big)), 413);
  EXPECT_EQ(status(req("POST", "/api/drawings", big)), 0);  // uploads have their own limit
  httplib::Headers negative = kJson;
  negative.erase("Content-Length");
  negative.insert({"Content-Length", "-1"});
  EXPECT_EQ(status(req("POST", "/api/preview", negative)), 400);
  httplib::Headers form = kJson;
  form.erase("Content-Type");
  form.insert({"Content-Type", "text/plain"});
  EXPECT_EQ(status(req("POST", "/api/write", form)), 415);
  httplib::Headers gzip = kJson;
  gzip.insert({"Content-Encoding", "gzip"});
  EXPECT_EQ(status(req("POST", "/api/write", gzip)), 415);
  EXPECT_EQ(
      status(req("GET", "/api/status", {{"X-Penscript-Token", "s3cret"}, {"Content-Length", "5"}})),
      400);
}

TEST(RequestPolicy, OnlyTheMethodsServed) {
  EXPECT_EQ(status(req("OPTIONS", "/api/write")), 405);  // no CORS preflight succeeds
  EXPECT_EQ(status(req("PUT", "/api/write", kJson)), 405);
  EXPECT_EQ(status(req("DELETE", "/api/samples/3", {{"X-Penscript-Token", "s3cret"}})), 0);
}

}  // namespace
