#include "json_limits.h"

namespace server {

size_t json_nesting_depth(const std::string& text, size_t stop_at) {
  size_t depth = 0, deepest = 0;
  bool in_string = false;
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      if (c == '\\') {
        ++i;  // the escaped character, whatever it is, does not end the string
      } else if (c == '"') {
        in_string = false;
      }
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > deepest) deepest = depth;
      if (deepest >= stop_at) return deepest;
    } else if ((c == ']' || c == '}') && depth > 0) {
      --depth;
    }
  }
  return deepest;
}

nlohmann::json parse_untrusted_json(const std::string& text, size_t max_depth) {
  if (json_nesting_depth(text, max_depth + 1) > max_depth) {
    throw JsonTooDeep("the JSON nests deeper than " + std::to_string(max_depth) + " levels");
  }
  return nlohmann::json::parse(text, nullptr, false);
}

}  // namespace server
