// The per-launch secret of `penscript serve` (as Jupyter's token): printed in the start-up address
// (http://127.0.0.1:8080/?token=...), kept by the browser in an HttpOnly cookie, and sent by the
// page in a header on every API request. A page of another site can neither read it nor add the
// header without a CORS preflight, which the server refuses.
#pragma once
#include <string>

namespace server {

constexpr const char* kTokenHeader = "X-Penscript-Token";

// 32 random bytes from the kernel (getrandom), as 64 hex digits. Throws std::runtime_error when
// the kernel gives none.
std::string make_access_token();

// Compares in time independent of where the strings differ, so the answer's timing does not tell
// how much of a guess was right.
bool same_secret(const std::string& given, const std::string& secret);

// The cookie that holds the secret; named after the port, as cookies are shared by every port
// of a host and two servers would otherwise overwrite each other's.
std::string token_cookie_name(int port);

// The value of cookie `name` in a Cookie header ("a=1; b=2"), or "" when it is not there.
std::string cookie_value(const std::string& cookie_header, const std::string& name);

}  // namespace server
