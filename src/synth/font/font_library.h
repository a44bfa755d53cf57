// The fonts the product ships: data/fonts/hershey/*.jhf and data/fonts/svg/*.svg under
// paths::data_dir(), each parsed and normalized once per process.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "glyph.h"

namespace synth::font {

// Every font in `dir`/hershey/*.jhf and `dir`/svg/*.svg, sorted by name. Throws FontError for a
// broken file (naming it) or if there are none.
std::vector<std::shared_ptr<const Font>> load_font_dir(const std::string& dir);

// The shipped fonts (data_dir()/data/fonts), loaded on first use and shared afterwards.
const std::vector<std::shared_ptr<const Font>>& shipped_fonts();
std::vector<std::string> shipped_font_names();
// A shipped font by name, case-insensitively ("EMSAllure", "emsallure"); throws
// std::invalid_argument listing the names.
std::shared_ptr<const Font> find_font(const std::string& name);

// "EMSAllure,HersheyScripts" -> the names, as the command line and the benchmarks take a list of
// fonts; empty items ("a,,b", a trailing comma) are dropped, and the names are not checked here.
std::vector<std::string> split_font_list(const std::string& list);

// The font that draws a printable ASCII character a font lacks (HersheyFutural, then any shipped
// font that has it); nullptr if none does.
const Glyph* fallback_glyph(char32_t c);

}  // namespace synth::font
