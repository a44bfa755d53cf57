#include "access_token.h"

#include <sys/random.h>

#include <cstdint>
#include <stdexcept>

namespace server {

std::string make_access_token() {
  unsigned char bytes[32];
  size_t got = 0;
  while (got < sizeof bytes) {
    const ssize_t n = getrandom(bytes + got, sizeof bytes - got, 0);
    if (n <= 0) throw std::runtime_error("no random bytes from the kernel for the access token");
    got += static_cast<size_t>(n);
  }
  static const char hex[] = "0123456789abcdef";
  std::string token;
  for (unsigned char b : bytes) {
    token += hex[b >> 4];
    token += hex[b & 15];
  }
  return token;
}

bool same_secret(const std::string& given, const std::string& secret) {
  if (secret.empty() || given.size() != secret.size()) return false;
  unsigned char differ = 0;
  for (size_t i = 0; i < secret.size(); ++i)
    differ |= static_cast<unsigned char>(given[i] ^ secret[i]);
  return differ == 0;
}

std::string token_cookie_name(int port) {
  return "penscript_token_" + std::to_string(port);
}

std::string cookie_value(const std::string& header, const std::string& name) {
  size_t at = 0;
  while (at < header.size()) {
    while (at < header.size() && (header[at] == ' ' || header[at] == ';')) ++at;
    const size_t end = std::min(header.find(';', at), header.size());
    const size_t eq = header.find('=', at);
    if (eq != std::string::npos && eq < end && header.compare(at, eq - at, name) == 0 &&
        eq - at == name.size()) {
      return header.substr(eq + 1, end - eq - 1);
    }
    at = end;
  }
  return "";
}

}  // namespace server
