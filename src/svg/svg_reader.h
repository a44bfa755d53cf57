// SVG to ink: the stroked outlines of a drawing, in millimetres on its page (x right, y down, the
// origin at the document's top-left corner), flattened to the machine's resolution.
//
// Read: path (M L H V C S Q T A Z, absolute and relative), line, polyline, polygon, rect (rx, ry),
// circle, ellipse; g, a, switch, nested svg, use (of elements and symbols); transform on any of
// them; width/height in mm, cm, in, pt, pc or px (96 per inch) with viewBox and
// preserveAspectRatio. A pen draws lines, so only stroked shapes are drawn; filled shapes without a
// stroke are counted and skipped (or drawn as outlines, on request). Text, images, gradients' own
// geometry, clip paths, masks and markers are not drawn; the notes say what was left out.
#pragma once
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

#include "ink/ink.h"

namespace svg {

// Malformed, unreadable or over a limit. `line` is the XML line, 0 when not about one line.
struct SvgError : std::runtime_error {
  SvgError(const std::string& message, int line_number)
      : std::runtime_error(message), line(line_number) {}
  int line;
};

struct SvgReadOptions {
  double tolerance_mm = 0.02;  // the largest distance between a curve and its chords, in mm
  bool outline_fills = false;  // also draw the outline of filled shapes that have no stroke
  size_t max_bytes = 32u << 20;
  size_t max_elements = 200'000;
  size_t max_points = 5'000'000;
  // Elements drawn, counting each time a <use> draws one again: <use> nests at most 16 deep, but
  // 15 levels of 10 references are 10^15 visits of a 3 kB file, which would never finish.
  size_t max_visits = 200'000;
};

struct SvgReading {
  ink::Ink ink;                        // one stroke per subpath, in document order
  double width_mm = 0, height_mm = 0;  // the document's page size, 0 when it does not say
  size_t shapes_drawn = 0;
  size_t filled_skipped = 0;     // filled, no stroke: not drawn (unless outline_fills)
  size_t invisible_skipped = 0;  // neither filled nor stroked, hidden, or display:none
  size_t text_skipped = 0;       // <text>: convert text to paths to draw it
  size_t images_skipped = 0;
  std::vector<std::string> notes;  // one line for each kind of thing left out
};

SvgReading read_svg(const std::string& text, const SvgReadOptions& options = {});
// Throws SvgError (line 0) when the file cannot be read or is over max_bytes.
SvgReading load_svg(const std::string& path, const SvgReadOptions& options = {});

}  // namespace svg
