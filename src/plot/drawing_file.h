// A drawing file of either kind, SVG or G-code, read into ink: the kind from the extension (.svg;
// .gcode .nc .ngc .gc .g .tap), or from the content when the extension says nothing.
#pragma once
#include <string>
#include <vector>

#include "gcode_reader.h"
#include "ink/ink.h"
#include "svg/svg_reader.h"

namespace plot {

struct DrawingOptions {
  svg::SvgReadOptions svg;
  GcodeOptions gcode;
};

struct Drawing {
  enum class Kind { kSvg, kGcode };
  Kind kind = Kind::kSvg;
  ink::Ink ink;                        // mm in the drawing's own frame
  double width_mm = 0, height_mm = 0;  // the SVG's page, 0 when unknown (and for G-code)
  std::vector<std::string> notes;      // what was left out or skipped
};

Drawing::Kind drawing_kind(const std::string& path, const std::string& content);
// A drawing already in memory (an upload): throws svg::SvgError or GcodeError, the message without
// a file name.
Drawing read_drawing(const std::string& content, Drawing::Kind kind,
                     const DrawingOptions& options = {});
// Throws svg::SvgError or GcodeError with the path in the message.
Drawing load_drawing(const std::string& path, const DrawingOptions& options = {});

}  // namespace plot
