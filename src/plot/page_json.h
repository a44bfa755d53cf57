// The page description for `penscript plot --page page.json` (docs/plot.md):
//   {"page": "A5" | [width_mm, height_mm],
//    "items": [{"text": "Dear Ada,\nthank you", "at": [20, 30], "size": 3, ...},
//              {"drawing": "logo.svg", "at": [90, 20], "fit": [40, 40], "rotate": 10, ...}]}
// Drawing paths are relative to the JSON file's folder.
#pragma once
#include <stdexcept>
#include <string>

#include "drawing_page.h"

namespace plot {

// A page description that is not valid; the message names the key ("items[2].at: ...").
struct PageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Reads the description and the drawings it names. Throws PageError (and SvgError/GcodeError for
// a drawing that cannot be read, with the file named).
Page parse_page(const std::string& json_text, const std::string& base_dir);
Page load_page(const std::string& path);

// "A3", "A4", "A5", "A6", "Letter" (any case) in mm, portrait; throws PageError for other names.
Vec2 named_page_size(const std::string& name);

}  // namespace plot
