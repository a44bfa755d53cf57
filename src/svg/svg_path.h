// SVG path data (the d attribute): every command, M L H V C S Q T A Z, absolute and relative, with
// implicit repeats, into a PathSink (a CurveBuilder for drawings).
#pragma once
#include <stdexcept>
#include <string>

#include "path_sink.h"

namespace svg {

struct PathDataError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

// Throws PathDataError naming the character position and what was expected there.
void parse_path_data(const std::string& d, PathSink& out);

}  // namespace svg
