// Untrusted JSON (request bodies, imported files) is refused when it nests deeper than any real
// request does, before a value is built: nlohmann::json parses deep input without recursion, but
// copying, comparing, dumping and destroying the value recurse once per level, so 200,000 '['
// in one field overflow the stack of whatever touches it next.
#pragma once
#include <cstddef>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

namespace server {

// Deeper than any request or sample file of ours: a drawing placement is 3 levels, ink JSON 4.
constexpr size_t kMaxJsonDepth = 32;

struct JsonTooDeep : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

// The deepest nesting of arrays and objects in `text`, counting only brackets outside strings;
// stops counting at `stop_at` (a value past the limit is as bad as any other). Not a validator.
size_t json_nesting_depth(const std::string& text, size_t stop_at = kMaxJsonDepth + 1);

// Parses `text`; the result is_discarded() when it is not JSON. Throws JsonTooDeep when it nests
// deeper than max_depth.
nlohmann::json parse_untrusted_json(const std::string& text, size_t max_depth = kMaxJsonDepth);

}  // namespace server
